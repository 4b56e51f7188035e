"""JgeaStepper: the batch kernel's episode, one step at a time, bit for bit."""

from __future__ import annotations

import numpy as np
import pytest
from jgea_oracle_data import oracle_arenas, parsed_trees

from currigen.domains.navigation.sim._jgea import STEPS, simulate_jgea
from currigen.domains.navigation.sim._jgea_step import JgeaStepper
from currigen.domains.navigation.sim._jgea_tree import eval_tree


@pytest.mark.parametrize("tree_id", ["r03", "r13", "seek_avoid", "nan_sometimes"])
@pytest.mark.parametrize("arena_name", ["snakeS2NE", "hardNW2SW", "corridorNW2SE"])
def test_stepping_a_tree_by_hand_gives_the_batch_kernels_episode(tree_id, arena_name):
    tree = parsed_trees()[tree_id]
    arena = oracle_arenas()[arena_name]
    batch = simulate_jgea([tree], arena, record_poses=True, record_observations=True)
    stepper = JgeaStepper(arena)
    inputs = stepper.reset()
    stack = np.empty(tree.size)
    for k in range(STEPS):
        np.testing.assert_array_equal(inputs, batch.inputs[0, 0, k], err_msg=f"inputs, k={k}")
        inputs = stepper.step(eval_tree(tree.ops, tree.vals, 0, tree.size, inputs, stack, 0))
        assert stepper.pose == tuple(batch.poses[0, 0, k]), k
    assert stepper.done
    summary = stepper.summary()
    for name in ("fitness", "final_d", "mean_d", "dx", "dy", "n_collision_steps"):
        assert summary[name] == getattr(batch, name)[0, 0], name


def test_a_steering_of_zero_drives_straight_and_one_spins_in_place():
    arena = oracle_arenas()["emptySW2NE"]
    stepper = JgeaStepper(arena)
    stepper.step_steering(0.0)  # the first step has dT = 0
    stepper.step_steering(0.0)
    x, y, th = stepper.pose
    assert (round(x - 0.2, 12), y, th) == (0.01, 0.85, 0.0)
    stepper.step_steering(1.0)
    assert stepper.pose[:2] == (x, y) and stepper.pose[2] < 0


def test_stepping_past_the_end_or_summing_up_early_is_refused():
    stepper = JgeaStepper(oracle_arenas()["emptySW2NE"])
    with pytest.raises(RuntimeError, match="has run 0 of 600 steps"):
        stepper.summary()
    for _ in range(STEPS):
        stepper.step(0.0)
    with pytest.raises(RuntimeError, match="call reset"):
        stepper.step(0.0)
