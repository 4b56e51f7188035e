"""Tokens and money: the one ``Usage`` record of currigen, and the prices that cost it.

A provider reports the tokens of one completion, a teacher prices them and adds up its attempts,
and the loop records the sum with each case; all three use this class (exported as
``currigen.llm.Usage`` and ``currigen.curriculum.Usage``).

``input_tokens`` counts every input token, cached ones included; ``cache_read_tokens`` and
``cache_write_tokens`` say how many of them were read from or written to a prompt cache (they
are billed at their own rates). Providers convert their vendor's convention to this one.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, replace

from pydantic import BaseModel, ConfigDict, Field

__all__ = ["Prices", "Usage"]


class Prices(BaseModel):
    """Prices in USD per million tokens.

    Cache prices default to the input price when not given.
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    input: float = Field(ge=0, description="USD per million (non-cached) input tokens")
    output: float = Field(ge=0, description="USD per million output tokens (thinking included)")
    cache_read: float | None = Field(default=None, ge=0)
    cache_write: float | None = Field(default=None, ge=0)


@dataclass(frozen=True)
class Usage:
    """Tokens and cost of one completion, or of several added up.

    Attributes:
        input_tokens: Every input token, cached ones included.
        output_tokens: Output tokens, thinking included.
        cache_read_tokens: Of the input tokens, those read from the prompt cache.
        cache_write_tokens: Of the input tokens, those written to the prompt cache.
        cost_usd: The cost in USD, or None when no price is known (or nothing was priced).
    """

    input_tokens: int = 0
    output_tokens: int = 0
    cache_read_tokens: int = 0
    cache_write_tokens: int = 0
    cost_usd: float | None = None

    def __add__(self, other: Usage) -> Usage:
        cost = None
        if self.cost_usd is not None or other.cost_usd is not None:
            cost = (self.cost_usd or 0.0) + (other.cost_usd or 0.0)
        return Usage(
            self.input_tokens + other.input_tokens,
            self.output_tokens + other.output_tokens,
            self.cache_read_tokens + other.cache_read_tokens,
            self.cache_write_tokens + other.cache_write_tokens,
            cost,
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
        uncached = self.input_tokens - self.cache_read_tokens - self.cache_write_tokens
        total = (
            uncached * prices.input
            + self.output_tokens * prices.output
            + self.cache_read_tokens * read
            + self.cache_write_tokens * write
        )
        return total / 1_000_000

    def priced(self, prices: Prices | Mapping[str, float] | None) -> Usage:
        """The same tokens with ``cost_usd`` set from ``prices`` (None when unknown)."""
        return replace(self, cost_usd=self.cost(prices))
