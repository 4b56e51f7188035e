"""The measurements behind ``currigen bench``."""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from currigen.domains.navigation import train_stage as run_stage
from currigen.domains.navigation.arena import load_builtin
from currigen.domains.navigation.bench._environment import environment
from currigen.domains.navigation.bench._split import step_split
from currigen.domains.navigation.sim import Evaluator
from currigen.domains.navigation.sim._reference import reference_episode
from currigen.gp import Tree, mutate, simplify_program

STEPS = 600


@dataclass(frozen=True)
class BenchConfig:
    """Sizes of the benchmark.

    Attributes:
        stage_evals: Budget of each timed stage (paper: 10,000).
        tree_source_evals: Budget of the stage that produces the realistic trees.
        repeats: Repetitions of each kernel timing (the median is reported).
        reference_episodes: Episodes simulated with the NumPy reference (it is slow).
        seed: Seed of everything.
    """

    stage_evals: int = 10_000
    tree_source_evals: int = 3_000
    repeats: int = 3
    reference_episodes: int = 6
    seed: int = 0


def _median_time(fn: Callable[[], object], repeats: int) -> float:
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def _size_stats(sizes: list[int]) -> dict:
    arr = np.array(sizes)
    return {
        "mean": float(arr.mean()),
        "median": float(np.median(arr)),
        "p90": float(np.percentile(arr, 90)),
        "max": int(arr.max()),
    }


def realistic_trees(config: BenchConfig) -> list[Tree]:
    """Trees as a MAP-Elites stage evaluates them: archive elites and their mutants.

    A short stage on two expert arenas fills an archive; the benchmark population is its
    elites plus one mutant of each, padded by more mutants to 100 trees.
    """
    arenas = load_builtin("expert")[2:4]
    result = run_stage(arenas, evaluations=config.tree_source_evals, seed=config.seed)
    elites = [e.solution for e in result.archive.elites]
    rng = np.random.default_rng(config.seed + 1)
    trees = list(elites)
    while len(trees) < 100:
        trees.append(mutate(rng, elites[int(rng.integers(len(elites)))]))
    return trees[:100]


def run_benchmarks(
    config: BenchConfig = BenchConfig(), log: Callable[[str], None] = lambda _: None
) -> dict:
    """Runs all measurements and returns them as a JSON-ready dict."""
    arenas8 = load_builtin("expert")
    log("warming up the kernels (JIT compilation is cached on disk)")
    Evaluator(cache_size=0).evaluate(
        realistic_trees(BenchConfig(tree_source_evals=100)), arenas8[:1]
    )
    log("building realistic trees from a short MAP-Elites stage")
    trees = realistic_trees(config)
    sizes = [t.size for t in trees]
    simplified = [len(simplify_program(t.ops, t.vals)[0]) for t in trees]

    split = {}
    for n_arenas in (1, 8):
        log(f"splitting the time of a robot-step: {len(trees)} trees x {n_arenas} arenas")
        split[f"{n_arenas}_arenas"] = step_split(trees, arenas8[:n_arenas])

    kernel = {}
    for n_arenas in (1, 8):
        bag = arenas8[:n_arenas]
        log(f"timing the kernel: {len(trees)} trees x {n_arenas} arenas")
        seconds = _median_time(
            lambda bag=bag: Evaluator(cache_size=0).evaluate(trees, bag),
            config.repeats,
        )
        episodes = len(trees) * n_arenas
        kernel[f"{n_arenas}_arenas"] = {
            "seconds": seconds,
            "episodes_per_s": episodes / seconds,
            "steps_per_s": episodes * STEPS / seconds,
        }

    log(f"timing the NumPy reference on {config.reference_episodes} episodes")
    ref_trees = trees[: config.reference_episodes]
    arena = arenas8[0]

    def reference() -> None:
        for t in ref_trees:
            reference_episode(t.ops, t.vals, arena.segments, arena.start, arena.target)

    ref_seconds = _median_time(reference, 1)
    ref_steps_per_s = len(ref_trees) * STEPS / ref_seconds
    # Same trees on the same arena through the kernel, for a like-for-like ratio.
    same = _median_time(
        lambda: Evaluator(cache_size=0).evaluate(ref_trees, [arena]), config.repeats
    )
    ref = {
        "steps_per_s": ref_steps_per_s,
        "episodes_per_s": ref_steps_per_s / STEPS,
        "kernel_steps_per_s_same_trees": len(ref_trees) * STEPS / same,
        "speedup_same_trees": ref_seconds / same,
    }

    stages = {}
    for n_arenas in (1, 8):
        log(f"timing one {config.stage_evals}-evaluation stage on {n_arenas} arena(s)")
        t0 = time.perf_counter()
        stage_evaluator = Evaluator()
        result = run_stage(
            arenas8[:n_arenas],
            evaluations=config.stage_evals,
            seed=config.seed,
            evaluator=stage_evaluator,
        )
        seconds = time.perf_counter() - t0
        episodes = config.stage_evals * n_arenas
        stages[f"{n_arenas}_arenas"] = {
            "seconds": seconds,
            "episodes": episodes,
            "episodes_simulated": stage_evaluator.stats.episodes_simulated,
            "best_fitness": result.best_fitness,
            "reference_estimate_s": episodes * STEPS / ref_steps_per_s,
            "speedup_vs_reference": episodes * STEPS / ref_steps_per_s / seconds,
        }

    # A full run is sum_i evals * i episodes; interpolate per-episode cost between 1 and 8.
    per_ep_1 = stages["1_arenas"]["seconds"] / stages["1_arenas"]["episodes"]
    per_ep_8 = stages["8_arenas"]["seconds"] / stages["8_arenas"]["episodes"]
    estimate = 0.0
    for i in range(1, 9):
        w = (i - 1) / 7
        estimate += config.stage_evals * i * ((1 - w) * per_ep_1 + w * per_ep_8)
    out = {
        "environment": environment(),
        "config": config.__dict__,
        "trees": {
            "count": len(trees),
            "size": _size_stats(sizes),
            "simplified_size": _size_stats(simplified),
        },
        "kernel": kernel,
        "split": split,
        "reference": ref,
        "stage": stages,
        "full_run_estimate_s": estimate,
        "full_run_episodes": sum(config.stage_evals * i for i in range(1, 9)),
    }
    return out


def time_full_run(config: BenchConfig) -> dict:
    """A real 8-stage run on the expert curriculum with warm starts and a shared cache."""
    arenas = load_builtin("expert")
    evaluator = Evaluator()
    warm = None
    per_stage = []
    t0 = time.perf_counter()
    for i in range(1, 9):
        ts = time.perf_counter()
        result = run_stage(
            arenas[:i],
            evaluations=config.stage_evals,
            seed=config.seed + i,
            warm_start=warm,
            evaluator=evaluator,
        )
        warm = result.archive
        per_stage.append(time.perf_counter() - ts)
    stats = evaluator.stats
    return {
        "seconds": time.perf_counter() - t0,
        "stage_seconds": per_stage,
        "episodes_requested": stats.episodes_requested,
        "episodes_simulated": stats.episodes_simulated,
        "cache_hit_rate": stats.cache_hit_rate,
        "steps_filled_in_share": stats.steps_filled_in / max(stats.steps_simulated, 1),
        "final_best_fitness": result.best_fitness,
    }
