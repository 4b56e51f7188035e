"""Optimizer-side contracts: a stage on a bag of cases, its saved state, probes, assessment."""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Protocol, runtime_checkable

import numpy as np

from currigen._legacy import upgrade_progression
from currigen.curriculum._cases import Domain
from currigen.curriculum._metrics import StageMetrics
from currigen.curriculum._view import DomainView, GenericView


@dataclass(frozen=True)
class Progression:
    """The best-so-far policy ``s*`` over one stage, recorded after every iteration.

    Attributes:
        evaluations: ``(I,)`` fitness evaluations spent after each iteration (the initial
            population is iteration 0).
        fitness: ``(I, C)`` per-case fitness of ``s*``.
        quality: ``(I, C)`` per-case quality of ``s*``.
        best_fitness: ``(I,)`` ``f(s*; C)``, the fitness on the whole bag.
        archive_size: ``(I,)`` solutions the optimizer keeps (occupied archive cells).
    """

    evaluations: np.ndarray
    fitness: np.ndarray
    quality: np.ndarray
    best_fitness: np.ndarray
    archive_size: np.ndarray

    def to_dict(self) -> dict[str, list]:
        """JSON-ready lists, one per field (floats round-trip exactly)."""
        return {k: getattr(self, k).tolist() for k in self.__dataclass_fields__}

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> Progression:
        """Read :meth:`to_dict`'s output (also the ``progression.json`` of format 1)."""
        data = upgrade_progression(dict(data))
        return cls(**{k: np.array(data[k]) for k in cls.__dataclass_fields__})


@dataclass(frozen=True)
class StageOutcome:
    """What an optimizer stage produced, as the loop needs it.

    The loop records ``evaluations`` and hands the outcome back to
    :meth:`Optimizer.save_state`; everything downstream (pictures, assessment, feedback) reads
    the state that :meth:`Optimizer.load_state` returns, exactly as a resumed run would.

    Attributes:
        evaluations: Fitness evaluations spent.
        state: Opaque optimizer result; only the optimizer reads it.
    """

    evaluations: int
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
        metrics: Train and held-out numbers in the domain-neutral contract.
        test_png: The best policy's behaviour on the held-out cases, or None.
        selected: s_v, the archive member chosen on the selection bag, as the optimizer's
            :meth:`Optimizer.save_best` takes it (``elite=``); None when none was chosen.
    """

    metrics: StageMetrics
    test_png: bytes | None = field(default=None, repr=False)
    selected: Any = field(default=None, repr=False)


@runtime_checkable
class Optimizer(Protocol):
    """Runs stages on accumulating bags, warm-started from the previous stage's saved state."""

    def run_stage(
        self,
        cases: Sequence[Any],
        *,
        case_names: Sequence[str],
        evaluations: int,
        seed: int,
        warm_start: Any | None,
        on_progress: OnProgress | None = None,
    ) -> StageOutcome:
        """Optimize on ``cases`` (named ``case_names`` by the loop, ``s0, s1, ...``).

        ``warm_start`` is a state from :meth:`load_state`, or None.
        """
        ...

    def save_state(self, outcome: StageOutcome, folder: Path) -> None:
        """Write everything needed to warm-start and to report (archive, best, progression)."""
        ...

    def load_state(self, folder: Path) -> Any:
        """Read back what :meth:`save_state` wrote; the loop warm-starts only from this."""
        ...

    def save_best(self, state: Any, path: Path) -> None:
        """Write the stage's best policy to ``path`` (the run's ``best.json``), atomically.

        An optimizer whose assessor chooses s_v also takes ``elite=`` (an
        :attr:`Assessment.selected`) and then writes that member instead; the keyword is passed
        only with such a member.
        """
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

    def assess(
        self,
        state: Any,
        cases: Sequence[Any],
        case_names: Sequence[str],
        *,
        picture: bool = True,
    ) -> Assessment:
        """Score the stage's best policy and archive on the training bag and the held-out set.

        ``picture=False`` (passed only by runs that draw what the teacher is sent and no more)
        leaves ``test_png`` None; the numbers are the same either way. An assessor that takes
        ``selection=`` (a bag of cases, never held-out ones) also chooses s_v, the archive
        member with the lowest mean fitness on it, and reports it in
        :attr:`Assessment.selected`, ``metrics.f_val`` and ``metrics.f_val_test``.
        """
        ...


@dataclass(frozen=True)
class DomainPlugin:
    """The parts a domain contributes to a run.

    Attributes:
        domain: Reads, writes, checks and draws cases.
        optimizer: Runs the stages.
        assessor: Holds the held-out cases and scores policies on them.
        view: What people are told about its numbers and policies (the report, the CLI, the
            estimate); :class:`GenericView` when the plug-in gives none.
    """

    domain: Domain
    optimizer: Optimizer
    assessor: Assessor
    view: DomainView = None  # type: ignore[assignment]  # filled in below when not given

    def __post_init__(self) -> None:
        if self.view is None:
            object.__setattr__(self, "view", GenericView(self.domain.name, self.domain))


PluginFactory = Callable[[str | None, Mapping[str, Any]], DomainPlugin]
"""``factory(test_cases_spec, optimizer_options) -> DomainPlugin``.

``test_cases_spec`` None asks for a plug-in without held-out cases (its assessor scores none):
one built to describe, estimate or report, which must not load the test set."""
