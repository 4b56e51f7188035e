"""What a domain gives the generic MAP-Elites optimizer and assessor: a :class:`BagProblem`."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any, Protocol, runtime_checkable

from currigen.curriculum import Progression
from currigen.qd._archive import Elite
from currigen.qd._evaluation import BagEvaluation
from currigen.qd._genotype import Genotype


@runtime_checkable
class BagProblem(Protocol):
    """A domain's side of MAP-Elites on a bag of cases.

    Attributes:
        genotype: How solutions are made, mutated and saved.
        descriptor_ranges: ``(low, high)`` of each descriptor the evaluation returns.

    Only :meth:`evaluate` runs while optimizing; the other methods write what a stage leaves
    behind. Everything the optimizer records about quality comes from ``evaluate``, so the
    domain's notion of fitness, quality and "solved" is defined in one place.
    """

    genotype: Genotype
    descriptor_ranges: tuple[tuple[float, float], ...]

    def evaluate(self, solutions: Sequence[Any], cases: Sequence[Any]) -> BagEvaluation:
        """Every solution on every case: ``(P, C)`` results."""
        ...

    def render_progression(self, progression: Progression, case_names: Sequence[str]) -> bytes:
        """PNG: quality of the best-so-far solution against evaluations, one line per case.

        A problem that can draw at a given size also takes ``max_side_px`` (the longest side in
        pixels); it is passed only when a run sets ``image_size``.
        """
        ...

    def render_behaviour(
        self, solution: Any, cases: Sequence[Any], case_names: Sequence[str]
    ) -> bytes:
        """PNG: what ``solution`` does on each case (the behaviour image; ``max_side_px`` as
        above)."""
        ...

    def save_best(
        self, elite: Elite, path: Path, *, case_names: Sequence[str], evaluations: int
    ) -> None:
        """Write the stage's best solution to ``path`` atomically, in the domain's format."""
        ...
