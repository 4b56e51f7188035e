"""MAP-Elites (``currigen.qd``) as the loop's optimizer, with its state in the stage folder.

A stage folder holds ``archive.json`` (the archive snapshot, the warm start of the next
stage), ``progression.json`` (s* on every case after every iteration) and ``best.json`` (s* as
a policy file, the format ``currigen train`` writes). Floats are written so that they read back
exactly, and the loop warm-starts only from what it reads back, so a resumed run is identical.
"""

from __future__ import annotations

import dataclasses
import json
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from currigen.arena import Arena
from currigen.curriculum import CaseProbe, OnProgress, ProbeResult, Progression, StageOutcome
from currigen.gp import save_policy
from currigen.qd import ArchiveSnapshot, MapElitesConfig, StageResult, atomic_write_text, run_stage
from currigen.qd import Progression as QdProgression
from currigen.sim import Evaluator


@dataclass(frozen=True)
class NavigationState:
    """A saved stage, read back: the archive and the progression record."""

    archive: ArchiveSnapshot
    progression: QdProgression
    evaluations: int

    @property
    def case_names(self) -> tuple[str, ...]:
        return self.archive.case_names


def map_elites_config(options: Mapping[str, Any]) -> MapElitesConfig:
    """``MapElitesConfig`` from the run's ``optimizer`` options (top-level fields only)."""
    fields = {f.name for f in dataclasses.fields(MapElitesConfig)}
    unknown = sorted(set(options) - fields)
    if unknown:
        raise ValueError(
            f"unknown optimizer option(s) {', '.join(unknown)}; valid: {', '.join(sorted(fields))}"
        )
    return MapElitesConfig(**options)


class NavigationOptimizer:
    """Runs MAP-Elites stages; one result cache spans the stages of a run."""

    def __init__(self, config: MapElitesConfig | None = None):
        self.config = config or MapElitesConfig()
        self.evaluator = Evaluator(config=self.config.sim)

    def run_stage(
        self,
        cases: Sequence[Arena],
        *,
        evaluations: int,
        seed: int,
        warm_start: NavigationState | None,
        on_progress: OnProgress | None = None,
    ) -> StageOutcome:
        callback = None
        if on_progress is not None:

            def callback(info) -> None:
                on_progress(info.evaluations, info.best_case_final_distance.tolist())

        names = [a.name for a in cases]
        result = run_stage(
            list(cases),
            evaluations=evaluations,
            seed=seed,
            config=self.config,
            warm_start=warm_start.archive if warm_start is not None else None,
            evaluator=self.evaluator,
            on_iteration=callback,
            case_names=names,
        )
        best = result.archive.best()
        prog = result.progression
        return StageOutcome(
            quality=tuple(best.case_final_distance.tolist()),
            fitness=tuple(best.case_fitness.tolist()),
            best_fitness=float(best.fitness),
            evaluations=int(result.evaluations),
            wall_time_s=float(result.wall_time_s),
            progression=Progression(prog.evaluations, prog.final_distance, prog.fitness),
            reached=tuple(
                bool(d < self.config.sim.reach_threshold) for d in best.case_final_distance
            ),  # fmt: skip
            state=result,
        )

    def save_state(self, outcome: StageOutcome, folder: Path) -> None:
        result: StageResult = outcome.state
        folder.mkdir(parents=True, exist_ok=True)
        result.archive.save(folder / "archive.json")
        progression = {"case_names": list(result.archive.case_names),
                       **result.progression.to_dict()}  # fmt: skip
        atomic_write_text(folder / "progression.json", json.dumps(progression))
        state = NavigationState(result.archive, result.progression, int(result.evaluations))
        self.save_best(state, folder / "best.json")

    def load_state(self, folder: Path) -> NavigationState:
        archive = ArchiveSnapshot.load(folder / "archive.json")
        data = json.loads((folder / "progression.json").read_text())
        progression = QdProgression.from_dict(data)
        evaluations = int(progression.evaluations[-1]) if len(progression.evaluations) else 0
        return NavigationState(archive, progression, evaluations)

    def save_best(self, state: NavigationState, path: Path) -> None:
        """s* as a policy file, written by :func:`currigen.gp.save_policy` like ``train``."""
        best = state.archive.best()
        meta = {
            "fitness": best.fitness,
            "case_names": list(state.case_names),
            "case_fitness": best.case_fitness.tolist(),
            "case_final_distance": best.case_final_distance.tolist(),
            "descriptors": best.descriptors.tolist(),
            "evaluations": state.evaluations,
            "source": "currigen run",
        }
        save_policy(path, best.tree, **meta)

    def render_progression(
        self, state: NavigationState, case_names: Sequence[str], *, max_side_px=None
    ) -> bytes:
        from currigen.domains.navigation._plots import progression_png

        prog = state.progression
        return progression_png(
            prog.evaluations, prog.final_distance, list(case_names), max_side_px=max_side_px
        )

    def render_behaviour(
        self,
        state: NavigationState,
        cases: Sequence[Arena],
        case_names: Sequence[str],
        *,
        max_side_px=None,
    ) -> bytes:
        from currigen.domains.navigation._plots import behaviour_png

        best = state.archive.best().tree
        batch = self.evaluator.evaluate([best], list(cases), trajectories=True)
        return behaviour_png(list(cases), batch, list(case_names), max_side_px=max_side_px)

    def probe(self, state: NavigationState, *, top_k: int = 8) -> CaseProbe:
        trees = [e.tree for e in state.archive.best_k(top_k)]  # s* first

        def score(cases: Sequence[Arena]) -> ProbeResult:
            distances = self.evaluator.evaluate(trees, list(cases)).final_distance
            return ProbeResult(best=np.array(distances[0]), elites=np.array(distances))

        return score
