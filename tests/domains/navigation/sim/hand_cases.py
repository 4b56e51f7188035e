"""Hand-worked simulation cases, as plain data shared by every implementation under test.

Each expected value below was worked out by hand (or from a closed form of the discrete update,
never by running a simulator), in metres, radians and steps. The cases only use NumPy and the
conventions of ``docs/architecture.md``; they do not import currigen, so the numba kernels can be
parametrized over exactly the same cases as the reference.

Layouts are built by hand: ``FRAME`` is the unit square (bottom, right, top, left) and always
comes first, then the walls of the case.

Three families:
    TREE_CASES: a prefix tree, the shared ``TREE_INPUTS`` and the expected value.
    SENSOR_CASES: a pose in a layout and the 7 expected raw readings.
    EPISODE_CASES: a tree, a layout, a step count and the expected record fields (None = not
        checked by the generic test).
CROSS_CHECK_CASES hold layouts and trees with no hand values, for comparing implementations
(bit for bit, in ``test_slanted_walls.py``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

# Opcodes of docs/architecture.md, restated so that this file is independent of the package.
ADD, SUB, MUL, DIV, LOG, MAX, MIN, TANH, GT, LT, IF, CONST, VAR = range(13)

ABS_TOL = 1e-9
"""Absolute tolerance (metres, radians) for comparing an implementation with a hand value."""

FRAME = (
    (0.0, 0.0, 1.0, 0.0),
    (1.0, 0.0, 1.0, 1.0),
    (0.0, 1.0, 1.0, 1.0),
    (0.0, 0.0, 0.0, 1.0),
)
SQRT2 = math.sqrt(2.0)


def c(value: float) -> tuple[int, float]:
    """A constant leaf."""
    return (CONST, float(value))


def x(index: int) -> tuple[int, float]:
    """An input leaf reading input ``index`` (0..20)."""
    return (VAR, float(index))


def tree(*nodes) -> tuple[tuple[int, ...], tuple[float, ...]]:
    """Flat prefix ``(ops, vals)`` from operators (bare ints) and leaves (``c``/``x``)."""
    pairs = [node if isinstance(node, tuple) else (node, 0.0) for node in nodes]
    return tuple(p[0] for p in pairs), tuple(p[1] for p in pairs)


def as_arrays(ops_vals) -> tuple[np.ndarray, np.ndarray]:
    """``(ops int8, vals float64)`` arrays from a ``tree(...)`` result."""
    ops, vals = ops_vals
    return np.asarray(ops, dtype=np.int8), np.asarray(vals, dtype=np.float64)


def layout(*walls: tuple[float, float, float, float]) -> np.ndarray:
    """(n, 4) segments: the frame, then ``walls``."""
    return np.array(FRAME + walls, dtype=np.float64)


# --------------------------------------------------------------------------------------------
# Trees
# --------------------------------------------------------------------------------------------

TREE_INPUTS = tuple(-1.0 + 0.1 * i for i in range(21))
"""(21,) inputs shared by the tree cases: input ``i`` is ``-1 + 0.1 i``."""

BIG = 1e200  # BIG * BIG overflows to +inf; inf - inf is NaN
INF_TREE = (MUL, c(BIG), c(BIG))
NAN_TREE = (SUB, MUL, c(BIG), c(BIG), MUL, c(BIG), c(BIG))


@dataclass(frozen=True)
class TreeCase:
    name: str
    ops: tuple[int, ...]
    vals: tuple[float, ...]
    expected: float  # NaN means "must be NaN"


def _tree_case(name: str, nodes: tuple, expected: float) -> TreeCase:
    ops, vals = tree(*nodes)
    return TreeCase(name, ops, vals, expected)


TREE_CASES = [
    _tree_case("constant leaf", (c(2.5),), 2.5),
    _tree_case("input leaf 3", (x(3),), TREE_INPUTS[3]),
    _tree_case("input leaf 20", (x(20),), TREE_INPUTS[20]),
    _tree_case("add", (ADD, c(1), c(2)), 3.0),
    _tree_case("sub takes first child minus second", (SUB, c(5), c(2)), 3.0),
    _tree_case("mul", (MUL, c(-1.5), c(4)), -6.0),
    _tree_case("div", (DIV, c(6), c(3)), 2.0),
    _tree_case("div takes first child over second", (DIV, c(1), c(4)), 0.25),
    _tree_case("div by zero is one", (DIV, c(7), c(0)), 1.0),
    _tree_case("div by negative zero is one", (DIV, c(7), c(-0.0)), 1.0),
    _tree_case("zero over zero is one", (DIV, c(0), c(0)), 1.0),
    _tree_case("div by a computed zero is one", (DIV, c(5), SUB, x(2), x(2)), 1.0),
    _tree_case("div by infinity is zero", (DIV, c(3), *INF_TREE), 0.0),
    _tree_case("div by nan is nan", (DIV, c(3), *NAN_TREE), math.nan),
    _tree_case("log of e", (LOG, c(math.e)), 1.0),
    _tree_case("log of zero is zero", (LOG, c(0)), 0.0),
    _tree_case("log of negative is zero", (LOG, c(-2)), 0.0),
    _tree_case("log of nan is zero", (LOG, *NAN_TREE), 0.0),
    _tree_case("max", (MAX, c(-1), c(2)), 2.0),
    _tree_case("min", (MIN, c(-1), c(2)), -1.0),
    _tree_case("max propagates nan", (MAX, *NAN_TREE, c(1)), math.nan),
    _tree_case("min propagates nan", (MIN, c(1), *NAN_TREE), math.nan),
    _tree_case("tanh", (TANH, c(0.5)), math.tanh(0.5)),
    _tree_case("tanh of infinity is one", (TANH, *INF_TREE), 1.0),
    _tree_case("gt greater", (GT, c(3), c(2)), 1.0),
    _tree_case("gt smaller", (GT, c(2), c(3)), -1.0),
    _tree_case("gt equal is zero", (GT, c(2), c(2)), 0.0),
    _tree_case("lt greater", (LT, c(3), c(2)), -1.0),
    _tree_case("lt smaller", (LT, c(2), c(3)), 1.0),
    _tree_case("lt equal is zero", (LT, c(2), c(2)), 0.0),
    _tree_case("gt of nan is nan", (GT, *NAN_TREE, c(1)), math.nan),
    _tree_case("gt of infinities is nan", (GT, *INF_TREE, *INF_TREE), math.nan),
    _tree_case("if positive takes y", (IF, c(1), c(7), c(8)), 7.0),
    _tree_case("if tiny positive takes y", (IF, c(1e-300), c(7), c(8)), 7.0),
    _tree_case("if zero takes z", (IF, c(0), c(7), c(8)), 8.0),
    _tree_case("if negative takes z", (IF, c(-1), c(7), c(8)), 8.0),
    _tree_case("if nan takes z", (IF, *NAN_TREE, c(7), c(8)), 8.0),
    _tree_case(
        "nested arithmetic with protected div",
        (ADD, MUL, x(0), c(2), DIV, x(1), c(0)),  # -1 * 2 + 1
        -1.0,
    ),
    _tree_case(
        "nested if on a comparison",
        (IF, GT, x(10), x(5), SUB, c(1), x(0), TANH, x(20)),  # 0 > -0.5, so 1 - (-1)
        2.0,
    ),
    _tree_case(
        "nested log max min tanh",
        (LOG, MAX, MUL, c(2), c(3), MIN, c(10), TANH, c(100)),  # log(max(6, min(10, 1)))
        math.log(6.0),
    ),
    _tree_case(
        "nested if taking z with comparison of inputs",
        (IF, LT, x(10), x(5), c(4), MIN, x(20), DIV, x(15), x(0)),  # min(1, 0.5 / -1)
        -0.5,
    ),
    _tree_case("overflow is infinity", INF_TREE, math.inf),
    _tree_case("infinity minus infinity is nan", NAN_TREE, math.nan),
]


# --------------------------------------------------------------------------------------------
# Sensors
# --------------------------------------------------------------------------------------------

_WALL_45 = (0.5625, 0.3125, 0.875, 0.625)  # on y = x - 0.25, from x = 0.5625 to 0.875


@dataclass(frozen=True)
class SensorCase:
    """Raw readings: rays at -pi/2, -pi/4, 0, pi/4, pi/2, target distance, target angle."""

    name: str
    segments: np.ndarray
    pose: tuple[float, float, float]
    target: tuple[float, float]
    expected: tuple[float, ...]


SENSOR_CASES = [
    # Axis rays reach the frame at exactly the cap; diagonal rays (0.5 sqrt 2) are capped.
    SensorCase("centre of empty arena", layout(), (0.5, 0.5, 0.0), (0.8, 0.5),
               (0.5, 0.5, 0.5, 0.5, 0.5, 0.3, 0.0)),
    # Exactly behind: atan2 gives pi, and [-pi, pi) wraps it to -pi.
    SensorCase("near the right frame facing it", layout(), (0.9, 0.5, 0.0), (0.5, 0.5),
               (0.5, 0.1 * SQRT2, 0.1, 0.1 * SQRT2, 0.5, 0.4, -math.pi)),
    # Diagonal rays hit x = 0.5 at y = 0.5 -+ 0.2, inside the wall.
    SensorCase("wall segment in front", layout((0.5, 0.25, 0.5, 0.75)), (0.3, 0.5, 0.0),
               (0.3, 0.9), (0.5, 0.2 * SQRT2, 0.2, 0.2 * SQRT2, 0.5, 0.4, math.pi / 2)),
    # Diagonal rays hit x = 0.5 at y = 0.5 -+ 0.2, outside the short wall, then go on to cap.
    SensorCase("short wall missed by diagonal rays", layout((0.5, 0.45, 0.5, 0.55)),
               (0.3, 0.5, 0.0), (0.3, 0.1), (0.5, 0.5, 0.2, 0.5, 0.5, 0.4, -math.pi / 2)),
    SensorCase("nearest of two walls in front",
               layout((0.8, 0.45, 0.8, 0.55), (0.6, 0.45, 0.6, 0.55)), (0.5, 0.5, 0.0),
               (0.5, 0.5), (0.5, 0.5, 0.1, 0.5, 0.5, 0.0, 0.0)),
    # The front ray meets the wall's end point (u = 0); the pi/4 ray meets it at y = 0.7.
    SensorCase("ray hits a wall endpoint", layout((0.7, 0.5, 0.7, 0.8)), (0.5, 0.5, 0.0),
               (0.5, 0.5), (0.5, 0.5, 0.2, 0.2 * SQRT2, 0.5, 0.0, 0.0)),
    # The front ray runs along the wall's line: parallel, no hit; it reaches the frame at 0.4.
    SensorCase("ray parallel to a collinear wall does not hit it",
               layout((0.7, 0.3, 0.8, 0.3)), (0.6, 0.3, 0.0), (0.9, 0.3),
               (0.3, 0.3 * SQRT2, 0.4, 0.5, 0.5, 0.3, 0.0)),
    SensorCase("target distance is capped near a corner", layout(), (0.1, 0.1, 0.0),
               (0.9, 0.9), (0.1, 0.1 * SQRT2, 0.5, 0.5, 0.5, 0.5, math.pi / 4)),
    # atan2 = pi - atan(1/3); left of the heading is positive.
    SensorCase("target behind left is a positive angle", layout(), (0.5, 0.5, 0.0),
               (0.2, 0.6), (0.5, 0.5, 0.5, 0.5, 0.5, math.hypot(0.3, 0.1),
                            math.pi - math.atan(1 / 3))),
    SensorCase("target behind right is a negative angle", layout(), (0.5, 0.5, 0.0),
               (0.2, 0.4), (0.5, 0.5, 0.5, 0.5, 0.5, math.hypot(0.3, 0.1),
                            -(math.pi - math.atan(1 / 3)))),
    # Heading -3pi/4 points down-left and the target is up-left at 3pi/4; the raw difference
    # 3pi/2 wraps to -pi/2 (the target is on the robot's right).
    SensorCase("target angle wraps past pi", layout(), (0.5, 0.5, -3 * math.pi / 4),
               (0.2, 0.8), (0.5, 0.5, 0.5, 0.5, 0.5, 0.3 * SQRT2, -math.pi / 2)),
    # Heading pi/2 + 10 turns: rays and angle as with heading pi/2 (unwrapped headings work).
    SensorCase("unwrapped heading of many turns", layout(), (0.8, 0.5, math.pi / 2 + 20 * math.pi),
               (0.5, 0.5), (0.2, 0.2 * SQRT2, 0.5, 0.5, 0.5, 0.3, math.pi / 2)),
    # Facing left (pi): rays -pi/2 .. pi/2 point up, up-left, left, down-left, down.
    SensorCase("facing left near the bottom left corner", layout(), (0.2, 0.1, math.pi),
               (0.2, 0.3), (0.5, 0.2 * SQRT2, 0.2, 0.1 * SQRT2, 0.1, 0.2, -math.pi / 2)),
    # Slanted walls. _WALL_45 lies on y = x - 0.25: the front ray meets it at x = 0.75, the
    # -pi/4 ray at (0.625, 0.375), 0.125 sqrt 2 away; the pi/4 ray runs parallel to it.
    SensorCase("45 degree wall ahead", layout(_WALL_45), (0.5, 0.5, 0.0), (0.5, 0.8),
               (0.5, 0.125 * SQRT2, 0.25, 0.5, 0.5, 0.3, math.pi / 2)),
    # The front ray meets the slanted wall's lower end point (u = 0); the pi/4 ray would meet
    # its line at u = 2, past the other end.
    SensorCase("ray hits a slanted wall's end point", layout((0.75, 0.5, 0.875, 0.75)),
               (0.5, 0.5, 0.0), (0.5, 0.2), (0.5, 0.5, 0.25, 0.5, 0.5, 0.3, -math.pi / 2)),
    # Heading pi/4 square onto the wall x + y = 1: it is 0.25 sqrt 2 ahead; the rays at 0 and
    # pi/2 meet it 0.5 away (at the cap); the side rays run parallel to it, to the frame.
    SensorCase("heading square onto a wall across the diagonal",
               layout((0.125, 0.875, 0.875, 0.125)), (0.25, 0.25, math.pi / 4), (0.75, 0.75),
               (0.25 * SQRT2, 0.5, 0.25 * SQRT2, 0.5, 0.25 * SQRT2, 0.5, 0.0)),
]  # fmt: skip


# --------------------------------------------------------------------------------------------
# Episodes
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class EpisodeCase:
    """A tree-driven episode; the heading starts at 0. Fields left None are not checked."""

    name: str
    segments: np.ndarray
    start: tuple[float, float]
    target: tuple[float, float]
    ops: tuple[int, ...]
    vals: tuple[float, ...]
    steps: int
    poses: np.ndarray | None = None  # (steps + 1, 3)
    distances: np.ndarray | None = None  # (steps,)
    final_distance: float | None = None
    mean_distance: float | None = None
    min_distance: float | None = None
    collisions: int | None = None
    reached: bool | None = None
    fitness: float | None = None
    inputs: np.ndarray | None = None  # (steps, 21)


def _poses(xs, ys, thetas) -> np.ndarray:
    return np.column_stack(
        [np.asarray(xs, float), np.asarray(ys, float), np.asarray(thetas, float)]
    )


def _distances(poses: np.ndarray, target) -> np.ndarray:
    return np.hypot(poses[1:, 0] - target[0], poses[1:, 1] - target[1])


def arc_poses(start, s: float, omega: float, steps: int) -> np.ndarray:
    """Closed form of the discrete update with constant step ``s`` and turn ``omega``.

    ``x_k = x_0 + s sum_{j<k} cos(j omega)``, and the geometric sums are
    ``sum cos = sin(k w/2) cos((k-1) w/2) / sin(w/2)``,
    ``sum sin = sin(k w/2) sin((k-1) w/2) / sin(w/2)``; the heading is ``k omega``.
    """
    k = np.arange(steps + 1, dtype=float)
    half = omega / 2.0
    ratio = np.sin(k * half) / math.sin(half)
    return _poses(start[0] + s * ratio * np.cos((k - 1) * half),
                  start[1] + s * ratio * np.sin((k - 1) * half), k * omega)  # fmt: skip


def _straight_inputs(start_x: float, steps: int) -> np.ndarray:
    """(steps, 21) inputs of a robot driving right from (start_x, 0.5) towards (0.9, 0.5).

    Channels: side rays see the frame at 0.5 (normalized 1); the front ray is ``1 - x``; the
    diagonal rays ``min((1 - x) sqrt 2, 0.5)``; target distance ``0.9 - x``; angle 0.
    """
    k = np.arange(steps, dtype=float)
    front = 1.0 - (start_x + 0.01 * k)
    raw = np.column_stack([
        np.full(steps, 0.5), np.minimum(front * SQRT2, 0.5), front,
        np.minimum(front * SQRT2, 0.5), np.full(steps, 0.5), front - 0.1, np.zeros(steps),
    ])  # fmt: skip
    norm = raw / 0.25 - 1.0
    norm[:, 6] = raw[:, 6] / math.pi
    padded = np.vstack([np.repeat(norm[:1], 4, axis=0), norm])  # history before step 0
    trend = norm - padded[:-4]
    mean = sum(padded[j : j + steps] for j in range(5)) / 5.0
    return np.hstack([norm, trend, mean])


STRAIGHT = tree(c(0))
SPIN_CW = tree(c(50))  # tanh(50) == 1.0 exactly: left = v_max, right = -v_max
SPIN_CCW = tree(c(-50))
HALF_RIGHT = tree(c(math.atanh(0.5)))  # tanh = 0.5: left = 0.01, right = 0, s = 0.005, w = -0.25
SOFT_LEFT = tree(c(math.atanh(-0.3)))  # left = 0.004, right = 0.01, s = 0.007, w = +0.15

_K20 = np.arange(21)
_straight_20 = _poses(0.2 + 0.01 * _K20, np.full(21, 0.5), np.zeros(21))
_WALL_X07 = (0.7, 0.3, 0.7, 0.7)
# Straight into the wall at x = 0.7 from x = 0.505: 17 moves reach 0.675 (0.025 from it); the
# candidate 0.685 would be 0.015 away, so the remaining 13 steps are blocked.
_wall_stop = _poses(0.505 + 0.01 * np.minimum(np.arange(31), 17), np.full(31, 0.5), np.zeros(31))
# Into the right frame from 0.905: 7 moves reach 0.975; 8 blocked steps.
_frame_stop = _poses(0.905 + 0.01 * np.minimum(np.arange(16), 7), np.full(16, 0.5), np.zeros(16))
# 0.023 from the wall, s = 0.005, turning -0.25/step: the candidate touches the wall while
# 0.005 cos(theta) >= 0.003, i.e. for theta = 0, -0.25, -0.5, -0.75 (4 blocked steps); at
# theta = -1 it moves.
_blocked_turn = _poses(
    [0.677] * 5 + [0.677 + 0.005 * math.cos(-1.0)],
    [0.5] * 5 + [0.5 + 0.005 * math.sin(-1.0)],
    -0.25 * np.arange(6),
)
# Straight into _WALL_45 from x = 0.505 along y = 0.5, which is (0.75 - x) / sqrt 2 from it:
# 21 moves reach 0.715 (0.0247 away); the candidate 0.725 would be 0.0177 away, so the
# remaining 9 steps are blocked.
_slanted_stop = _poses(0.505 + 0.01 * np.minimum(np.arange(31), 21), np.full(31, 0.5), np.zeros(31))
# Past the upper end (0.75, 0.478) of a wall on y = x - 0.272: the disc centre passes at least
# 0.022 from it (0.0311 from its interior), so no step is blocked.
_WALL_END = (0.5, 0.228, 0.75, 0.478)
_spin = _poses(np.full(11, 0.5), np.full(11, 0.5), -0.5 * np.arange(11))
_arc_cw = arc_poses((0.5, 0.5), 0.005, -0.25, 30)
_arc_ccw = arc_poses((0.3, 0.3), 0.007, 0.15, 45)
_short = np.array([0.005, 0.005, 0.015])  # target 0.215 passed between steps 2 and 3
_offset = np.array([math.hypot(0.02, 0.04), math.hypot(0.01, 0.04), 0.04])

EPISODE_CASES = [
    EpisodeCase("straight in an empty arena", layout(), (0.2, 0.5), (0.8, 0.5), *STRAIGHT, 20,
                poses=_straight_20, distances=0.6 - 0.01 * _K20[1:], final_distance=0.4,
                mean_distance=0.495, min_distance=0.4, collisions=0, reached=False,
                fitness=0.9 * 0.4 + 0.1 * 0.495),
    EpisodeCase("nan tree output drives straight", layout(), (0.2, 0.5), (0.8, 0.5),
                *tree(*NAN_TREE), 20, poses=_straight_20, collisions=0),
    EpisodeCase("infinite tree output drives straight", layout(), (0.2, 0.5), (0.8, 0.5),
                *tree(*INF_TREE), 20, poses=_straight_20, collisions=0),
    EpisodeCase("large positive output spins clockwise in place", layout(), (0.5, 0.5),
                (0.8, 0.5), *SPIN_CW, 10, poses=_spin, distances=np.full(10, 0.3),
                final_distance=0.3, mean_distance=0.3, min_distance=0.3, collisions=0,
                reached=False, fitness=0.3),
    EpisodeCase("large negative output spins counter-clockwise in place", layout(), (0.5, 0.5),
                (0.8, 0.5), *SPIN_CCW, 10, poses=_spin * np.array([1.0, 1.0, -1.0]),
                collisions=0),
    EpisodeCase("half right output drives a clockwise arc", layout(), (0.5, 0.5), (0.8, 0.5),
                *HALF_RIGHT, 30, poses=_arc_cw, distances=_distances(_arc_cw, (0.8, 0.5)),
                collisions=0),
    EpisodeCase("soft left output drives a counter-clockwise arc", layout(), (0.3, 0.3),
                (0.8, 0.5), *SOFT_LEFT, 45, poses=_arc_ccw, collisions=0),
    EpisodeCase("straight into a wall stops short of it", layout(_WALL_X07), (0.505, 0.5),
                (0.9, 0.5), *STRAIGHT, 30, poses=_wall_stop,
                distances=_distances(_wall_stop, (0.9, 0.5)), final_distance=0.225,
                min_distance=0.225, collisions=13, reached=False),
    EpisodeCase("straight into the frame stops short of it", layout(), (0.905, 0.5), (0.1, 0.5),
                *STRAIGHT, 15, poses=_frame_stop, final_distance=0.875, collisions=8),
    EpisodeCase("blocked robot still turns", layout(_WALL_X07), (0.677, 0.5), (0.9, 0.5),
                *HALF_RIGHT, 5, poses=_blocked_turn, collisions=4),
    EpisodeCase("three steps past the target", layout(), (0.2, 0.5), (0.215, 0.5), *STRAIGHT, 3,
                distances=_short, final_distance=0.015, mean_distance=0.025 / 3,
                min_distance=0.005, collisions=0, reached=True,
                fitness=0.9 * 0.015 + 0.1 * 0.025 / 3),
    EpisodeCase("three steps towards an offset target", layout(), (0.2, 0.5), (0.23, 0.54),
                *STRAIGHT, 3, distances=_offset, final_distance=0.04,
                mean_distance=float(_offset.sum() / 3), min_distance=0.04, collisions=0,
                reached=True, fitness=0.9 * 0.04 + 0.1 * float(_offset.sum() / 3)),
    EpisodeCase("inputs hold current values, trends and means", layout(), (0.6, 0.5),
                (0.9, 0.5), *STRAIGHT, 10, inputs=_straight_inputs(0.6, 10)),
    EpisodeCase("straight into a 45 degree wall stops short of it", layout(_WALL_45),
                (0.505, 0.5), (0.2, 0.8), *STRAIGHT, 30, poses=_slanted_stop,
                final_distance=math.hypot(0.515, 0.3), collisions=9),
    EpisodeCase("straight past the end of a slanted wall does not touch it", layout(_WALL_END),
                (0.505, 0.5), (0.9, 0.5), *STRAIGHT, 30,
                poses=_poses(0.505 + 0.01 * np.arange(31), np.full(31, 0.5), np.zeros(31)),
                collisions=0),
]  # fmt: skip


# --------------------------------------------------------------------------------------------
# Cross-check cases (no hand values): compare two implementations on the same inputs
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class CrossCheckCase:
    name: str
    segments: np.ndarray
    start: tuple[float, float]
    target: tuple[float, float]
    ops: tuple[int, ...]
    vals: tuple[float, ...]
    steps: int = 600


_U_TRAP = layout((0.6, 0.3, 0.6, 0.7), (0.4, 0.3, 0.6, 0.3), (0.4, 0.7, 0.6, 0.7))
_CORRIDOR = layout((0.0, 0.4, 0.7, 0.4), (0.3, 0.6, 1.0, 0.6))
# A v-shaped trap of two slanted walls and a wall at a shallow angle across the way out.
_V_TRAP = layout((0.4, 0.3, 0.7, 0.5), (0.4, 0.7, 0.7, 0.5), (0.75, 0.1, 0.9, 0.35))

CROSS_CHECK_CASES = [
    CrossCheckCase("homing on the target angle", layout(), (0.1, 0.1), (0.9, 0.8),
                   *tree(MUL, c(-3), x(6))),
    CrossCheckCase("wall follower in a u trap", _U_TRAP, (0.5, 0.5), (0.9, 0.5),
                   *tree(IF, GT, x(2), c(-0.6), MUL, c(-2), x(6), c(3))),
    CrossCheckCase("trend and mean driven policy in a corridor", _CORRIDOR, (0.1, 0.2),
                   (0.9, 0.8), *tree(ADD, MUL, c(4), x(8), SUB, x(20), TANH, x(16))),
    CrossCheckCase("protected operators in the loop", _U_TRAP, (0.2, 0.8), (0.8, 0.2),
                   *tree(DIV, LOG, x(5), MIN, x(13), MAX, x(1), x(3))),
    CrossCheckCase("homing into a v trap of slanted walls", _V_TRAP, (0.2, 0.5), (0.9, 0.5),
                   *tree(MUL, c(-3), x(6))),
    CrossCheckCase("wall follower along slanted walls", _V_TRAP, (0.55, 0.5), (0.1, 0.9),
                   *tree(IF, GT, x(2), c(-0.6), MUL, c(-2), x(6), c(3))),
]  # fmt: skip
