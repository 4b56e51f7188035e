"""Token usage, prices and cost.

Token counts follow the Anthropic convention: ``input_tokens`` excludes cached tokens, which are
counted in ``cache_read_tokens`` and ``cache_write_tokens``. The OpenAI provider converts to it
(OpenAI's ``prompt_tokens`` include cached tokens).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

from pydantic import BaseModel, ConfigDict, Field

__all__ = ["PRICES", "Prices", "Usage", "price_for"]


class Prices(BaseModel):
    """Prices in USD per million tokens.

    Cache prices default to the input price when not given.
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    input: float = Field(ge=0, description="USD per million (non-cached) input tokens")
    output: float = Field(ge=0, description="USD per million output tokens (thinking included)")
    cache_read: float | None = Field(default=None, ge=0)
    cache_write: float | None = Field(default=None, ge=0)


# List prices (USD / Mtok) as published by the vendors in 2025. They change: pass
# ProviderSettings.prices to override. Unknown models have no price and their cost is None.
PRICES: dict[str, Prices] = {
    "claude-sonnet-4-5": Prices(input=3.0, output=15.0, cache_read=0.30, cache_write=3.75),
    "claude-sonnet-4": Prices(input=3.0, output=15.0, cache_read=0.30, cache_write=3.75),
    "claude-opus-4-1": Prices(input=15.0, output=75.0, cache_read=1.50, cache_write=18.75),
    "claude-haiku-4-5": Prices(input=1.0, output=5.0, cache_read=0.10, cache_write=1.25),
    "gpt-4o": Prices(input=2.50, output=10.0, cache_read=1.25),
    "gpt-4o-mini": Prices(input=0.15, output=0.60, cache_read=0.075),
    "gpt-4.1": Prices(input=2.0, output=8.0, cache_read=0.50),
}


def price_for(model: str) -> Prices | None:
    """Built-in price of ``model``, matching dated snapshots by the longest known prefix.

    ``"claude-sonnet-4-5-20250929"`` gets the ``"claude-sonnet-4-5"`` price.
    """
    if model in PRICES:
        return PRICES[model]
    matches = [name for name in PRICES if model.startswith(name + "-")]
    return PRICES[max(matches, key=len)] if matches else None


@dataclass(frozen=True)
class Usage:
    """Token counts of one completion.

    Attributes:
        input_tokens: Non-cached input tokens.
        output_tokens: Output tokens, thinking included.
        cache_read_tokens: Input tokens read from the prompt cache.
        cache_write_tokens: Input tokens written to the prompt cache.
    """

    input_tokens: int
    output_tokens: int
    cache_read_tokens: int = 0
    cache_write_tokens: int = 0

    def __add__(self, other: Usage) -> Usage:
        return Usage(
            self.input_tokens + other.input_tokens,
            self.output_tokens + other.output_tokens,
            self.cache_read_tokens + other.cache_read_tokens,
            self.cache_write_tokens + other.cache_write_tokens,
        )

    def cost(self, prices: Prices | Mapping[str, float] | None) -> float | None:
        """Cost in USD under ``prices``, or ``None`` when the price is unknown.

        Args:
            prices: USD per million tokens, as :class:`Prices` or a mapping with the same keys
                (``{"input": 3, "output": 15}``).
        """
        if prices is None:
            return None
        if not isinstance(prices, Prices):
            prices = Prices.model_validate(prices)
        read = prices.input if prices.cache_read is None else prices.cache_read
        write = prices.input if prices.cache_write is None else prices.cache_write
        total = (
            self.input_tokens * prices.input
            + self.output_tokens * prices.output
            + self.cache_read_tokens * read
            + self.cache_write_tokens * write
        )
        return total / 1_000_000
