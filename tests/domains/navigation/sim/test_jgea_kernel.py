"""Properties of the jgea kernel (``simulate_jgea``) that hold for every episode."""

from __future__ import annotations

import math

import numba
import numpy as np
import pytest
from jgea_oracle_data import oracle_arenas, parsed_trees

from currigen.domains.navigation.sim._jgea import STEPS, JgeaArena, simulate_jgea
from currigen.gp import ADD, CONST, TreeFormatError, parse_jgea_tree

_EMPTY = JgeaArena(
    segments=np.zeros((0, 4)), start=(0.2, 0.5), heading=0.0, target=(0.8, 0.5), extent=(1, 1)
)


def _some_programs():
    trees = parsed_trees()
    return [trees[t] for t in ("r01", "r05", "r13", "r20", "seek_avoid", "ternary_gt")]


def test_an_episode_has_600_steps_and_starts_where_the_arena_says():
    ep = simulate_jgea([parse_jgea_tree("0.0")], _EMPTY, record_poses=True)
    assert STEPS == 600 and ep.poses.shape == (1, 1, 600, 3)
    # The first step has dT = 0: the robot is still at the start after it.
    assert tuple(ep.poses[0, 0, 0]) == (0.2, 0.5, 0.0)
    assert ep.poses[0, 0, 1, 0] > 0.2


def test_the_first_input_is_all_zeros_and_then_the_trend_is_per_second():
    ep = simulate_jgea([parse_jgea_tree("x0")], _EMPTY, record_observations=True)
    assert not ep.observations[0, 0, 0].any() and not ep.inputs[0, 0, 0].any()
    obs1, in1 = ep.observations[0, 0, 1], ep.inputs[0, 0, 1]
    np.testing.assert_array_equal(in1[:7], obs1)
    np.testing.assert_allclose(in1[7:14], obs1 / 0.1)
    np.testing.assert_allclose(in1[14:], obs1 / 2)


def test_a_straight_drive_covers_0_01_m_a_step_until_the_frame_blocks_it():
    ep = simulate_jgea([parse_jgea_tree("0.0")], _EMPTY, record_poses=True)
    x = ep.poses[0, 0, :, 0]
    np.testing.assert_allclose(np.diff(x[:78]), 0.01, atol=1e-12)
    # 77 moves take it to x = 0.97, within 0.03 of the frame; the other 522 steps are blocked.
    assert 0.97 - 1e-12 < x[-1] < 0.98 and (x[77:] == x[-1]).all()
    assert ep.n_collision_steps[0, 0] == 522


def test_a_nan_output_stops_the_robot_and_an_infinite_one_spins_it_in_place():
    trees = parsed_trees()
    ep = simulate_jgea([trees["nan_always"], trees["inf_pos"]], _EMPTY, record_poses=True)
    nan_poses, inf_poses = ep.poses[0, 0], ep.poses[1, 0]
    assert (nan_poses == nan_poses[0]).all()
    assert (inf_poses[:, :2] == inf_poses[0, :2]).all()
    # left = 1, right = -1: asin(-0.01 / 0.02) = -pi/6 a step, the heading never wrapped.
    np.testing.assert_allclose(inf_poses[1:, 2], -np.arange(1, 600) * math.pi / 6, rtol=1e-12)


def test_the_operator_variants_differ_only_where_their_operators_do():
    tree = parse_jgea_tree("ternary(0.0;0.5;-0.5)")
    jan11 = simulate_jgea([tree], _EMPTY, operators="jan11", record_poses=True)
    jan29 = simulate_jgea([tree], _EMPTY, operators="jan29", record_poses=True)
    assert (jan11.outputs == -0.5).all() and (jan29.outputs == 0.5).all()
    for text, jan11_value, jan29_value in (("p÷(1.0;0.0)", 1.0, 1e9), ("plog(0.0)", 0.0, -1e9)):
        programs = [parse_jgea_tree(text)]
        a = simulate_jgea(programs, _EMPTY, operators="jan11", record_poses=True)
        b = simulate_jgea(programs, _EMPTY, operators="jan29", record_poses=True)
        assert (a.outputs == jan11_value).all() and (b.outputs == jan29_value).all()


def test_a_slanted_wall_blocks_the_robot_short_of_it():
    wall = JgeaArena(
        segments=np.array([[0.6, 0.2, 0.5, 0.8]]),
        start=(0.2, 0.5),
        heading=0.0,
        target=(0.9, 0.5),
        extent=(1, 1),
    )
    ep = simulate_jgea([parse_jgea_tree("0.0")], wall, record_poses=True)
    x, y = ep.final_pose[0, 0, 0], ep.final_pose[0, 0, 1]
    # The wall crosses y = 0.5 at x = 0.55; the disc's centre stays more than r = 0.02 off it.
    gap = abs(6 * x + y - 3.8) / math.hypot(6, 1)
    assert 0.02 < gap < 0.03 and x < 0.55
    assert ep.n_collision_steps[0, 0] > 500


def test_skipping_the_rays_a_program_never_reads_changes_nothing():
    arenas = list(oracle_arenas().values())
    programs = _some_programs()
    lean = simulate_jgea(programs, arenas)
    full = simulate_jgea(programs, arenas, record_observations=True)
    for name in ("fitness", "final_d", "mean_d", "dx", "dy", "n_collision_steps", "final_pose"):
        np.testing.assert_array_equal(getattr(lean, name), getattr(full, name), err_msg=name)


def test_results_do_not_depend_on_the_number_of_threads():
    arenas = list(oracle_arenas().values())[:6]
    programs = _some_programs()
    before = numba.get_num_threads()
    try:
        numba.set_num_threads(1)
        one = simulate_jgea(programs, arenas)
        numba.set_num_threads(numba.config.NUMBA_NUM_THREADS)
        many = simulate_jgea(programs, arenas)
    finally:
        numba.set_num_threads(before)
    np.testing.assert_array_equal(one.fitness, many.fitness)
    np.testing.assert_array_equal(one.final_pose, many.final_pose)


def test_fitness_is_the_weighted_final_and_mean_distance():
    ep = simulate_jgea(_some_programs(), list(oracle_arenas().values())[:4])
    np.testing.assert_array_equal(ep.fitness, 0.1 * ep.mean_d + 0.9 * ep.final_d)
    assert ep.fitness.shape == (6, 4) and ep.n_collision_steps.dtype == np.int64


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"operators": "jan30"}, "operators must be one of jan11, jan29"),
        ({"arenas": []}, "at least one arena"),
        ({"programs": []}, "at least one program"),
    ],
)
def test_bad_arguments_get_an_error_that_names_them(kwargs, message):
    args = {"programs": [parse_jgea_tree("0.0")], "arenas": _EMPTY, **kwargs}
    with pytest.raises(ValueError, match=message):
        simulate_jgea(**args)


def test_a_malformed_program_is_refused_before_the_kernel_runs_it():
    class Raw:
        ops = np.array([ADD, CONST], dtype=np.int8)  # + with one operand
        vals = np.array([0.0, 1.0])

    with pytest.raises(TreeFormatError, match="does not form exactly one tree"):
        simulate_jgea([Raw()], _EMPTY)


@pytest.mark.parametrize(
    ("field", "value", "message"),
    [
        ("extent", (0.0, 1.0), "extent must be positive"),
        ("segments", [[0, 0, math.nan, 1]], "segments must be finite"),
        ("start", (0.1,), "are \\(x, y\\) pairs"),
        ("heading", math.inf, "must be finite"),
    ],
)
def test_a_bad_arena_is_refused_with_the_field_named(field, value, message):
    fields = {
        "segments": np.zeros((0, 4)),
        "start": (0.2, 0.5),
        "heading": 0.0,
        "target": (0.8, 0.5),
        "extent": (1.0, 1.0),
        field: value,
    }
    with pytest.raises(ValueError, match=message):
        JgeaArena(**fields)


@pytest.mark.parametrize("name", ["jgea-train", "jgea-test", "jgea-test-alt"])
def test_the_built_in_jgea_sets_give_the_kernel_the_authors_geometry_bit_for_bit(name):
    from currigen.domains.navigation.arena import load_builtin

    authors = oracle_arenas()
    for arena in load_builtin(name):
        ours = JgeaArena.from_geometry(arena.jgea_geometry())
        theirs = authors[arena.name]
        assert ours.segments.tobytes() == theirs.segments.tobytes(), arena.name
        assert (ours.start, ours.heading, ours.target, ours.extent) == (
            theirs.start,
            theirs.heading,
            theirs.target,
            theirs.extent,
        ), arena.name


def test_a_paper_frame_geometry_is_refused_with_the_fix():
    from currigen.domains.navigation.arena import load_builtin

    arena = load_builtin("jgea-train")[0]
    with pytest.raises(ValueError, match="pass arena.jgea_geometry"):
        JgeaArena.from_geometry(arena.paper_geometry())
