"""Settings of MAP-Elites on a bag of cases (design §5)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal


@dataclass(frozen=True)
class MapElitesConfig:
    """MAP-Elites settings, independent of the domain and of the genotype.

    The defaults are design §5 (the paper's text). JGEA's MapElites, as the authors ran it,
    is ``replace_on_tie=False, warm_start="seeded", binning="jgea"``.

    Attributes:
        n_pop: Size of the initial population of a stage.
        n_batch: Children per iteration (each from a uniformly drawn elite).
        bins: Bins per descriptor; values outside a descriptor's range fall in its edge bins.
        warm_elite_fraction: Fraction of ``n_pop`` taken from the best previous elites: the
            warm start's elites (``"elites"``) or its seeds (``"seeded"``).
        replace_on_tie: Whether a newcomer replaces an elite of equal fitness (``f(new) <=
            f(old)``, design §5); False replaces only on a strict improvement, as JGEA's
            archive does.
        warm_start: ``"elites"``: the best previous elites, one mutant of each, then fresh
            solutions (design §5). ``"seeded"``: JGEA's seeded factory, with the best previous
            elites (best first) as the seeds: ``round(n_pop * seeded_rate)`` seeds as they are
            (the list repeated as needed), ``round(n_pop * mutated_rate)`` mutants of seeds
            drawn with replacement, each by one of the genotype's operators drawn uniformly,
            then fresh solutions.
        seeded_rate: Share of seeds copied as they are (``"seeded"`` only).
        mutated_rate: Share of mutants of seeds (``"seeded"`` only).
        binning: ``"pyribs"``: pyribs' ``GridArchive.index_of`` decides a descriptor's bin.
            ``"jgea"``: JGEA's rule, ``min(floor(10 * (clip(v) - low) / (high - low)), 9)``
            for 10 bins, without pyribs' epsilon at the bin edges.
    """

    n_pop: int = 100
    n_batch: int = 100
    bins: int = 10
    warm_elite_fraction: float = 0.25
    replace_on_tie: bool = True
    warm_start: Literal["elites", "seeded"] = "elites"
    seeded_rate: float = 0.01
    mutated_rate: float = 0.49
    binning: Literal["pyribs", "jgea"] = "pyribs"

    def __post_init__(self) -> None:
        if self.n_pop < 1 or self.n_batch < 1:
            raise ValueError(f"n_pop and n_batch must be >= 1, got {self.n_pop}, {self.n_batch}")
        if self.bins < 1:
            raise ValueError(f"bins must be >= 1, got {self.bins}")
        if not 0.0 <= self.warm_elite_fraction <= 0.5:
            raise ValueError("warm_elite_fraction must lie in [0, 0.5] (elites + mutants <= n_pop)")
        if self.warm_start not in ("elites", "seeded"):
            raise ValueError(f"warm_start must be 'elites' or 'seeded', got {self.warm_start!r}")
        if self.binning not in ("pyribs", "jgea"):
            raise ValueError(f"binning must be 'pyribs' or 'jgea', got {self.binning!r}")
        rates = (self.seeded_rate, self.mutated_rate)
        if not (all(0.0 <= r <= 1.0 for r in rates) and sum(rates) <= 1.0):
            raise ValueError(
                "seeded_rate and mutated_rate must lie in [0, 1] with a sum <= 1, got "
                f"{self.seeded_rate} and {self.mutated_rate}"
            )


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
