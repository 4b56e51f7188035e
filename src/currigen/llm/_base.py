"""The provider contract and the shared single-attempt machinery.

A provider is one small class (as in simonw/llm's ``Model.execute``): capability attributes plus
``complete(system, messages)``. :class:`BaseProvider` implements ``complete`` as a template
method: it validates the conversation, runs the retry loop, times the call and logs it, and asks
the subclass only for the wire format (``_request_kwargs``, ``_open``, ``_parse``).

Each attempt goes through the official SDK (transport, auth headers, status -> exception
mapping) using its *streaming raw response*, so the body can be read with a size limit before
it is parsed: an oversize answer raises ``ResponseTooLarge`` without being held in memory.
"""

from __future__ import annotations

import importlib
import json
import logging
import time
from abc import ABC, abstractmethod
from collections.abc import Callable, Mapping, Sequence
from contextlib import AbstractContextManager, suppress
from dataclasses import dataclass
from functools import cache
from types import ModuleType
from typing import Any, ClassVar, Protocol, runtime_checkable

import numpy as np

from currigen.llm._errors import (
    AuthenticationFailed,
    InvalidResponse,
    MissingSDK,
    RequestRejected,
    ResponseTooLarge,
)
from currigen.llm._keys import redact, resolve_api_key
from currigen.llm._messages import Completion, Message, check_conversation
from currigen.llm._retry import RetryPolicy, TransientFailure, call_with_retries, retry_after
from currigen.llm._settings import ProviderSettings
from currigen.llm._usage import Usage

__all__ = ["BaseProvider", "ChatProvider", "ParsedReply", "import_sdk"]

logger = logging.getLogger("currigen.llm")

# The same statuses the SDKs themselves retry: timeout, lock conflict, rate limit, server side.
RETRYABLE_STATUS = frozenset({408, 409, 429})


@runtime_checkable
class ChatProvider(Protocol):
    """Anything that can answer a conversation.

    Attributes:
        name: Registry name (``"anthropic"``, ``"openai"``).
        supports_images: Whether user turns may carry :class:`ImagePart` images.
        key_env_var: Environment variable the API key is read from.
    """

    name: str
    supports_images: bool
    key_env_var: str

    def complete(self, system: str, messages: Sequence[Message]) -> Completion:
        """Answer the last user turn of ``messages`` under the ``system`` prompt."""
        ...


@dataclass(frozen=True)
class ParsedReply:
    """What a provider extracts from one response body."""

    text: str
    usage: Usage
    model: str | None
    thinking: str | None
    finish_reason: str | None


def import_sdk(module: str, provider: str) -> ModuleType:
    """Import an optional SDK, or raise :class:`MissingSDK` with the install hint."""
    try:
        return importlib.import_module(module)
    except ImportError as exc:
        raise MissingSDK(
            f"The {provider!r} provider needs the official {module!r} SDK, which is not "
            f'installed. Install the LLM extra: pip install "currigen[llm]"'
        ) from exc


@cache
def _transport_errors() -> tuple[type[BaseException], ...]:
    # A stall or reset while *reading the body* surfaces as the HTTP library's own exception,
    # not the SDK's, because the SDK has already returned the response object.
    errors: list[type[BaseException]] = [OSError]
    for name in ("httpx2", "httpx"):
        with suppress(ImportError, AttributeError):
            errors.append(importlib.import_module(name).TransportError)
    return tuple(errors)


class BaseProvider(ABC):
    """Shared implementation of :class:`ChatProvider` over an official SDK.

    Args:
        settings: Validated settings; ``settings.provider`` must equal the class's ``name``.
        rng: Generator (or seed) for backoff jitter. ``None`` draws fresh entropy.
        sleep: Called with each backoff delay in seconds; tests inject a recorder.
        environ: Mapping to read the API key from instead of ``os.environ``.

    Raises:
        MissingSDK: If the SDK is not installed.
        MissingAPIKey: If the key's environment variable is unset.
    """

    name: ClassVar[str]
    supports_images: ClassVar[bool] = True
    sdk_module: ClassVar[str]

    def __init__(
        self,
        settings: ProviderSettings,
        *,
        rng: np.random.Generator | int | None = None,
        sleep: Callable[[float], object] | None = None,
        environ: Mapping[str, str] | None = None,
    ) -> None:
        if settings.provider != self.name:
            raise ValueError(
                f"{type(self).__name__} needs settings.provider == {self.name!r}, got "
                f"{settings.provider!r}; use make_provider(settings) to pick the class."
            )
        self.settings = settings
        self.key_env_var: str = settings.key_env_var
        self._rng = rng if isinstance(rng, np.random.Generator) else np.random.default_rng(rng)
        self._sleep = time.sleep if sleep is None else sleep
        self._policy = RetryPolicy(
            settings.max_attempts, settings.backoff_base_s, settings.backoff_max_s
        )
        self._sdk = import_sdk(self.sdk_module, self.name)
        key = resolve_api_key(settings, environ)
        # Kept only to scrub server error text; the SDK client holds its own copy.
        self._secret = key
        self._client = self._make_client(self._sdk, key)

    def __repr__(self) -> str:
        base = f", base_url={self.settings.base_url!r}" if self.settings.base_url else ""
        return f"{type(self).__name__}(model={self.settings.model!r}{base})"

    # -- subclass hooks ------------------------------------------------------------------------

    @abstractmethod
    def _make_client(self, sdk: ModuleType, api_key: str) -> Any:
        """Build the SDK client with SDK retries disabled."""

    @abstractmethod
    def _request_kwargs(self, system: str, messages: Sequence[Message]) -> dict[str, Any]:
        """Keyword arguments of the SDK's create call."""

    @abstractmethod
    def _open(self, kwargs: dict[str, Any]) -> AbstractContextManager[Any]:
        """Start the request; returns the SDK's streaming raw-response context manager."""

    @abstractmethod
    def _parse(self, data: Any) -> ParsedReply:
        """Extract the reply from the decoded JSON body (raise ``InvalidResponse`` if odd)."""

    # -- template --------------------------------------------------------------------------------

    def complete(self, system: str, messages: Sequence[Message]) -> Completion:
        """Send the conversation and return the model's answer.

        Args:
            system: System prompt ("" for none).
            messages: Alternating user/assistant turns, starting and ending with a user turn.
                The whole history is sent every time: the APIs are stateless.

        Returns:
            The completion, with usage, latency and the number of attempts.

        Raises:
            AuthenticationFailed: On HTTP 401/403 (not retried).
            RequestRejected: On another 4xx (not retried).
            ResponseTooLarge: If the body exceeds ``max_response_chars`` (not retried).
            InvalidResponse: If a well-formed JSON body lacks the documented fields.
            LLMUnavailable: When all attempts failed on 429, 5xx, timeouts or connection errors.
        """
        messages = tuple(messages)
        check_conversation(messages)
        if not self.supports_images and any(m.images for m in messages):
            raise ValueError(f"Provider {self.name!r} does not accept images; use feedback N.")
        kwargs = self._request_kwargs(system, messages)
        n_images = sum(len(m.images) for m in messages)
        logger.debug(
            "%s request: model=%s turns=%d images=%d", self.name, self.settings.model,
            len(messages), n_images,
        )  # fmt: skip
        start = time.perf_counter()
        reply, attempts = call_with_retries(
            lambda: self._attempt(kwargs),
            policy=self._policy,
            rng=self._rng,
            sleep=self._sleep,
            what=f"{self.name} request to model {self.settings.model!r}",
        )
        latency = time.perf_counter() - start
        completion = Completion(
            text=reply.text,
            usage=reply.usage,
            model=reply.model or self.settings.model,
            latency_s=latency,
            attempts=attempts,
            thinking=reply.thinking,
            finish_reason=reply.finish_reason,
        )
        logger.info(
            "%s %s: %d in + %d out tokens (cache %d read, %d write), %.2f s, %d attempt(s), "
            "finish=%s",
            self.name, completion.model, reply.usage.input_tokens, reply.usage.output_tokens,
            reply.usage.cache_read_tokens, reply.usage.cache_write_tokens, latency, attempts,
            reply.finish_reason,
        )  # fmt: skip
        return completion

    def _attempt(self, kwargs: dict[str, Any]) -> ParsedReply:
        sdk = self._sdk
        try:
            with self._open(kwargs) as response:
                body = self._read_bounded(response)
        except sdk.APIStatusError as exc:
            raise self._status_failure(exc) from None
        except sdk.APITimeoutError:
            raise TransientFailure(f"timed out after {self.settings.timeout_s:g} s") from None
        except sdk.APIConnectionError as exc:
            raise TransientFailure(f"connection error: {self._scrub(exc)}") from None
        except _transport_errors() as exc:
            reason = f"connection broke while reading the body: {type(exc).__name__}"
            raise TransientFailure(reason) from None
        try:
            data = json.loads(body)
        except ValueError:
            # Truncated bodies come from proxies or dropped connections: worth another try.
            raise TransientFailure(f"response body is not valid JSON ({len(body)} chars)") from None
        return self._parse(data)

    def _read_bounded(self, response: Any) -> str:
        limit = self.settings.max_response_chars
        # UTF-8 needs at most 4 bytes per character, so more bytes than this is surely too big.
        byte_limit = 4 * limit
        chunks: list[bytes] = []
        size = 0
        for chunk in response.iter_bytes():
            size += len(chunk)
            if size > byte_limit:
                raise self._too_large(f"more than {byte_limit} bytes")
            chunks.append(chunk)
        text = b"".join(chunks).decode("utf-8", errors="replace")
        if len(text) > limit:
            raise self._too_large(f"{len(text)} characters")
        return text

    def _too_large(self, size: str) -> ResponseTooLarge:
        return ResponseTooLarge(
            f"{self.name} response body has {size}, over max_response_chars="
            f"{self.settings.max_response_chars}. Lower max_tokens, or raise max_response_chars "
            "if such long answers are expected."
        )

    def _scrub(self, exc: BaseException) -> str:
        return redact(str(getattr(exc, "message", None) or exc), self._secret)

    def _status_failure(self, exc: Any) -> Exception:
        status = int(exc.status_code)
        detail = self._scrub(exc)
        if status in (401, 403):
            what = "rejected the API key" if status == 401 else "denied permission"
            return AuthenticationFailed(
                f"{self.name} {what} (HTTP {status}): {detail}. Check the key in the "
                f"environment variable {self.key_env_var} (or use --api-key-env to name the "
                "variable that holds the right key)."
            )
        if status in RETRYABLE_STATUS or status >= 500:
            headers = getattr(getattr(exc, "response", None), "headers", None)
            return TransientFailure(
                f"HTTP {status}: {detail}", status=status, retry_after_s=retry_after(headers)
            )
        return RequestRejected(
            f"{self.name} rejected the request for model {self.settings.model!r} "
            f"(HTTP {status}): {detail}. Check the model name, base_url and settings.",
            status=status,
        )


def require(data: Any, *path: str | int) -> Any:
    """Fetch ``data[path[0]][path[1]]...`` or raise :class:`InvalidResponse` naming the path."""
    node = data
    for i, key in enumerate(path):
        try:
            node = node[key]
        except (KeyError, IndexError, TypeError):
            where = "".join(f"[{k!r}]" for k in path[: i + 1])
            raise InvalidResponse(
                f"Response JSON lacks {where}; is base_url pointing at the right kind of API?"
            ) from None
    return node


def count(data: Any, key: str) -> int:
    """Read an optional token count; servers send ``null`` or omit unknown ones."""
    value = data.get(key) if isinstance(data, dict) else None
    return int(value) if isinstance(value, int | float) else 0
