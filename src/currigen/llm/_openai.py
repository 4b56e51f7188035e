"""OpenAI-compatible chat completions through the official ``openai`` SDK.

One class serves OpenAI itself and local or third-party servers that speak the same API (Ollama,
vLLM, llama.cpp server, LM Studio, OpenRouter) via ``base_url``. For that reason it sticks to the
oldest, most widely implemented fields: ``max_tokens`` (``token_limit_field`` switches to
``max_completion_tokens`` for OpenAI's reasoning models), plain string content for text-only
turns, and ``image_url`` parts with ``data:`` URLs for images.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from contextlib import AbstractContextManager
from types import ModuleType
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict

from currigen.llm._base import BaseProvider, ParsedReply
from currigen.llm._errors import InvalidResponse
from currigen.llm._messages import Message
from currigen.llm._usage import Usage
from currigen.llm._wire import count, require

__all__ = ["OpenAIOptions", "OpenAIProvider"]


class OpenAIOptions(BaseModel):
    """The OpenAI provider's own settings.

    Attributes:
        token_limit_field: The request field that carries ``max_tokens``. ``"max_tokens"``
            works with every OpenAI-compatible server; OpenAI's reasoning models (o-series,
            gpt-5) accept only ``"max_completion_tokens"``.
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    token_limit_field: Literal["max_tokens", "max_completion_tokens"] = "max_tokens"


class OpenAIProvider(BaseProvider):
    """OpenAI and OpenAI-compatible models (``provider="openai"``).

    See :class:`BaseProvider` for arguments.
    """

    name = "openai"
    default_key_env = "OPENAI_API_KEY"
    supports_images = True
    sdk_module = "openai"
    Options = OpenAIOptions

    @classmethod
    def needs_key(cls, settings: Mapping[str, Any]) -> bool:
        # A local OpenAI-compatible server (an explicit base_url) ignores the key.
        return settings.get("base_url") is None

    def _make_client(self, sdk: ModuleType, api_key: str) -> Any:
        s = self.settings
        return sdk.OpenAI(api_key=api_key, base_url=s.base_url, timeout=s.timeout_s, max_retries=0)

    def _request_kwargs(self, system: str, messages: Sequence[Message]) -> dict[str, Any]:
        s = self.settings
        wire: list[dict[str, Any]] = [{"role": "system", "content": system}] if system else []
        wire.extend(_turn(m) for m in messages)
        kwargs: dict[str, Any] = {
            "model": s.model,
            "messages": wire,
            self.options.token_limit_field: s.max_tokens,
        }
        if s.temperature is not None:
            kwargs["temperature"] = s.temperature
        return kwargs

    def _open(self, kwargs: dict[str, Any]) -> AbstractContextManager[Any]:
        return self._client.chat.completions.with_streaming_response.create(**kwargs)

    def _parse(self, data: Any) -> ParsedReply:
        choice = require(data, "choices", 0)
        message = require(choice, "message")
        if not isinstance(message, dict):
            raise InvalidResponse("OpenAI response choices[0].message is not a JSON object.")
        usage = data.get("usage") or {}
        details = usage.get("prompt_tokens_details") or {}
        cached = count(details, "cached_tokens")
        return ParsedReply(
            text=_text(message.get("content")),
            usage=Usage(
                # prompt_tokens includes the cached tokens, as Usage.input_tokens does.
                input_tokens=max(count(usage, "prompt_tokens"), cached),
                output_tokens=count(usage, "completion_tokens"),
                cache_read_tokens=cached,
            ),
            model=data.get("model"),
            # Reasoning servers (vLLM, DeepSeek, Ollama) put thoughts in one of these fields.
            thinking=message.get("reasoning_content") or message.get("reasoning") or None,
            finish_reason=choice.get("finish_reason"),
        )


def _turn(message: Message) -> dict[str, Any]:
    if not message.images:
        return {"role": message.role, "content": message.text}
    parts: list[dict[str, Any]] = [
        {"type": "image_url", "image_url": {"url": f"data:image/png;base64,{image.base64}"}}
        for image in message.images
    ]
    parts.append({"type": "text", "text": message.text})
    return {"role": message.role, "content": parts}


def _text(content: Any) -> str:
    if content is None:
        return ""
    if isinstance(content, list):  # a few servers answer with content parts
        return "".join(p.get("text", "") for p in content if isinstance(p, dict))
    return str(content)
