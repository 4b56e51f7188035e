"""The evaluator's two caches (episode records, compiled programs) never change a result."""

from __future__ import annotations

import numpy as np

from currigen.domains.navigation.arena import random_arena
from currigen.domains.navigation.sim import Evaluator
from currigen.gp import ramped_half_and_half


def _fields(batch):
    return (batch.fitness, batch.final_distance, batch.mean_distance, batch.min_distance,
            batch.collisions, batch.final_position)  # fmt: skip


def _assert_same(got, want):
    for a, b in zip(_fields(got), _fields(want), strict=True):
        np.testing.assert_array_equal(a, b)


def test_a_call_mixing_known_and_new_trees_past_the_program_limit_keeps_its_known_ones():
    # Regression: passing the limit used to forget every program, including those of the
    # call's known trees, and the call then failed with a KeyError (a long lab run did).
    rng = np.random.default_rng(7)
    arenas = [random_arena(rng) for _ in range(2)]
    trees = ramped_half_and_half(rng, 8)
    evaluator = Evaluator(program_cache_size=5)
    evaluator.evaluate(trees[:4], arenas)
    mixed = [trees[0], trees[3], *trees[4:]]  # 2 known + 4 new > 5
    _assert_same(evaluator.evaluate(mixed, arenas), Evaluator(cache_size=0).evaluate(mixed, arenas))
    assert len(evaluator._programs) <= len({t.key for t in mixed})


def test_the_program_limit_holds_over_many_calls_and_results_stay_exact():
    rng = np.random.default_rng(11)
    arenas = [random_arena(rng)]
    evaluator = Evaluator(program_cache_size=6)
    for _ in range(5):
        trees = ramped_half_and_half(rng, 4)
        batch = evaluator.evaluate(trees, arenas)
        _assert_same(batch, Evaluator(cache_size=0).evaluate(trees, arenas))
        assert len(evaluator._programs) <= 6 + 4
