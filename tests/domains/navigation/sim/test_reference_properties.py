"""Properties of random episodes: the disc never enters a wall and the path never crosses one."""

from __future__ import annotations

import math

import numpy as np
from hand_cases import FRAME
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from currigen.domains.navigation.sim._reference import reference_policy_episode

RADIUS = 0.02
STEPS = 100

coordinate = st.floats(0.05, 0.95)


@st.composite
def axis_aligned_walls(draw) -> np.ndarray:
    """(n, 4) frame plus 1..6 random horizontal or vertical walls inside the unit square."""
    walls = []
    for _ in range(draw(st.integers(1, 6))):
        a, b = draw(coordinate), draw(coordinate)
        length = draw(st.floats(0.02, 0.6))
        end = min(a + length, 0.98)
        walls.append((a, b, end, b) if draw(st.booleans()) else (b, a, b, end))
    return np.array(FRAME + tuple(walls))


@st.composite
def policies(draw):
    """A fresh policy callable: a constant, a sinusoid of the step, or a sinusoid of an input."""
    kind = draw(st.sampled_from(["constant", "of step", "of input"]))
    amplitude = draw(st.floats(-4.0, 4.0))
    omega = draw(st.floats(0.0, 2.0))
    phase = draw(st.floats(-math.pi, math.pi))
    index = draw(st.integers(0, 20))
    if kind == "constant":
        return lambda inputs: amplitude
    if kind == "of input":
        return lambda inputs: amplitude * math.sin(omega * 5 * inputs[index] + phase)
    counter = iter(range(10**9))  # the episode calls the policy once per step, in order
    return lambda inputs: amplitude * math.sin(omega * next(counter) + phase)


def _distance(px, py, ax, ay, bx, by) -> float:
    sx, sy = bx - ax, by - ay
    t = max(0.0, min(1.0, ((px - ax) * sx + (py - ay) * sy) / (sx * sx + sy * sy)))
    return math.hypot(px - ax - t * sx, py - ay - t * sy)


def _cross(ox, oy, ax, ay, bx, by) -> float:
    return (ax - ox) * (by - oy) - (ay - oy) * (bx - ox)


def segments_intersect(p, q, wall) -> bool:
    """Whether the closed segments ``p -> q`` and ``wall`` share a point (orientation test)."""
    ax, ay, bx, by = wall
    d1, d2 = _cross(ax, ay, bx, by, *p), _cross(ax, ay, bx, by, *q)
    d3, d4 = _cross(*p, *q, ax, ay), _cross(*p, *q, bx, by)
    if d1 * d2 < 0 and d3 * d4 < 0:
        return True
    # Touching or collinear cases: an end point lies on the other segment.
    return (
        _distance(*p, ax, ay, bx, by) == 0.0
        or _distance(*q, ax, ay, bx, by) == 0.0
        or (p != q and (_distance(ax, ay, *p, *q) == 0.0 or _distance(bx, by, *p, *q) == 0.0))
    )


@settings(max_examples=50, deadline=None, suppress_health_check=[HealthCheck.filter_too_much])
@given(segments=axis_aligned_walls(), start=st.tuples(coordinate, coordinate),
       target=st.tuples(coordinate, coordinate), policy=policies())  # fmt: skip
def test_random_episodes_never_enter_or_cross_a_wall(segments, start, target, policy):
    clearance = min(_distance(*start, *wall) for wall in segments)
    assume(clearance > RADIUS)  # a robot that starts inside a wall is out of scope
    record = reference_policy_episode(
        policy, segments, np.array(start), np.array(target), steps=STEPS, radius=RADIUS
    )
    positions = [tuple(pose) for pose in record.poses[:, :2].tolist()]
    for wall in segments:
        assert min(_distance(*pos, *wall) for pos in positions) > RADIUS
        for p, q in zip(positions[:-1], positions[1:], strict=True):
            assert not segments_intersect(p, q, wall)
    steps = np.hypot(*np.diff(record.poses[:, :2], axis=0).T)
    assert np.all(steps <= 0.01 + 1e-15)
    assert np.all(np.abs(np.diff(record.poses[:, 2])) <= 0.5 + 1e-15)
    assert 0 <= record.collisions <= STEPS


@settings(max_examples=10, deadline=None)
@given(start=st.tuples(coordinate, coordinate), amplitude=st.floats(-4.0, 4.0))
def test_the_same_episode_run_twice_gives_identical_records(start, amplitude):
    segments = np.array(FRAME + ((0.5, 0.2, 0.5, 0.8),))
    assume(min(_distance(*start, *wall) for wall in segments) > RADIUS)
    first, second = (
        reference_policy_episode(
            lambda inputs: amplitude * inputs[6], segments, np.array(start),
            np.array([0.9, 0.9]), steps=STEPS, record_inputs=True,
        )
        for _ in range(2)
    )  # fmt: skip
    np.testing.assert_array_equal(first.poses, second.poses)
    np.testing.assert_array_equal(first.inputs, second.inputs)
    assert first.fitness == second.fitness
