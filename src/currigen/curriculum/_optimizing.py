"""Optimizer-side contracts: a stage on a bag of cases, its saved state, probes, assessment."""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Protocol, runtime_checkable

import numpy as np

from currigen.curriculum._cases import Domain


@dataclass(frozen=True)
class Progression:
    """Quality of the best-so-far policy over one stage.

    Attributes:
        evaluations: ``(I,)`` evaluations spent after each iteration.
        quality: ``(I, C)`` per-case quality of the best-so-far policy.
        fitness: ``(I, C)`` per-case fitness of the best-so-far policy.
    """

    evaluations: np.ndarray
    quality: np.ndarray
    fitness: np.ndarray


@dataclass(frozen=True)
class StageOutcome:
    """What an optimizer stage produced, in domain-free numbers.

    Attributes:
        quality: ``(C,)`` quality of the stage's best policy on each case of the bag.
        fitness: ``(C,)`` fitness of the best policy on each case.
        best_fitness: Fitness of the best policy on the whole bag (what the optimizer minimized).
        evaluations: Fitness evaluations spent.
        wall_time_s: Seconds spent optimizing.
        progression: The per-iteration record.
        reached: ``(C,)`` whether the policy solved each case (domain's own notion).
        state: Opaque optimizer result; only the optimizer reads it.
    """

    quality: tuple[float, ...]
    fitness: tuple[float, ...]
    best_fitness: float
    evaluations: int
    wall_time_s: float
    progression: Progression
    reached: tuple[bool, ...]
    state: Any = field(repr=False, default=None)


@dataclass(frozen=True)
class ProbeResult:
    """Quality of the current policies on candidate cases (lower is better).

    Attributes:
        best: ``(n,)`` quality of the best policy (s*) on each candidate.
        elites: ``(k, n)`` quality of the top-k elites (best first) on each candidate.
    """

    best: np.ndarray
    elites: np.ndarray


CaseProbe = Callable[[Sequence[Any]], ProbeResult]
"""Scores candidate cases with the current policies; given to teachers with the feedback."""

OnProgress = Callable[[int, Sequence[float]], None]
"""Called by an optimizer as ``on_progress(evaluations_so_far, per_case_quality)``."""


@dataclass(frozen=True)
class Assessment:
    """Held-out measurements of one stage's results (never shown to a teacher).

    Attributes:
        metrics: JSON-ready mapping with ``f_train``, ``f_test``, ``archive_best_test``,
            ``quality_mean``, ``train`` and ``test`` (see docs/architecture.md).
        test_png: The best policy's behaviour on the held-out cases, or None.
    """

    metrics: Mapping[str, Any]
    test_png: bytes | None


@runtime_checkable
class Optimizer(Protocol):
    """Runs stages on accumulating bags, warm-started from the previous stage's saved state."""

    def run_stage(
        self,
        cases: Sequence[Any],
        *,
        evaluations: int,
        seed: int,
        warm_start: Any | None,
        on_progress: OnProgress | None = None,
    ) -> StageOutcome:
        """Optimize on ``cases``; ``warm_start`` is a state from :meth:`load_state`, or None."""
        ...

    def save_state(self, outcome: StageOutcome, folder: Path) -> None:
        """Write everything needed to warm-start and to report (archive, best, progression)."""
        ...

    def load_state(self, folder: Path) -> Any:
        """Read back what :meth:`save_state` wrote; the loop warm-starts only from this."""
        ...

    def save_best(self, state: Any, path: Path) -> None:
        """Write the stage's best policy to ``path`` (the run's ``best.json``), atomically."""
        ...

    def render_progression(
        self, state: Any, case_names: Sequence[str], *, max_side_px: int | None = None
    ) -> bytes:
        """PNG: quality against evaluations, one line per case, legend ``case_names``.

        ``max_side_px`` (passed only when the run sets ``image_size``) caps the image's longest
        side, for providers that bill images by their pixels.
        """
        ...

    def render_behaviour(
        self,
        state: Any,
        cases: Sequence[Any],
        case_names: Sequence[str],
        *,
        max_side_px: int | None = None,
    ) -> bytes:
        """PNG: the best policy's behaviour on every training case (``max_side_px`` as above)."""
        ...

    def probe(self, state: Any, *, top_k: int = 8) -> CaseProbe:
        """A scorer of candidate cases by the best policy and the top-k elites of ``state``."""
        ...


@runtime_checkable
class Assessor(Protocol):
    """Measures generalization on held-out cases that it alone holds."""

    def assess(self, state: Any, cases: Sequence[Any], case_names: Sequence[str]) -> Assessment:
        """Score the stage's best policy and archive on the training bag and the held-out set."""
        ...


@dataclass(frozen=True)
class DomainPlugin:
    """The parts a domain contributes to a run."""

    domain: Domain
    optimizer: Optimizer
    assessor: Assessor


PluginFactory = Callable[[str, Mapping[str, Any]], DomainPlugin]
"""``factory(test_cases_spec, optimizer_options) -> DomainPlugin``."""
