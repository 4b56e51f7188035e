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

The options' ``profile`` (:mod:`currigen.domains.navigation._profile`) picks the simulator,
the genotype's operators, the archive's rules and the descriptors: ``paper`` (the default)
as above, ``jgea`` and ``jgea-jan29`` as the authors' code (descriptors divided by the arena's
extent, in JGEA's y-downward frame).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from currigen.curriculum import Progression
from currigen.domains.navigation._inputs import NAVIGATION_INPUTS
from currigen.domains.navigation._profile import (
    DEFAULT_PROFILE,
    policy_record,
    profile_defaults,
    profile_named,
)
from currigen.domains.navigation.arena import Arena
from currigen.domains.navigation.sim import EpisodeBatch, Evaluator, SimConfig
from currigen.gp import (
    JgeaTreeGenotype,
    MutationConfig,
    Tree,
    TreeGenotype,
    TreeShape,
    save_policy,
)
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

#: A grid's cell side under the jgea profiles, metres: JGEA's ``fromString`` default.
JGEA_CELL_SIZE = 0.1


@dataclass(frozen=True)
class NavigationOptions:
    """What a run's ``optimizer`` options may set for navigation.

    Attributes:
        map_elites: MAP-Elites settings (``n_pop``, ``n_batch``, ``bins``,
            ``warm_elite_fraction``, and the rules the profile sets).
        descriptor_range: Domain of both descriptors (the final x and y gap to the target,
            averaged over the bag), metres (under ``jgea``: divided by the arena's extent);
            values outside fall in the edge bins.
        shape: Tree language and builder parameters.
        mutation: Mutation operator parameters (under ``jgea`` only ``constant_sigma``, the
            warm start's constant mutation).
        sim: Simulation parameters (the ``paper`` simulator's).
        profile: ``paper``, ``jgea`` or ``jgea-jan29`` (see the module docstring).
        cell_size: A grid's cell side under the ``jgea`` profiles, metres (JGEA's 0.1 makes a
            15 x 15 grid 1.5 m a side); the ``paper`` profile's grids are always 1 m.
    """

    map_elites: MapElitesConfig = field(default_factory=MapElitesConfig)
    descriptor_range: tuple[float, float] = (-0.5, 0.5)
    shape: TreeShape = field(default_factory=TreeShape)
    mutation: MutationConfig = field(default_factory=MutationConfig)
    sim: SimConfig = field(default_factory=SimConfig)
    profile: str = DEFAULT_PROFILE
    cell_size: float = JGEA_CELL_SIZE

    @property
    def is_jgea(self) -> bool:
        """Whether the run follows the authors' code (``jgea`` or ``jgea-jan29``)."""
        return profile_named(self.profile).is_jgea

    @classmethod
    def from_mapping(cls, options: Mapping[str, Any]) -> NavigationOptions:
        """Options from a run configuration: ``profile``, MAP-Elites fields,
        ``descriptor_range``, ``cell_size``, and ``shape``, ``mutation`` and ``sim`` (the last
        three as mappings of their fields). The profile's own settings
        (:func:`~currigen.domains.navigation._profile.profile_defaults`) apply unless an
        option sets them.

        Raises:
            ValueError: an unknown option or profile, naming the valid ones, or an option
                the profile has no use for.
        """
        me_fields = {f.name for f in dataclasses.fields(MapElitesConfig)}
        nested = {"shape": TreeShape, "mutation": MutationConfig, "sim": SimConfig}
        valid = sorted(me_fields | set(nested) | {"descriptor_range", "profile", "cell_size"})
        unknown = sorted(set(options) - set(valid))
        if unknown:
            raise ValueError(
                f"unknown optimizer option(s) {', '.join(unknown)}; valid: {', '.join(valid)}"
            )
        profile = profile_named(options.get("profile", DEFAULT_PROFILE))
        _check_profile_options(profile.name, profile.is_jgea, options)
        options = {**profile_defaults(profile), **options}
        parts: dict[str, Any] = {
            "map_elites": MapElitesConfig(**{k: v for k, v in options.items() if k in me_fields}),
            "profile": profile.name,
        }
        if "cell_size" in options:
            parts["cell_size"] = _cell_size(options["cell_size"])
        for key, kind in nested.items():
            if key in options:
                value = options[key]
                parts[key] = value if isinstance(value, kind) else kind(**dict(value))
        if "descriptor_range" in options:
            lo, hi = options["descriptor_range"]
            parts["descriptor_range"] = (float(lo), float(hi))
        return cls(**parts)


def _cell_size(value: Any) -> float:
    try:
        size = float(value)
    except (TypeError, ValueError):
        size = float("nan")
    if not (size > 0 and size < float("inf")):
        raise ValueError(
            f"cell_size must be a positive number of metres (JGEA's default is "
            f"{JGEA_CELL_SIZE}), not {str(value)[:40]!r}"
        )
    return size


def _check_profile_options(name: str, is_jgea: bool, options: Mapping[str, Any]) -> None:
    """Refuses options that mean nothing under the profile, rather than ignore them."""
    if not is_jgea and "cell_size" in options:
        raise ValueError(
            f"cell_size applies to the jgea profiles (a grid's cell side in JGEA); under "
            f"{name!r} a grid is always 1 m a side. Set profile = 'jgea' or drop cell_size"
        )
    mutation = options.get("mutation")
    if is_jgea and isinstance(mutation, Mapping) and "subtree_probability" in mutation:
        raise ValueError(
            f"mutation.subtree_probability has no meaning under {name!r}: JGEA's MAP-Elites "
            "mutates by subtree mutation only (constant mutation runs in the warm start)"
        )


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
        self.evaluator = evaluator or make_evaluator(self.options)
        if self.options.is_jgea:
            sigma = self.options.mutation.constant_sigma
            self.genotype = JgeaTreeGenotype(self.options.shape, constant_sigma=sigma)
        else:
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
            **policy_record(self.options.profile, elite.solution),
            "fitness": elite.fitness,
            "case_names": list(case_names),
            "case_fitness": elite.case_fitness.tolist(),
            "case_final_distance": elite.case_quality.tolist(),
            "descriptors": elite.descriptors.tolist(),
            "evaluations": evaluations,
            "source": "currigen run",
        }
        save_policy(path, elite.solution, input_names=NAVIGATION_INPUTS.names, **meta)


def make_evaluator(options: NavigationOptions):
    """The batch evaluator of the options' profile (its cache spans the stages of a run)."""
    if options.is_jgea:
        from currigen.domains.navigation._jgea_batch import JgeaEvaluator

        operators = profile_named(options.profile).operators
        return JgeaEvaluator(operators=operators, cell_size=options.cell_size)
    return Evaluator(config=options.sim)


def bag_evaluation(batch: EpisodeBatch, arenas: Sequence[Arena]) -> BagEvaluation:
    """An episode batch in the MAP-Elites contract (the descriptors are the final gaps).

    A batch that carries its own descriptors (the jgea profile's, divided by the extent in
    JGEA's frame) gives those; otherwise they are the final robot - target offsets.
    """
    if batch.descriptors is not None:
        descriptors = batch.descriptors
    else:
        targets = np.array([a.target for a in arenas], dtype=np.float64)
        descriptors = batch.final_position - targets[None, :, :]
    return BagEvaluation(
        fitness=batch.fitness,
        quality=batch.final_distance,
        solved=batch.reached,
        descriptors=descriptors,
        # The jgea simulator records no minimum distance: what a batch lacks is left out.
        extras={n: getattr(batch, n) for n in EXTRAS if getattr(batch, n) is not None},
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


__all__ = [
    "EXTRAS",
    "JGEA_CELL_SIZE",
    "IterationInfo",
    "NavigationOptions",
    "NavigationProblem",
    "bag_evaluation",
    "make_evaluator",
    "train_stage",
]
