"""One MAP-Elites stage on a bag of cases, optionally warm-started (SPEC §5)."""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from currigen.gp import Tree, mutate, ramped_half_and_half
from currigen.qd._archive import ArchiveSnapshot, BagArchive
from currigen.qd._config import MapElitesConfig
from currigen.sim import Evaluator


@dataclass(frozen=True)
class Progression:
    """Per-iteration record of the best-so-far policy ``s*`` on every case.

    Attributes:
        evaluations: ``(I,)`` fitness evaluations used after each iteration (the initial
            population counts as iteration 0).
        fitness: ``(I, C)`` ``f_single`` of ``s*`` on each case.
        final_distance: ``(I, C)`` final distance of ``s*`` on each case, metres.
        best_fitness: ``(I,)`` ``f(s*; C)``.
        archive_size: ``(I,)`` occupied cells.
    """

    evaluations: np.ndarray
    fitness: np.ndarray
    final_distance: np.ndarray
    best_fitness: np.ndarray
    archive_size: np.ndarray

    def to_dict(self) -> dict:
        return {k: getattr(self, k).tolist() for k in self.__dataclass_fields__}

    @classmethod
    def from_dict(cls, data: dict) -> Progression:
        return cls(**{k: np.array(data[k]) for k in cls.__dataclass_fields__})


@dataclass(frozen=True)
class IterationInfo:
    """What a progress callback learns after every iteration."""

    evaluations: int
    budget: int
    best_fitness: float
    best_case_final_distance: np.ndarray
    archive_size: int


@dataclass(frozen=True)
class StageResult:
    """Outcome of one stage.

    Attributes:
        best: ``s*``, the elite with the lowest ``f`` on the bag.
        best_fitness: ``f(s*; C)``.
        per_case_fitness: ``(C,)`` ``f_single(s*; c)``.
        per_case_final_distance: ``(C,)`` final distance of ``s*``, metres.
        descriptors: ``(2,)`` of ``s*``.
        evaluations: Fitness evaluations used (each is |C| episodes).
        wall_time_s: Seconds spent in the stage.
        progression: Per-iteration record.
        archive: Snapshot of the final archive.
        episodes_simulated: Episodes actually simulated (the rest came from the cache).
    """

    best: Tree
    best_fitness: float
    per_case_fitness: np.ndarray
    per_case_final_distance: np.ndarray
    descriptors: np.ndarray
    evaluations: int
    wall_time_s: float
    progression: Progression
    archive: ArchiveSnapshot
    episodes_simulated: int


def warm_start_population(
    previous: ArchiveSnapshot, rng: np.random.Generator, config: MapElitesConfig
) -> list[Tree]:
    """The initial population of a warm-started stage.

    The best ``n_pop/4`` previous elites, one mutant of each, then fresh ramped
    half-and-half trees up to ``n_pop``.
    """
    k = int(config.n_pop * config.warm_elite_fraction)
    elites = [e.tree for e in previous.best_k(k)]
    mutants = [mutate(rng, t, config.shape, config.mutation) for t in elites]
    fresh = ramped_half_and_half(rng, config.n_pop - len(elites) - len(mutants), config.shape)
    return elites + mutants + fresh


def run_stage(
    arenas: Sequence,
    *,
    evaluations: int,
    seed: int | np.random.SeedSequence | np.random.Generator,
    config: MapElitesConfig | None = None,
    warm_start: ArchiveSnapshot | None = None,
    evaluator: Evaluator | None = None,
    on_iteration: Callable[[IterationInfo], None] | None = None,
    case_names: Sequence[str] | None = None,
) -> StageResult:
    """Runs MAP-Elites on the bag ``arenas`` for a budget of fitness evaluations.

    Args:
        arenas: The bag C (objects with ``segments``, ``start``, ``target``).
        evaluations: Budget, the initial population included.
        seed: Seed, ``SeedSequence`` or ``Generator`` of this stage's randomness.
        config: MAP-Elites settings.
        warm_start: The previous stage's archive; None starts from scratch.
        evaluator: Evaluator to reuse (its cache spans stages); a new one by default.
        on_iteration: Called after every iteration, e.g. for a progress bar.
        case_names: Names of the cases, stored in the snapshot.
    """
    config = config or MapElitesConfig()
    if evaluations < 1:
        raise ValueError(f"evaluations must be >= 1, got {evaluations}")
    if not arenas:
        raise ValueError("the bag of cases is empty; give at least one arena")
    rng = seed if isinstance(seed, np.random.Generator) else np.random.default_rng(seed)
    evaluator = evaluator or Evaluator(config=config.sim)
    simulated_before = evaluator.stats.episodes_simulated
    t_start = time.perf_counter()
    n_cases = len(arenas)
    targets = np.array([a.target for a in arenas], dtype=np.float64)
    archive = BagArchive(n_cases, bins=config.bins, descriptor_range=config.descriptor_range)

    if warm_start is None or not warm_start.elites:
        population = ramped_half_and_half(rng, config.n_pop, config.shape)
    else:
        population = warm_start_population(warm_start, rng, config)
    population = population[:evaluations]

    records: dict[str, list] = {k: [] for k in Progression.__dataclass_fields__}
    used = 0
    best_elite = None
    while True:
        batch = evaluator.evaluate(population, arenas)
        fitness = batch.fitness.mean(axis=1)
        descriptors = (batch.final_position - targets[None, :, :]).mean(axis=1)
        archive.insert(population, fitness, descriptors, batch.fitness, batch.final_distance)
        used += len(population)
        best_elite = min(archive.elites(), key=lambda e: (e.fitness, e.cell))
        records["evaluations"].append(used)
        records["fitness"].append(best_elite.case_fitness)
        records["final_distance"].append(best_elite.case_final_distance)
        records["best_fitness"].append(best_elite.fitness)
        records["archive_size"].append(len(archive))
        if on_iteration is not None:
            on_iteration(
                IterationInfo(used, evaluations, best_elite.fitness,
                              best_elite.case_final_distance, len(archive))
            )  # fmt: skip
        if used >= evaluations:
            break
        n = min(config.n_batch, evaluations - used)
        parents = archive.sample_trees(rng, n)
        population = [mutate(rng, p, config.shape, config.mutation) for p in parents]

    progression = Progression(**{k: np.array(v) for k, v in records.items()})
    snapshot = archive.snapshot(case_names or [f"s{i}" for i in range(n_cases)])
    return StageResult(
        best=best_elite.tree,
        best_fitness=best_elite.fitness,
        per_case_fitness=best_elite.case_fitness,
        per_case_final_distance=best_elite.case_final_distance,
        descriptors=best_elite.descriptors,
        evaluations=used,
        wall_time_s=time.perf_counter() - t_start,
        progression=progression,
        archive=snapshot,
        episodes_simulated=evaluator.stats.episodes_simulated - simulated_before,
    )
