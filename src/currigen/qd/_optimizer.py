"""MAP-Elites as the curriculum loop's optimizer, for any :class:`BagProblem`.

A stage folder holds ``archive.json`` (the archive snapshot, the warm start of the next stage),
``progression.json`` (``s*`` on every case after every iteration) and ``best.json`` (``s*`` in
the domain's format). Floats are written so that they read back exactly, and the loop
warm-starts only from what it reads back, so a resumed run is identical to a straight one.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from currigen._atomic import atomic_write_text
from currigen.curriculum import CaseProbe, OnProgress, ProbeResult, Progression, StageOutcome
from currigen.qd._archive import ArchiveSnapshot, Elite
from currigen.qd._config import MapElitesConfig
from currigen.qd._problem import BagProblem
from currigen.qd._stage import IterationInfo, StageResult, run_stage


@dataclass(frozen=True)
class MapElitesState:
    """A saved stage, read back: the archive, the progression record and the budget spent."""

    archive: ArchiveSnapshot
    progression: Progression
    evaluations: int

    @property
    def case_names(self) -> tuple[str, ...]:
        return self.archive.case_names


def _size(max_side_px: int | None) -> dict[str, int]:
    # Passed on only when the run sets an image size, so a problem may ignore the option.
    return {} if max_side_px is None else {"max_side_px": max_side_px}


class MapElitesOptimizer:
    """Runs MAP-Elites stages on a domain's :class:`BagProblem`.

    Args:
        problem: The domain's evaluation, genotype, pictures and policy format.
        config: MAP-Elites settings.
    """

    def __init__(self, problem: BagProblem, config: MapElitesConfig | None = None) -> None:
        self.problem = problem
        self.config = config or MapElitesConfig()

    def run_stage(
        self,
        cases: Sequence[Any],
        *,
        case_names: Sequence[str],
        evaluations: int,
        seed: int,
        warm_start: MapElitesState | None,
        on_progress: OnProgress | None = None,
    ) -> StageOutcome:
        callback = None
        if on_progress is not None:

            def callback(info: IterationInfo) -> None:
                on_progress(info.evaluations, info.best_case_quality.tolist())

        bag = list(cases)
        result = run_stage(
            lambda solutions: self.problem.evaluate(solutions, bag),
            genotype=self.problem.genotype,
            case_names=case_names,
            descriptor_ranges=self.problem.descriptor_ranges,
            evaluations=evaluations,
            seed=seed,
            config=self.config,
            warm_start=warm_start.archive if warm_start is not None else None,
            on_iteration=callback,
        )
        return StageOutcome(evaluations=int(result.evaluations), state=result)

    def save_state(self, outcome: StageOutcome, folder: Path) -> None:
        result: StageResult = outcome.state
        folder.mkdir(parents=True, exist_ok=True)
        result.archive.save(folder / "archive.json", self.problem.genotype)
        progression = {
            "case_names": list(result.archive.case_names),
            **result.progression.to_dict(),
        }
        atomic_write_text(folder / "progression.json", json.dumps(progression))
        state = MapElitesState(result.archive, result.progression, int(result.evaluations))
        self.save_best(state, folder / "best.json")

    def load_state(self, folder: Path) -> MapElitesState:
        archive = ArchiveSnapshot.load(folder / "archive.json", self.problem.genotype)
        progression = Progression.from_dict(json.loads((folder / "progression.json").read_text()))
        evaluations = int(progression.evaluations[-1]) if len(progression.evaluations) else 0
        return MapElitesState(archive, progression, evaluations)

    def save_best(self, state: MapElitesState, path: Path, *, elite: Elite | None = None) -> None:
        """Write s* (or ``elite``, e.g. s_v chosen by the assessor) to ``path``."""
        chosen = state.archive.best() if elite is None else elite
        self.problem.save_best(
            chosen, path, case_names=state.case_names, evaluations=state.evaluations
        )

    def render_progression(
        self, state: MapElitesState, case_names: Sequence[str], *, max_side_px: int | None = None
    ) -> bytes:
        size = _size(max_side_px)
        return self.problem.render_progression(state.progression, list(case_names), **size)

    def render_behaviour(
        self,
        state: MapElitesState,
        cases: Sequence[Any],
        case_names: Sequence[str],
        *,
        max_side_px: int | None = None,
    ) -> bytes:
        best = state.archive.best().solution
        size = _size(max_side_px)
        return self.problem.render_behaviour(best, list(cases), list(case_names), **size)

    def probe(self, state: MapElitesState, *, top_k: int = 8) -> CaseProbe:
        solutions = [e.solution for e in state.archive.best_k(top_k)]  # s* first

        def score(cases: Sequence[Any]) -> ProbeResult:
            quality = self.problem.evaluate(solutions, list(cases)).quality
            return ProbeResult(best=np.array(quality[0]), elites=np.array(quality))

        return score
