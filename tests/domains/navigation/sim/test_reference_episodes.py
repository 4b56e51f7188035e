"""Whole episodes (kinematics, collisions, metrics, inputs) agree with hand-worked values."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hand_cases import (
    ABS_TOL,
    EPISODE_CASES,
    HALF_RIGHT,
    SPIN_CW,
    STRAIGHT,
    EpisodeCase,
    as_arrays,
    layout,
)

from currigen.domains.navigation.sim._reference import (
    point_segment_distance,
    reference_episode,
    reference_policy_episode,
    wheel_speeds,
)

CASES = {case.name: case for case in EPISODE_CASES}
ARRAY_FIELDS = ("poses", "distances", "inputs")
SCALAR_FIELDS = ("final_distance", "mean_distance", "min_distance", "fitness")
EXACT_FIELDS = ("collisions", "reached")


def run(impl, case: EpisodeCase):
    ops, vals = as_arrays((case.ops, case.vals))
    return impl(
        ops, vals, case.segments, np.array(case.start), np.array(case.target),
        steps=case.steps, record_inputs=case.inputs is not None,
    )  # fmt: skip


@pytest.mark.parametrize("case", EPISODE_CASES, ids=lambda case: case.name)
def test_episode_matches_every_hand_worked_field(episode_impl, case: EpisodeCase):
    record = run(episode_impl, case)
    assert record.poses.shape == (case.steps + 1, 3)
    assert record.distances.shape == (case.steps,)
    for field in ARRAY_FIELDS:
        expected = getattr(case, field)
        if expected is not None:
            np.testing.assert_allclose(
                getattr(record, field), expected, rtol=0, atol=ABS_TOL, err_msg=field
            )
    for field in SCALAR_FIELDS:
        expected = getattr(case, field)
        if expected is not None:
            assert getattr(record, field) == pytest.approx(expected, abs=ABS_TOL), field
    for field in EXACT_FIELDS:
        expected = getattr(case, field)
        if expected is not None:
            assert getattr(record, field) == expected, field


def test_straight_policy_advances_one_centimetre_per_step(episode_impl):
    record = run(episode_impl, CASES["straight in an empty arena"])
    np.testing.assert_allclose(np.diff(record.poses[:, 0]), 0.01, rtol=0, atol=1e-12)
    assert np.all(record.poses[:, 1:] == record.poses[0, 1:])


def test_spinning_in_place_keeps_the_position_and_turns_half_a_radian_clockwise(episode_impl):
    record = run(episode_impl, CASES["large positive output spins clockwise in place"])
    assert np.all(record.poses[:, :2] == record.poses[0, :2])
    np.testing.assert_allclose(np.diff(record.poses[:, 2]), -0.5, rtol=0, atol=1e-15)


def test_intermediate_output_drives_a_polygon_inscribed_in_the_closed_form_circle(episode_impl):
    # A chord of length s subtending |w| has circumradius s / (2 sin(|w| / 2)).
    record = run(episode_impl, CASES["half right output drives a clockwise arc"])
    s, w = 0.005, -0.25
    radius = s / (2 * math.sin(abs(w) / 2))
    # Clockwise: the centre is on the right of the first chord, which starts along +x.
    centre = np.array([0.5 + s / 2, 0.5 - math.sqrt(radius**2 - (s / 2) ** 2)])
    np.testing.assert_allclose(
        np.hypot(*(record.poses[:, :2] - centre).T), radius, rtol=0, atol=1e-12
    )


def test_driving_into_a_wall_stops_with_the_centre_more_than_r_from_it(episode_impl):
    case = CASES["straight into a wall stops short of it"]
    record = run(episode_impl, case)
    wall = case.segments[4]
    gaps = [point_segment_distance(px, py, wall) for px, py, _ in record.poses]
    assert min(gaps) > 0.02
    assert record.poses[-1, 0] == pytest.approx(0.675, abs=ABS_TOL)
    # Every step after the 17th is blocked and counted.
    assert record.collisions == case.steps - 17


def test_a_blocked_robot_keeps_its_position_but_still_turns(episode_impl):
    record = run(episode_impl, CASES["blocked robot still turns"])
    assert np.all(record.poses[:5, :2] == record.poses[0, :2])
    np.testing.assert_allclose(record.poses[:, 2], -0.25 * np.arange(6), rtol=0, atol=1e-12)
    assert record.collisions == 4


def test_mean_min_final_and_fitness_follow_their_definitions(episode_impl):
    record = run(episode_impl, CASES["three steps past the target"])
    d = record.distances
    assert record.final_distance == d[-1]
    assert record.min_distance == d.min()
    assert record.mean_distance == pytest.approx(d.mean(), abs=1e-15)
    assert record.fitness == pytest.approx(
        0.9 * record.final_distance + 0.1 * record.mean_distance, abs=1e-15
    )


def test_reached_means_final_distance_below_five_centimetres(episode_impl):
    near = run(episode_impl, CASES["three steps towards an offset target"])
    far = run(episode_impl, CASES["straight in an empty arena"])
    assert near.reached and near.final_distance < 0.05
    assert not far.reached and far.final_distance >= 0.05


def test_default_episode_has_600_steps_and_starts_with_heading_zero():
    ops, vals = as_arrays(STRAIGHT)
    record = reference_episode(ops, vals, layout(), np.array([0.3, 0.7]), np.array([0.5, 0.5]))
    assert record.poses.shape == (601, 3)
    assert record.distances.shape == (600,)
    assert record.inputs is None
    assert record.poses[0].tolist() == [0.3, 0.7, 0.0]


def test_policy_episode_with_a_constant_callable_equals_the_constant_tree():
    case = CASES["blocked robot still turns"]
    a = float(HALF_RIGHT[1][0])
    by_tree = run(reference_episode, case)
    by_callable = reference_policy_episode(
        lambda inputs: a, case.segments, np.array(case.start), np.array(case.target),
        steps=case.steps,
    )  # fmt: skip
    np.testing.assert_array_equal(by_tree.poses, by_callable.poses)
    assert by_tree.collisions == by_callable.collisions


def test_policy_is_called_once_per_step_with_21_inputs():
    calls = []

    def policy(inputs):
        calls.append(inputs.shape)
        return 0.0

    reference_policy_episode(policy, layout(), np.array([0.5, 0.5]), np.array([0.7, 0.5]), steps=7)
    assert calls == [(21,)] * 7


def test_wheel_speeds_follow_the_tanh_mapping():
    assert wheel_speeds(0.0) == (0.01, 0.01)
    assert wheel_speeds(50.0) == (0.01, -0.01)
    assert wheel_speeds(-50.0) == (-0.01, 0.01)
    assert wheel_speeds(math.nan) == (0.01, 0.01)
    assert wheel_speeds(math.inf) == (0.01, 0.01)
    left, right = wheel_speeds(math.atanh(0.5))
    assert left == 0.01 and right == pytest.approx(0.0, abs=1e-17)


def test_record_is_immutable():
    ops, vals = as_arrays(SPIN_CW)
    record = reference_episode(ops, vals, layout(), np.array([0.5, 0.5]), np.array([0.7, 0.5]),
                               steps=2)  # fmt: skip
    with pytest.raises(AttributeError):
        record.collisions = 3


@pytest.mark.parametrize(
    ("segments", "start", "steps", "message"),
    [
        (np.zeros((3, 3)), np.array([0.5, 0.5]), 5, r"\(n, 4\)"),
        (layout(), np.array([0.5, 0.5, 0.0]), 5, r"\(2,\)"),
        (layout(), np.array([0.5, 0.5]), 0, "at least 1"),
    ],
)
def test_bad_layouts_are_rejected_with_a_message_naming_the_field(segments, start, steps, message):
    ops, vals = as_arrays(STRAIGHT)
    with pytest.raises(ValueError, match=message):
        reference_episode(ops, vals, segments, start, np.array([0.2, 0.2]), steps=steps)
