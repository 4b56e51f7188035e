"""Sensors, the angle wrap and input normalization agree with hand-worked layouts."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hand_cases import ABS_TOL, FRAME, SENSOR_CASES, STRAIGHT, SensorCase, as_arrays

from currigen.domains.navigation.sim._reference import (
    RAY_ANGLES,
    collides,
    normalize,
    point_segment_distance,
    ray_distances,
    wrap_angle,
)


@pytest.mark.parametrize("case", SENSOR_CASES, ids=lambda case: case.name)
def test_raw_readings_match_the_hand_worked_layout(sensor_impl, case: SensorCase):
    readings = sensor_impl(np.array(case.pose), case.segments, np.array(case.target))
    np.testing.assert_allclose(readings, case.expected, rtol=0, atol=ABS_TOL)


@pytest.mark.parametrize(
    "case",
    [case for case in SENSOR_CASES if case.pose[2] == 0.0],
    ids=lambda case: case.name,
)
def test_first_inputs_of_an_episode_are_the_normalized_readings_at_the_start(
    episode_impl, case: SensorCase
):
    ops, vals = as_arrays(STRAIGHT)
    record = episode_impl(
        ops, vals, case.segments, np.array(case.pose[:2]), np.array(case.target), steps=1,
        record_inputs=True,
    )  # fmt: skip
    assert record.inputs is not None, "every registered implementation records inputs"
    expected = np.array(case.expected) / 0.25 - 1.0
    expected[6] = case.expected[6] / math.pi
    np.testing.assert_allclose(record.inputs[0, :7], expected, rtol=0, atol=ABS_TOL)
    np.testing.assert_allclose(record.inputs[0, 7:14], 0.0, rtol=0, atol=ABS_TOL)
    np.testing.assert_allclose(record.inputs[0, 14:], expected, rtol=0, atol=ABS_TOL)


def test_rays_are_capped_at_the_sensor_range_in_an_empty_arena():
    rays = ray_distances((0.5, 0.5), 0.3, np.array(FRAME), RAY_ANGLES, 0.5)
    assert np.all(rays == 0.5)


def test_a_ray_behind_the_robot_does_not_see_the_wall_behind_it():
    # Only the wall at x = 0.2 (behind the heading) is close; rays point forward and sideways.
    segments = np.array([*FRAME, (0.2, 0.0, 0.2, 1.0)])
    rays = ray_distances((0.3, 0.5), 0.0, segments, RAY_ANGLES, 0.5)
    assert rays[2] == 0.5


def test_wrap_angle_maps_to_minus_pi_inclusive_pi_exclusive():
    assert wrap_angle(math.pi) == -math.pi
    assert wrap_angle(-math.pi) == -math.pi
    assert wrap_angle(3 * math.pi / 2) == pytest.approx(-math.pi / 2, abs=1e-15)
    assert wrap_angle(-3 * math.pi / 2) == pytest.approx(math.pi / 2, abs=1e-15)
    assert wrap_angle(0.25) == 0.25
    assert wrap_angle(0.25 + 2 * math.pi * 7) == pytest.approx(0.25, abs=1e-12)


def test_normalize_maps_the_sensor_domains_onto_minus_one_one():
    raw = np.array([0.0, 0.125, 0.25, 0.375, 0.5, 0.5, -math.pi])
    assert normalize(raw).tolist() == [-1.0, -0.5, 0.0, 0.5, 1.0, 1.0, -1.0]


def test_point_segment_distance_uses_the_closest_point_of_the_closed_segment():
    seg = (0.2, 0.5, 0.6, 0.5)
    assert point_segment_distance(0.4, 0.7, seg) == pytest.approx(0.2)  # interior
    assert point_segment_distance(0.9, 0.9, seg) == pytest.approx(0.5)  # beyond the end 0.6
    assert point_segment_distance(0.2, 0.5, seg) == 0.0  # on an end point


def test_collides_means_within_the_radius_inclusive():
    segments = np.array([(0.5, 0.0, 0.5, 1.0)])
    assert collides((0.48, 0.3), segments, 0.03)
    assert collides((0.52, 0.3), segments, 0.03)
    assert not collides((0.46, 0.3), segments, 0.03)
    assert collides((0.25, 0.3), segments, 0.25)  # exactly r away touches


def test_an_oblique_wall_is_hit_where_its_line_crosses_the_ray():
    # Wall on y = x - 0.2: the front ray crosses it at (0.7, 0.5), the -pi/4 ray at (0.6, 0.4);
    # the pi/4 ray runs parallel to it and reaches the capped corner.
    segments = np.array([*FRAME, (0.55, 0.35, 0.8, 0.6)])
    rays = ray_distances((0.5, 0.5), 0.0, segments, RAY_ANGLES, 0.5)
    expected = [0.5, 0.1 * math.sqrt(2), 0.2, 0.5, 0.5]
    np.testing.assert_allclose(rays, expected, rtol=0, atol=1e-12)


@pytest.mark.parametrize("heading", [0.0, 0.4, 1.3, math.pi, -2.2])
def test_segment_orientation_does_not_change_the_ray_distances(heading):
    walls = [(0.2, 0.3, 0.8, 0.3), (0.7, 0.1, 0.7, 0.9), (0.3, 0.75, 0.6, 0.75)]
    forward = np.array([*FRAME, *walls])
    backward = np.array([*FRAME, *[(x2, y2, x1, y1) for x1, y1, x2, y2 in walls]])
    np.testing.assert_array_equal(
        ray_distances((0.45, 0.5), heading, forward),
        ray_distances((0.45, 0.5), heading, backward),
    )
