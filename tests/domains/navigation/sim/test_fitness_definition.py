"""One fitness definition: the evaluator, the kernel wrapper and the oracle all read it."""

from __future__ import annotations

import numpy as np
import pytest

from currigen.domains.navigation.arena import load_builtin
from currigen.domains.navigation.sim import Evaluator, SimConfig
from currigen.domains.navigation.sim._config import (
    FINAL_WEIGHT,
    REACH_THRESHOLD,
    episode_fitness,
    episode_reached,
)
from currigen.domains.navigation.sim._reference import reference_episode
from currigen.domains.navigation.sim._single import kernel_episode
from currigen.gp import ramped_half_and_half


def test_the_fitness_is_nine_tenths_final_distance_plus_one_tenth_mean_distance():
    assert FINAL_WEIGHT == 0.9 and REACH_THRESHOLD == 0.05
    assert episode_fitness(0.4, 0.5) == pytest.approx(0.9 * 0.4 + 0.1 * 0.5, abs=1e-15)
    assert episode_reached(0.049) and not episode_reached(0.05)


@pytest.mark.parametrize("config", [SimConfig(), SimConfig(final_weight=0.5, reach_threshold=0.3)])
def test_evaluator_kernel_and_reference_score_with_the_same_definition(config):
    trees = ramped_half_and_half(np.random.default_rng(4), 3)
    arena = load_builtin("test")[1]
    batch = Evaluator(config=config).evaluate(trees, [arena])
    assert np.array_equal(batch.fitness, config.fitness(batch.final_distance, batch.mean_distance))
    assert np.array_equal(batch.reached, batch.final_distance < config.reach_threshold)
    for i, tree in enumerate(trees[:2]):
        ref = reference_episode(
            tree.ops, tree.vals, arena.segments, arena.start, arena.target,
            final_weight=config.final_weight, reach_threshold=config.reach_threshold,
        )  # fmt: skip
        assert ref.fitness == config.fitness(ref.final_distance, ref.mean_distance)
        assert ref.reached == (ref.final_distance < config.reach_threshold)
        assert batch.fitness[i, 0] == pytest.approx(ref.fitness, abs=1e-9)
    one = kernel_episode(trees[0].ops, trees[0].vals, arena.segments, arena.start, arena.target)
    assert one.fitness == SimConfig().fitness(one.final_distance, one.mean_distance)
