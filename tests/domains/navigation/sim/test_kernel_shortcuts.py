"""Every shortcut of the batch kernel gives the plain step-by-step reference bit for bit.

The shortcuts: filling in an episode once it repeats an exact earlier state (a robot stalled
against a wall, a robot rocking its heading back and forth), range-folding the program,
memoizing tanh/log, skipping readings the program never reads, and reusing unchanged sines,
cosines, angles and distances. Each test runs the reference simulator (``_reference.py``, one
plain Python step after another) and compares every pose, input and record exactly.
"""

from __future__ import annotations

import numpy as np
import pytest
from hand_cases import (
    ADD,
    CONST,
    GT,
    IF,
    LOG,
    MUL,
    TANH,
    VAR,
    as_arrays,
    c,
    layout,
    tree,
    x,
)
from hypothesis import given, settings
from hypothesis import strategies as st

from currigen.domains.navigation.arena import random_arena
from currigen.domains.navigation.sim import Evaluator
from currigen.domains.navigation.sim._reference import reference_episode
from currigen.domains.navigation.sim._single import kernel_episode
from currigen.gp import ramped_half_and_half

# A vertical wall 2.5 cm right of a robot at (0.5, 0.5): any forward move of at least half a
# centimetre along a heading within about 0.39 rad of +x is blocked.
WALL = (0.525, 0.2, 0.525, 0.8)
START = (0.5, 0.5)
TARGET = (0.2, 0.3)

# Turn by -delta while the front ray reads less than -0.899 (it reads -0.9 facing the wall
# square), by +delta otherwise (-0.8973 at a heading of -delta): the heading alternates
# 0, -delta, 0, ... and the robot stays blocked, a cycle of period 2.
ROCKING = tree(IF, GT, c(-0.899), x(2), c(0.5), c(-0.5))
# Drives straight (output 0 for any input), so it stalls at the wall: a fixed point.
STALLING = tree(MUL, x(2), c(0.0))
# Starts far from the wall, drives on, swerves while the target is to the side, then stalls.
SWERVING = tree(IF, GT, x(6), c(0.6), c(3.0), MUL, x(13), c(0.0))


def _both(nodes, segments, start, target, steps=600):
    ops, vals = as_arrays(nodes)
    args = (ops, vals, segments, np.array(start), np.array(target))
    ref = reference_episode(*args, steps=steps, record_inputs=True)
    got = kernel_episode(*args, steps=steps, record_inputs=True)
    return ref, got


def _assert_identical(ref, got):
    # Fitness is not compared: it is a formula of final and mean distance, which are, and the
    # reference writes its weights differently (0.1 vs 1 - 0.9) pending one shared definition.
    np.testing.assert_array_equal(got.poses, ref.poses)
    np.testing.assert_array_equal(got.inputs, ref.inputs)
    for name in ("final_distance", "mean_distance", "min_distance"):
        assert getattr(got, name) == getattr(ref, name), name
    assert got.collisions == ref.collisions
    assert got.reached == ref.reached


def test_a_robot_stalled_against_a_wall_is_filled_in_and_equals_the_reference():
    ref, got = _both(STALLING, layout(WALL), START, TARGET)
    _assert_identical(ref, got)
    assert got.steps_simulated < 20, "the stall starts at once and should be detected"
    assert got.collisions == 600


def test_a_robot_rocking_its_heading_at_a_wall_is_a_cycle_filled_in_exactly():
    ref, got = _both(ROCKING, layout(WALL), START, TARGET)
    # The cycle really is there: headings alternate between two values, the robot stays put.
    headings = ref.poses[10:, 2]
    assert np.all(headings[2:] == headings[:-2]) and headings[0] != headings[1]
    assert np.all(ref.poses[:, :2] == ref.poses[0, :2])
    _assert_identical(ref, got)
    assert got.steps_simulated < 20


def test_a_robot_that_stalls_after_driving_and_turning_equals_the_reference():
    ref, got = _both(SWERVING, layout(), (0.3, 0.8), (0.9, 0.1))
    _assert_identical(ref, got)
    assert 20 < got.steps_simulated < 600


def test_an_episode_without_a_repeat_is_simulated_to_the_end():
    # Spinning in place never repeats a heading exactly: nothing may be filled in.
    ref, got = _both(tree(c(50.0)), layout(), START, TARGET)
    _assert_identical(ref, got)
    assert got.steps_simulated == 600


def test_fill_in_is_exact_for_short_episodes_and_a_stall_on_the_last_step():
    for steps in (1, 2, 5, 6, 7):
        ref, got = _both(STALLING, layout(WALL), START, TARGET, steps=steps)
        _assert_identical(ref, got)


@pytest.mark.parametrize("nodes", [STALLING, ROCKING, SWERVING], ids=["stall", "rock", "swerve"])
def test_evaluator_records_match_the_reference_when_arenas_finish_at_different_steps(nodes):
    # One program on three arenas at once: columns leave the register file at different
    # steps (or never), and the others must be unaffected.
    arenas = [
        _Layout(layout(WALL), START, TARGET),
        _Layout(layout(), (0.3, 0.8), (0.9, 0.1)),
        _Layout(layout((0.8, 0.1, 0.8, 0.9)), (0.2, 0.5), (0.6, 0.5)),
    ]
    from currigen.gp import Tree

    ops, vals = as_arrays(nodes)
    batch = Evaluator(cache_size=0).evaluate([Tree(ops, vals)], arenas, trajectories=True)
    for col, arena in enumerate(arenas):
        ref = reference_episode(ops, vals, arena.segments, arena.start, arena.target)
        np.testing.assert_array_equal(batch.trajectories[0, col], ref.poses)
        assert batch.mean_distance[0, col] == ref.mean_distance
        assert batch.min_distance[0, col] == ref.min_distance
        assert batch.collisions[0, col] == ref.collisions


class _Layout:
    def __init__(self, segments, start, target):
        self.segments = segments
        self.start = np.array(start, dtype=np.float64)
        self.target = np.array(target, dtype=np.float64)


@settings(max_examples=12, deadline=None)
@given(st.integers(0, 2**32 - 1))
def test_random_trees_in_random_arenas_match_the_reference_bit_for_bit(seed):
    rng = np.random.default_rng(seed)
    arenas = [random_arena(rng) for _ in range(2)]
    trees = ramped_half_and_half(rng, 4)
    batch = Evaluator(cache_size=0).evaluate(trees, arenas, trajectories=True)
    for i, t in enumerate(trees):
        for col, arena in enumerate(arenas):
            ref = reference_episode(t.ops, t.vals, arena.segments, arena.start, arena.target)
            np.testing.assert_array_equal(batch.trajectories[i, col], ref.poses)
            assert batch.final_distance[i, col] == ref.final_distance
            assert batch.mean_distance[i, col] == ref.mean_distance
            assert batch.min_distance[i, col] == ref.min_distance
            assert batch.collisions[i, col] == ref.collisions


def _stall_prone_tree(rng) -> tuple[list[int], list[float]]:
    """A tree whose output is often exactly 0 (drive straight) or saturated, so that robots
    stall or rock against walls: ``if(input_i > k, a, b)`` with a, b in {0, +-0.5, +-50}."""
    k = float(rng.uniform(-1, 1))
    a, b = rng.choice([0.0, 0.0, 0.5, -0.5, 50.0], size=2)
    i = int(rng.integers(21))
    return [IF, GT, VAR, CONST, CONST, CONST], [0.0, 0.0, float(i), k, float(a), float(b)]


@settings(max_examples=25, deadline=None)
@given(st.integers(0, 2**32 - 1))
def test_stall_prone_trees_filled_in_or_not_match_the_reference_step_by_step(seed):
    rng = np.random.default_rng(seed)
    arena = random_arena(rng)
    ops, vals = _stall_prone_tree(rng)
    ops = np.array(ops, np.int8)
    vals = np.array(vals)
    args = (ops, vals, arena.segments, arena.start, arena.target)
    _assert_identical(reference_episode(*args, record_inputs=True),
                      kernel_episode(*args, record_inputs=True))  # fmt: skip


def _bits(values) -> np.ndarray:
    return np.asarray(values, dtype=np.float64).view(np.int64)


@pytest.mark.parametrize("columns", [1, 3])
def test_tanh_and_log_memos_return_exactly_what_a_fresh_evaluation_returns(columns):
    # Repeated operands hit the memo; +0.0 after -0.0 (equal, but tanh keeps the sign) and
    # NaN (never equal to itself) must not. Bit patterns are compared, so signed zeros count.
    from currigen.domains.navigation.sim._compile import compile_program
    from currigen.domains.navigation.sim._interpreter import run_code, run_code_scalar
    from currigen.domains.navigation.sim._reference import reference_tree_value

    sequence = [0.3, 0.3, -0.0, 0.0, 0.0, -0.0, float("nan"), float("nan"), 2.0, 2.0, -1e-310,
                float("inf"), float("inf"), 0.3]  # fmt: skip
    for nodes in (tree(TANH, x(0)), tree(LOG, x(0)), tree(ADD, TANH, x(0), LOG, TANH, x(0))):
        ops, vals = as_arrays(nodes)
        code, consts, out_row, n_rows, n_memo = compile_program(ops, vals)
        reg = np.zeros((n_rows, columns))
        reg[21 : 21 + len(consts)] = consts[:, None]
        reg[21 + len(consts) : 21 + len(consts) + 2 * n_memo] = np.nan
        for step in range(len(sequence)):
            # Column j lags j steps behind, so the columns hit and miss at different times.
            col_values = [sequence[max(step - j, 0)] for j in range(columns)]
            reg[:21] = np.array(col_values)[None, :]
            if columns == 1:
                run_code_scalar(code, 0, len(code), reg, 0)
            else:
                run_code(code, 0, len(code), reg, columns)
            want = [reference_tree_value(ops, vals, np.full(21, cv)) for cv in col_values]
            np.testing.assert_array_equal(_bits(reg[out_row, :columns]), _bits(want))
