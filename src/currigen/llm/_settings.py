"""Validated provider settings.

The settings hold everything needed to build a provider except the secret: the API key is read
from the environment variable named by ``api_key_env`` when the client is created (see
:func:`currigen.llm.resolve_api_key`), so settings are safe to print, log and save.
"""

from __future__ import annotations

import re
from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, field_validator, model_validator

from currigen.llm._usage import Prices, price_for

__all__ = ["DEFAULT_KEY_ENV", "ProviderSettings"]

DEFAULT_KEY_ENV: dict[str, str] = {
    "anthropic": "ANTHROPIC_API_KEY",
    "openai": "OPENAI_API_KEY",
}

_ENV_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")

# Anthropic rejects smaller thinking budgets.
MIN_THINKING_BUDGET = 1024


class ProviderSettings(BaseModel):
    """How to reach one chat model.

    Unknown fields are rejected, and validation errors never echo the offending input (so a
    key pasted into the wrong field does not end up in a traceback).

    Attributes:
        provider: ``"anthropic"`` or ``"openai"`` (any OpenAI-compatible endpoint).
        model: Model name, e.g. ``"claude-sonnet-4-5"`` or ``"llama3.2-vision"``.
        base_url: Endpoint override (Ollama: ``http://localhost:11434/v1``). ``None`` uses the
            vendor's default.
        api_key_env: Name of the environment variable holding the key. Defaults to
            ``ANTHROPIC_API_KEY`` / ``OPENAI_API_KEY``.
        timeout_s: Per-request timeout in seconds.
        max_retries: Retries after the first attempt on transient errors (so at most
            ``max_retries + 1`` requests).
        backoff_base_s: First backoff delay in seconds; it doubles on each retry.
        backoff_max_s: Cap on any single wait in seconds, ``Retry-After`` included.
        max_tokens: Output token limit per answer (thinking included for Anthropic).
        token_limit_field: OpenAI only: the request field that carries ``max_tokens``.
            ``"max_tokens"`` works with every OpenAI-compatible server; OpenAI's reasoning
            models (o-series, gpt-5) accept only ``"max_completion_tokens"``.
        thinking_budget: Anthropic extended-thinking budget in tokens (>= 1024, < max_tokens);
            ``None`` disables thinking.
        temperature: Sampling temperature; ``None`` leaves the server default.
        max_response_chars: A response body longer than this raises ``ResponseTooLarge``.
        prices: USD per million tokens; ``None`` uses the built-in table (if the model is in it).
    """

    model_config = ConfigDict(extra="forbid", frozen=True, hide_input_in_errors=True)

    provider: Literal["anthropic", "openai"]
    model: str = Field(min_length=1)
    base_url: str | None = None
    api_key_env: str | None = None
    timeout_s: float = Field(default=120.0, gt=0)
    max_retries: int = Field(default=5, ge=0, le=50)
    backoff_base_s: float = Field(default=1.0, ge=0)
    backoff_max_s: float = Field(default=60.0, ge=0)
    max_tokens: int = Field(default=4096, ge=1)
    token_limit_field: Literal["max_tokens", "max_completion_tokens"] = "max_tokens"
    thinking_budget: int | None = None
    temperature: float | None = Field(default=None, ge=0, le=2)
    max_response_chars: int = Field(default=200_000, ge=1)
    prices: Prices | None = None

    @field_validator("base_url")
    @classmethod
    def _check_base_url(cls, value: str | None) -> str | None:
        if value is not None and not value.startswith(("http://", "https://")):
            raise ValueError(
                "base_url must start with http:// or https:// "
                "(e.g. http://localhost:11434/v1 for Ollama)"
            )
        return value.rstrip("/") if value else value

    @field_validator("api_key_env")
    @classmethod
    def _check_api_key_env(cls, value: str | None) -> str | None:
        # The message deliberately omits the value: it might be the key itself.
        if value is not None and not _ENV_NAME.fullmatch(value):
            raise ValueError(
                "api_key_env must be the NAME of an environment variable (letters, digits, "
                "underscores, e.g. MY_ANTHROPIC_KEY), not the key itself"
            )
        return value

    @model_validator(mode="after")
    def _check_combination(self) -> ProviderSettings:
        if self.backoff_max_s < self.backoff_base_s:
            raise ValueError(
                f"backoff_max_s ({self.backoff_max_s}) must be >= backoff_base_s "
                f"({self.backoff_base_s})"
            )
        if self.thinking_budget is not None:
            if self.provider != "anthropic":
                raise ValueError(
                    "thinking_budget is only supported by provider 'anthropic'; remove it for "
                    f"provider {self.provider!r}"
                )
            if not MIN_THINKING_BUDGET <= self.thinking_budget < self.max_tokens:
                raise ValueError(
                    f"thinking_budget ({self.thinking_budget}) must be >= {MIN_THINKING_BUDGET} "
                    f"and < max_tokens ({self.max_tokens}); raise max_tokens or lower the budget"
                )
            if self.temperature is not None and self.temperature != 1:
                raise ValueError(
                    "extended thinking requires temperature 1 (or unset); "
                    f"got temperature={self.temperature}"
                )
        return self

    @property
    def key_env_var(self) -> str:
        """The environment variable the key is read from."""
        return self.api_key_env or DEFAULT_KEY_ENV[self.provider]

    @property
    def max_attempts(self) -> int:
        """Total number of requests allowed per completion (``max_retries + 1``)."""
        return self.max_retries + 1

    @property
    def effective_prices(self) -> Prices | None:
        """``prices`` if given, else the built-in price of ``model``, else ``None``."""
        return self.prices if self.prices is not None else price_for(self.model)
