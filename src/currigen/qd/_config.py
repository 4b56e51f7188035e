"""Settings of MAP-Elites on a bag of cases (SPEC §5)."""

from __future__ import annotations

from dataclasses import dataclass, field

from currigen.gp import MutationConfig, TreeShape
from currigen.sim import SimConfig


@dataclass(frozen=True)
class MapElitesConfig:
    """MAP-Elites settings.

    Attributes:
        n_pop: Size of the initial population of a stage.
        n_batch: Children per iteration (each from a uniformly drawn elite).
        bins: Bins per descriptor.
        descriptor_range: Domain of both descriptors (final x and y gap to the target,
            averaged over the bag), metres; values outside fall in the edge bins.
        warm_elite_fraction: Fraction of ``n_pop`` taken from the best previous elites; as
            many of their mutants follow, and fresh trees fill the rest.
        shape: Tree language and builder parameters.
        mutation: Mutation operator parameters.
        sim: Simulation parameters.
    """

    n_pop: int = 100
    n_batch: int = 100
    bins: int = 10
    descriptor_range: tuple[float, float] = (-0.5, 0.5)
    warm_elite_fraction: float = 0.25
    shape: TreeShape = field(default_factory=TreeShape)
    mutation: MutationConfig = field(default_factory=MutationConfig)
    sim: SimConfig = field(default_factory=SimConfig)

    def __post_init__(self) -> None:
        if self.n_pop < 1 or self.n_batch < 1:
            raise ValueError(f"n_pop and n_batch must be >= 1, got {self.n_pop}, {self.n_batch}")
        if not 0.0 <= self.warm_elite_fraction <= 0.5:
            raise ValueError("warm_elite_fraction must lie in [0, 0.5] (elites + mutants <= n_pop)")
        lo, hi = self.descriptor_range
        if not lo < hi:
            raise ValueError(f"descriptor_range must be (low, high) with low < high, got {lo, hi}")
