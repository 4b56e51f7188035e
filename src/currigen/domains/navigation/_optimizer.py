"""Navigation as a :class:`currigen.qd.BagProblem`: GP trees driven through the simulator.

This is where navigation's evaluation lives. :class:`NavigationProblem` runs P trees on the C
arenas of a bag with the batch :class:`~currigen.domains.navigation.sim.Evaluator` and reports, per
tree and arena,
the fitness ``f_single`` (:func:`currigen.domains.navigation.sim.episode_fitness`), the quality
(the final
distance ``d(600)``, metres), whether the target was reached, the descriptors (the final
``x - x_target`` and ``y - y_target``; MAP-Elites averages them over the bag) and the rest of the
episode record as extras. The generic :class:`~currigen.qd.MapElitesOptimizer` and
:class:`~currigen.qd.MapElitesAssessor` do everything else.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from currigen.curriculum import Progression
from currigen.domains.navigation.arena import Arena
from currigen.domains.navigation.sim import EpisodeBatch, Evaluator, SimConfig
from currigen.gp import MutationConfig, Tree, TreeGenotype, TreeShape, save_policy
from currigen.qd import (
    ArchiveSnapshot,
    BagEvaluation,
    Elite,
    IterationInfo,
    MapElitesConfig,
    StageResult,
    run_stage,
)

#: Per-episode numbers kept in the per-case scores besides fitness, quality and "solved".
EXTRAS = ("final_distance", "mean_distance", "min_distance", "collisions")


@dataclass(frozen=True)
class NavigationOptions:
    """What a run's ``optimizer`` options may set for navigation.

    Attributes:
        map_elites: MAP-Elites settings (``n_pop``, ``n_batch``, ``bins``,
            ``warm_elite_fraction``).
        descriptor_range: Domain of both descriptors (the final x and y gap to the target,
            averaged over the bag), metres; values outside fall in the edge bins.
        shape: Tree language and builder parameters.
        mutation: Mutation operator parameters.
        sim: Simulation parameters.
    """

    map_elites: MapElitesConfig = field(default_factory=MapElitesConfig)
    descriptor_range: tuple[float, float] = (-0.5, 0.5)
    shape: TreeShape = field(default_factory=TreeShape)
    mutation: MutationConfig = field(default_factory=MutationConfig)
    sim: SimConfig = field(default_factory=SimConfig)

    @classmethod
    def from_mapping(cls, options: Mapping[str, Any]) -> NavigationOptions:
        """Options from a run configuration: MAP-Elites fields, ``descriptor_range``,
        ``shape``, ``mutation`` and ``sim`` (the last three as mappings of their fields).

        Raises:
            ValueError: an unknown option, naming the valid ones.
        """
        me_fields = {f.name for f in dataclasses.fields(MapElitesConfig)}
        nested = {"shape": TreeShape, "mutation": MutationConfig, "sim": SimConfig}
        valid = sorted(me_fields | set(nested) | {"descriptor_range"})
        unknown = sorted(set(options) - set(valid))
        if unknown:
            raise ValueError(
                f"unknown optimizer option(s) {', '.join(unknown)}; valid: {', '.join(valid)}"
            )
        parts: dict[str, Any] = {
            "map_elites": MapElitesConfig(**{k: v for k, v in options.items() if k in me_fields})
        }
        for key, kind in nested.items():
            if key in options:
                value = options[key]
                parts[key] = value if isinstance(value, kind) else kind(**dict(value))
        if "descriptor_range" in options:
            lo, hi = options["descriptor_range"]
            parts["descriptor_range"] = (float(lo), float(hi))
        return cls(**parts)


class NavigationProblem:
    """GP navigation policies on arenas, for the generic MAP-Elites optimizer and assessor.

    Args:
        options: Tree, mutation, simulation and descriptor settings.
        evaluator: The batch evaluator (its cache spans the stages of a run); a new one by
            default.
    """

    def __init__(
        self, options: NavigationOptions | None = None, *, evaluator: Evaluator | None = None
    ) -> None:
        self.options = options or NavigationOptions()
        self.evaluator = evaluator or Evaluator(config=self.options.sim)
        self.genotype = TreeGenotype(self.options.shape, self.options.mutation)
        self.descriptor_ranges = (self.options.descriptor_range,) * 2

    def evaluate(self, solutions: Sequence[Tree], cases: Sequence[Arena]) -> BagEvaluation:
        """Every tree on every arena (one episode each, cached by the evaluator)."""
        arenas = list(cases)
        return bag_evaluation(self.evaluator.evaluate(list(solutions), arenas), arenas)

    def render_progression(
        self, progression: Progression, case_names: Sequence[str], *, max_side_px=None
    ) -> bytes:
        from currigen.domains.navigation._plots import progression_png

        return progression_png(
            progression.evaluations, progression.quality, list(case_names), max_side_px=max_side_px
        )

    def render_behaviour(
        self, solution: Tree, cases: Sequence[Arena], case_names: Sequence[str], *, max_side_px=None
    ) -> bytes:
        from currigen.domains.navigation._plots import behaviour_png

        batch = self.evaluator.evaluate([solution], list(cases), trajectories=True)
        return behaviour_png(list(cases), batch, list(case_names), max_side_px=max_side_px)

    def save_best(
        self, elite: Elite, path: Path, *, case_names: Sequence[str], evaluations: int
    ) -> None:
        """s* as a policy file, written by :func:`currigen.gp.save_policy` like ``train``."""
        meta = {
            "fitness": elite.fitness,
            "case_names": list(case_names),
            "case_fitness": elite.case_fitness.tolist(),
            "case_final_distance": elite.case_quality.tolist(),
            "descriptors": elite.descriptors.tolist(),
            "evaluations": evaluations,
            "source": "currigen run",
        }
        save_policy(path, elite.solution, **meta)


def bag_evaluation(batch: EpisodeBatch, arenas: Sequence[Arena]) -> BagEvaluation:
    """An episode batch in the MAP-Elites contract (the descriptors are the final gaps)."""
    targets = np.array([a.target for a in arenas], dtype=np.float64)
    return BagEvaluation(
        fitness=batch.fitness,
        quality=batch.final_distance,
        solved=batch.reached,
        descriptors=batch.final_position - targets[None, :, :],
        extras={name: getattr(batch, name) for name in EXTRAS},
    )


def train_stage(
    arenas: Sequence[Arena],
    *,
    evaluations: int,
    seed: int | np.random.SeedSequence | np.random.Generator,
    options: NavigationOptions | None = None,
    warm_start: ArchiveSnapshot | None = None,
    evaluator: Evaluator | None = None,
    on_iteration=None,
    case_names: Sequence[str] | None = None,
) -> StageResult:
    """One MAP-Elites stage of GP navigation policies on the bag ``arenas``.

    Args:
        arenas: The bag C.
        evaluations: Budget, the initial population included.
        seed: Seed, ``SeedSequence`` or ``Generator`` of the stage.
        options: Navigation and MAP-Elites settings.
        warm_start: The previous stage's archive; None starts from scratch.
        evaluator: Evaluator to reuse (its cache spans stages); a new one by default.
        on_iteration: Called with an :class:`~currigen.qd.IterationInfo` after every iteration.
        case_names: Names of the arenas in the snapshot; default ``s0, s1, ...``.
    """
    from currigen.curriculum import case_name

    if not arenas:
        raise ValueError("the bag of cases is empty; give at least one arena")
    problem = NavigationProblem(options, evaluator=evaluator)
    bag = list(arenas)
    names = list(case_names) if case_names else [case_name(i) for i in range(len(bag))]
    return run_stage(
        lambda trees: problem.evaluate(trees, bag),
        genotype=problem.genotype,
        case_names=names,
        descriptor_ranges=problem.descriptor_ranges,
        evaluations=evaluations,
        seed=seed,
        config=problem.options.map_elites,
        warm_start=warm_start,
        on_iteration=on_iteration,
    )


__all__ = ["EXTRAS", "IterationInfo", "NavigationOptions", "NavigationProblem", "bag_evaluation",
           "train_stage"]  # fmt: skip
