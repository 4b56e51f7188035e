"""One MAP-Elites stage on a bag of cases, optionally warm-started (design §5), in ask/tell form.

The stage never evaluates: :meth:`MapElitesStage.ask` hands out solutions, the caller evaluates
them on its bag (any domain, any simulator) and passes the :class:`BagEvaluation` to
:meth:`MapElitesStage.tell`. :func:`run_stage` is that loop with an evaluation callback.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from currigen.curriculum import Progression
from currigen.qd._archive import ArchiveSnapshot, BagArchive, Elite
from currigen.qd._config import MapElitesConfig
from currigen.qd._evaluation import BagEvaluation, EvaluateBag
from currigen.qd._genotype import Genotype


@dataclass(frozen=True)
class IterationInfo:
    """What a progress callback learns after every iteration."""

    evaluations: int
    budget: int
    best_fitness: float
    best_case_quality: np.ndarray
    archive_size: int


@dataclass(frozen=True)
class StageResult:
    """Outcome of one stage.

    Attributes:
        best: ``s*``, the elite with the lowest ``f`` on the bag.
        best_fitness: ``f(s*; C)``.
        per_case_fitness: ``(C,)`` per-case fitness of ``s*``.
        per_case_quality: ``(C,)`` per-case quality of ``s*``.
        descriptors: ``(D,)`` of ``s*``.
        evaluations: Fitness evaluations used (each is one evaluation on every case).
        wall_time_s: Seconds spent in the stage, evaluation included.
        progression: Per-iteration record of ``s*``.
        archive: Snapshot of the final archive.
    """

    best: Any
    best_fitness: float
    per_case_fitness: np.ndarray
    per_case_quality: np.ndarray
    descriptors: np.ndarray
    evaluations: int
    wall_time_s: float
    progression: Progression
    archive: ArchiveSnapshot


def warm_start_population(
    previous: ArchiveSnapshot,
    rng: np.random.Generator,
    config: MapElitesConfig,
    genotype: Genotype,
) -> list[Any]:
    """The initial population of a warm-started stage.

    ``"elites"`` (design §5): the best ``n_pop/4`` previous elites, one mutant of each, then
    fresh solutions up to ``n_pop``. ``"seeded"``: :func:`seeded_population` with those
    elites, best first, as the seeds.
    """
    k = int(config.n_pop * config.warm_elite_fraction)
    elites = [e.solution for e in previous.best_k(k)]
    if config.warm_start == "seeded":
        return seeded_population(elites, rng, config, genotype)
    mutants = genotype.mutate_all(rng, elites)
    fresh = genotype.random(rng, config.n_pop - len(elites) - len(mutants))
    return elites + mutants + fresh


def _java_round(x: float) -> int:
    return int(np.floor(x + 0.5))  # java.lang.Math.round(double)


def seeded_population(
    seeds: Sequence[Any],
    rng: np.random.Generator,
    config: MapElitesConfig,
    genotype: Genotype,
) -> list[Any]:
    """JGEA's seeded factory (``Representation.seeded`` in jgea.experimenter at 15a32de1).

    Of ``n = n_pop``: the seeds as they are, repeated until there are ``round(n *
    seeded_rate)`` and cut to that many; then ``round(n * mutated_rate)`` mutants, each of a
    seed drawn uniformly with replacement, by one of the genotype's operators drawn uniformly
    (``mutate_any_all``; a genotype without it uses ``mutate_all``); then fresh solutions up
    to ``n``. No seeds: all fresh.
    """
    n = config.n_pop
    if not seeds:
        return genotype.random(rng, n)
    n_seeded = _java_round(n * config.seeded_rate)
    n_mutated = _java_round(n * config.mutated_rate)
    copies = list(seeds) * -(-n_seeded // len(seeds))
    population = copies[:n_seeded]
    parents = [seeds[i] for i in rng.integers(len(seeds), size=n_mutated).tolist()]
    mutate_any = getattr(genotype, "mutate_any_all", genotype.mutate_all)
    population += mutate_any(rng, parents)
    if len(population) < n:
        population += genotype.random(rng, n - len(population))
    return population[:n]


class MapElitesStage:
    """MAP-Elites on one bag, driven by the caller: ``ask`` solutions, ``tell`` their results.

    Args:
        genotype: Makes, mutates and saves solutions.
        case_names: The C cases of the bag, in the order of the evaluation columns.
        descriptor_ranges: ``(low, high)`` of each of the D descriptors.
        evaluations: Budget of evaluations, the initial population included.
        seed: Seed, ``SeedSequence`` or ``Generator`` of this stage's randomness.
        config: MAP-Elites settings.
        warm_start: The previous stage's archive; None (or an empty one) starts afresh.

    The first ``ask`` returns the initial population (fresh, or the warm start); every later
    one returns ``n_batch`` mutants of elites drawn uniformly with replacement (fewer at the end
    of the budget). Every random draw comes from the stage's generator, in that order.
    """

    def __init__(
        self,
        *,
        genotype: Genotype,
        case_names: Sequence[str],
        descriptor_ranges: Sequence[tuple[float, float]],
        evaluations: int,
        seed: int | np.random.SeedSequence | np.random.Generator,
        config: MapElitesConfig | None = None,
        warm_start: ArchiveSnapshot | None = None,
    ) -> None:
        if evaluations < 1:
            raise ValueError(f"evaluations must be >= 1, got {evaluations}")
        if not case_names:
            raise ValueError("the bag of cases is empty; give at least one case")
        self.config = config or MapElitesConfig()
        self.genotype = genotype
        self.case_names = tuple(case_names)
        self.budget = int(evaluations)
        self.used = 0
        self._rng = seed if isinstance(seed, np.random.Generator) else np.random.default_rng(seed)
        self._warm_start = warm_start
        self._archive = BagArchive(
            len(self.case_names),
            bins=self.config.bins,
            ranges=descriptor_ranges,
            replace_on_tie=self.config.replace_on_tie,
            binning=self.config.binning,
        )
        self._asked: list[Any] | None = None
        self._best: Elite | None = None
        self._records: dict[str, list] = {k: [] for k in Progression.__dataclass_fields__}
        self._started = time.perf_counter()

    @property
    def done(self) -> bool:
        """Whether the budget is spent."""
        return self.used >= self.budget

    def ask(self) -> list[Any]:
        """The next solutions to evaluate on the bag.

        Raises:
            RuntimeError: ``ask`` was called twice without ``tell``, or the budget is spent.
        """
        if self._asked is not None:
            raise RuntimeError(
                "ask() was called twice without tell(); evaluate the solutions of the first "
                "ask() and pass their BagEvaluation to tell()"
            )
        if self.done:
            raise RuntimeError(f"the budget of {self.budget} evaluations is spent; read result()")
        cfg, rng = self.config, self._rng
        if self.used == 0:
            warm = self._warm_start
            if warm is None or not warm.elites:
                population = self.genotype.random(rng, cfg.n_pop)
            else:
                population = warm_start_population(warm, rng, cfg, self.genotype)
            population = population[: self.budget]
        else:
            parents = self._archive.sample(rng, min(cfg.n_batch, self.budget - self.used))
            population = self.genotype.mutate_all(rng, parents)
        self._asked = population
        return list(population)

    def tell(self, evaluation: BagEvaluation) -> IterationInfo:
        """Insert the evaluated solutions of the last ``ask`` and record ``s*``.

        Raises:
            RuntimeError: ``tell`` was called without ``ask``.
            ValueError: the evaluation does not have one row per solution and one column per
                case of the bag.
        """
        if self._asked is None:
            raise RuntimeError(
                "tell() was called without calling ask(); ask() for solutions, evaluate them "
                "and tell() their BagEvaluation"
            )
        expected = (len(self._asked), len(self.case_names))
        if evaluation.shape != expected:
            raise ValueError(
                f"the evaluation is {evaluation.shape} but ask() gave {expected[0]} solutions "
                f"for a bag of {expected[1]} cases; evaluate every solution on every case"
            )
        fitness = evaluation.fitness.mean(axis=1)
        descriptors = evaluation.descriptors.mean(axis=1)
        self._archive.insert(
            self._asked, fitness, descriptors, evaluation.fitness, evaluation.quality
        )
        self.used += len(self._asked)
        self._asked = None
        best = self._archive.best()
        self._best = best
        for key, value in (
            ("evaluations", self.used),
            ("fitness", best.case_fitness),
            ("quality", best.case_quality),
            ("best_fitness", best.fitness),
            ("archive_size", len(self._archive)),
        ):
            self._records[key].append(value)
        return IterationInfo(
            self.used, self.budget, best.fitness, best.case_quality, len(self._archive)
        )

    def result(self) -> StageResult:
        """The stage's outcome so far (at least one ``tell`` is needed)."""
        best = self._best
        if best is None:
            raise RuntimeError("no solution was evaluated yet; ask(), evaluate and tell() first")
        return StageResult(
            best=best.solution,
            best_fitness=best.fitness,
            per_case_fitness=best.case_fitness,
            per_case_quality=best.case_quality,
            descriptors=best.descriptors,
            evaluations=self.used,
            wall_time_s=time.perf_counter() - self._started,
            progression=Progression(**{k: np.array(v) for k, v in self._records.items()}),
            archive=self._archive.snapshot(self.case_names),
        )


def run_stage(
    evaluate: EvaluateBag,
    *,
    genotype: Genotype,
    case_names: Sequence[str],
    descriptor_ranges: Sequence[tuple[float, float]],
    evaluations: int,
    seed: int | np.random.SeedSequence | np.random.Generator,
    config: MapElitesConfig | None = None,
    warm_start: ArchiveSnapshot | None = None,
    on_iteration: Callable[[IterationInfo], None] | None = None,
) -> StageResult:
    """Runs MAP-Elites on a bag for a budget of evaluations (see :class:`MapElitesStage`).

    Args:
        evaluate: ``evaluate(solutions) -> BagEvaluation`` on the bag ``case_names`` names.
        on_iteration: Called after every iteration, e.g. for a progress bar.

    The other arguments are those of :class:`MapElitesStage`.
    """
    stage = MapElitesStage(
        genotype=genotype,
        case_names=case_names,
        descriptor_ranges=descriptor_ranges,
        evaluations=evaluations,
        seed=seed,
        config=config,
        warm_start=warm_start,
    )
    while not stage.done:
        info = stage.tell(evaluate(stage.ask()))
        if on_iteration is not None:
            on_iteration(info)
    return stage.result()
