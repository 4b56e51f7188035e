"""Settings of MAP-Elites on a bag of cases (design §5)."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class MapElitesConfig:
    """MAP-Elites settings, independent of the domain and of the genotype.

    Attributes:
        n_pop: Size of the initial population of a stage.
        n_batch: Children per iteration (each from a uniformly drawn elite).
        bins: Bins per descriptor; values outside a descriptor's range fall in its edge bins.
        warm_elite_fraction: Fraction of ``n_pop`` taken from the best previous elites; as
            many of their mutants follow, and fresh solutions fill the rest.
    """

    n_pop: int = 100
    n_batch: int = 100
    bins: int = 10
    warm_elite_fraction: float = 0.25

    def __post_init__(self) -> None:
        if self.n_pop < 1 or self.n_batch < 1:
            raise ValueError(f"n_pop and n_batch must be >= 1, got {self.n_pop}, {self.n_batch}")
        if self.bins < 1:
            raise ValueError(f"bins must be >= 1, got {self.bins}")
        if not 0.0 <= self.warm_elite_fraction <= 0.5:
            raise ValueError("warm_elite_fraction must lie in [0, 0.5] (elites + mutants <= n_pop)")


def check_ranges(ranges) -> tuple[tuple[float, float], ...]:
    """Descriptor ranges as a tuple of ``(low, high)`` pairs with ``low < high``."""
    out = tuple((float(lo), float(hi)) for lo, hi in ranges)
    if not out:
        raise ValueError("give at least one descriptor range (low, high)")
    for lo, hi in out:
        if not lo < hi:
            raise ValueError(
                f"a descriptor range must be (low, high) with low < high, got {lo, hi}"
            )
    return out
