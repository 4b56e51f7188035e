"""Exceptions raised by :mod:`currigen.llm`.

Every message says what to do next. No message ever contains an API key: provider code passes
server-supplied text through :func:`currigen.llm._keys.redact` before it lands in an exception.
"""

from __future__ import annotations

__all__ = [
    "AuthenticationFailed",
    "InvalidResponse",
    "LLMError",
    "LLMUnavailable",
    "MissingAPIKey",
    "MissingSDK",
    "RequestRejected",
    "ResponseTooLarge",
]


class LLMError(Exception):
    """Base class of every error raised by :mod:`currigen.llm`."""


class MissingAPIKey(LLMError):
    """The environment variable that should hold the API key is unset or empty."""


class MissingSDK(LLMError, ImportError):
    """The provider's official SDK is not installed (``pip install "currigen[llm]"``)."""


class AuthenticationFailed(LLMError):
    """The server rejected the credentials (HTTP 401 or 403). Never retried."""


class RequestRejected(LLMError):
    """The server rejected the request as invalid (another 4xx). Never retried.

    Attributes:
        status: The HTTP status code.
    """

    def __init__(self, message: str, *, status: int) -> None:
        super().__init__(message)
        self.status = status


class LLMUnavailable(LLMError):
    """Every attempt failed with a transient error (429, 5xx, timeout, connection error).

    Attributes:
        attempts: How many requests were sent.
        last_status: HTTP status of the last failure, or ``None`` if no response arrived.
        last_reason: Short description of the last failure.
    """

    def __init__(
        self, message: str, *, attempts: int, last_status: int | None, last_reason: str
    ) -> None:
        super().__init__(message)
        self.attempts = attempts
        self.last_status = last_status
        self.last_reason = last_reason


class ResponseTooLarge(LLMError):
    """The response body exceeded ``ProviderSettings.max_response_chars``. Never retried."""


class InvalidResponse(LLMError):
    """A response body was not the JSON shape the API documents (retried as transient)."""
