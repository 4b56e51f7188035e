"""The numba kernels reproduce the NumPy reference, and evaluation shortcuts are exact."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import numpy as np
import pytest

from currigen.domains.navigation.arena import load_builtin, random_arena
from currigen.domains.navigation.sim import Evaluator, evaluate_trees
from currigen.domains.navigation.sim._reference import reference_episode
from currigen.gp import Tree, mutate, ramped_half_and_half, simplify_program


def _random_setup(seed: int, n_trees: int = 6, n_arenas: int = 3):
    rng = np.random.default_rng(seed)
    trees = ramped_half_and_half(rng, n_trees)
    arenas = [random_arena(rng, name=f"r{i}") for i in range(n_arenas)]
    return trees, arenas


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_kernel_trajectories_match_the_reference_on_random_trees_and_arenas(seed):
    trees, arenas = _random_setup(seed)
    batch = evaluate_trees(trees, arenas, trajectories=True)
    for i, tree in enumerate(trees):
        for c, arena in enumerate(arenas):
            ref = reference_episode(tree.ops, tree.vals, arena.segments, arena.start, arena.target)
            np.testing.assert_allclose(batch.trajectories[i, c], ref.poses, rtol=0, atol=1e-9)
            assert batch.collisions[i, c] == ref.collisions
            assert batch.final_distance[i, c] == pytest.approx(ref.final_distance, abs=1e-9)
            assert batch.mean_distance[i, c] == pytest.approx(ref.mean_distance, abs=1e-9)
            assert batch.min_distance[i, c] == pytest.approx(ref.min_distance, abs=1e-9)
            assert batch.fitness[i, c] == pytest.approx(ref.fitness, abs=1e-9)


def test_simplified_programs_behave_bit_for_bit_like_the_original_trees():
    rng = np.random.default_rng(7)
    trees = ramped_half_and_half(rng, 30)
    arenas = load_builtin("test")[:2]
    shrunk = 0
    for tree in trees:
        ops, vals = simplify_program(tree.ops, tree.vals)
        shrunk += len(ops) < tree.size
        # The evaluator simulates the simplified program; the reference runs the full tree.
        ref = reference_episode(
            tree.ops, tree.vals, arenas[0].segments, arenas[0].start, arenas[0].target
        )
        got = Evaluator(cache_size=0).evaluate([tree], arenas[:1], trajectories=True)
        assert np.array_equal(got.trajectories[0, 0], ref.poses)
    assert shrunk > 0, "the sample should contain trees that simplification shortens"


def test_constant_subtrees_fold_and_dead_ternary_branches_drop():
    # if(3 > 0) then x0 else (x1 + x2)  ->  x0 ;  (2 * 3) + x4  ->  6 + x4
    tree = Tree(np.array([10, 11, 12, 0, 12, 12], np.int8), np.array([0, 3.0, 0, 0, 1, 2]))
    ops, vals = simplify_program(tree.ops, tree.vals)
    assert ops.tolist() == [12] and vals.tolist() == [0.0]
    tree = Tree(np.array([0, 2, 11, 11, 12], np.int8), np.array([0, 0, 2.0, 3.0, 4]))
    ops, vals = simplify_program(tree.ops, tree.vals)
    assert ops.tolist() == [0, 11, 12] and vals.tolist() == [0.0, 6.0, 4.0]


def test_cached_evaluation_equals_uncached_evaluation():
    rng = np.random.default_rng(3)
    trees = ramped_half_and_half(rng, 10)
    trees += [mutate(rng, t) for t in trees] + trees[:3]  # repeats must hit the cache
    arenas = load_builtin("expert")[:3]
    cached = Evaluator()
    first = cached.evaluate(trees[:10], arenas)
    again = cached.evaluate(trees, arenas)
    plain = evaluate_trees(trees, arenas)
    assert np.array_equal(again.fitness, plain.fitness)
    assert np.array_equal(again.final_position, plain.final_position)
    assert np.array_equal(first.fitness, plain.fitness[:10])
    assert cached.stats.episodes_simulated < cached.stats.episodes_requested


def test_a_tree_is_interpreted_once_per_step_for_all_its_arenas():
    trees, arenas = _random_setup(5, n_trees=3, n_arenas=4)
    together = evaluate_trees(trees, arenas)
    for c, arena in enumerate(arenas):
        alone = evaluate_trees(trees, [arena])
        assert np.array_equal(together.fitness[:, c], alone.fitness[:, 0])


_DETERMINISM_SCRIPT = """
import json, numpy as np
from currigen.domains.navigation import train_stage as run_stage
from currigen.domains.navigation.arena import load_builtin
r = run_stage(load_builtin("expert")[:2], evaluations=300, seed=11)
print(json.dumps({"f": r.best_fitness, "prog": r.progression.best_fitness.tolist(),
                  "tree": r.best.to_dict()}))
"""


def test_results_do_not_depend_on_the_thread_count_or_the_run():
    outputs = []
    for threads in ("1", "2", "2"):
        env = {**os.environ, "NUMBA_NUM_THREADS": threads}
        out = subprocess.run(
            [sys.executable, "-c", _DETERMINISM_SCRIPT],
            env=env,
            capture_output=True,
            text=True,
            check=True,
            timeout=300,
        )
        outputs.append(json.loads(out.stdout.strip().splitlines()[-1]))
    assert outputs[0] == outputs[1] == outputs[2]
