"""Plain-Python reference of one navigation episode: the test oracle for the numba kernels.

Everything here is written for clarity, straight from ``docs/design.md`` §3/§5b and
``docs/architecture.md``, and is deliberately slow: one Python loop per step, per ray and per
segment, ``math`` on Python floats. The fast kernels in :mod:`currigen.domains.navigation.sim` must
agree with it to
about 1e-9 on poses and metrics, so every floating-point choice that could make two honest
implementations drift apart is fixed here and stated in the docstring of the function that
makes it (formula, operand order, summation order).

Units: positions and distances in metres, headings and angles in radians, time in steps
(one step is 0.1 s; ``v_max`` is a distance per step).

One step ``k`` (``k = 0 .. steps-1``) is:

1. observe the 7 raw readings at pose ``k`` and push them, normalized, into the 5-long history;
2. ``a' = policy(inputs)`` (non-finite -> 0), then the wheel speeds;
3. move along the *current* heading unless the candidate centre is within ``radius`` of a
   segment (then stay and count a collision);
4. turn (always, even when blocked); the heading is never wrapped;
5. record ``d(k+1)``, the Euclidean distance to the target after the move.
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

# The fitness and the "reached" test are the definitions every implementation shares; the
# oracle checks the physics, not a private copy of the scoring.
from currigen.domains.navigation.sim._config import (
    FINAL_WEIGHT,
    REACH_THRESHOLD,
    episode_fitness,
    episode_reached,
)

# Opcodes, restated from docs/architecture.md so that the oracle does not depend on currigen.gp.
ADD, SUB, MUL, DIV, LOG, MAX, MIN, TANH, GT, LT, IF, CONST, VAR = range(13)
ARITY = (2, 2, 2, 2, 1, 2, 2, 1, 2, 2, 3, 0, 0)
N_INPUTS = 21
N_READINGS = 7
HISTORY_LENGTH = 5

RAY_ANGLES = np.array([-math.pi / 2, -math.pi / 4, 0.0, math.pi / 4, math.pi / 2])
"""(5,) ray offsets from the heading, radians, in sensor order."""


# --------------------------------------------------------------------------------------------
# Tree evaluation
# --------------------------------------------------------------------------------------------


def _sign(v: float) -> float:
    """``sign`` with ``sign(NaN) = NaN`` and ``sign(+-0) = 0``."""
    if v != v:
        return math.nan
    if v > 0.0:
        return 1.0
    if v < 0.0:
        return -1.0
    return 0.0


def _max(x: float, y: float) -> float:
    """``numpy.maximum`` semantics: a NaN operand propagates."""
    if x != x or y != y:
        return math.nan
    return x if x >= y else y


def _min(x: float, y: float) -> float:
    """``numpy.minimum`` semantics: a NaN operand propagates."""
    if x != x or y != y:
        return math.nan
    return x if x <= y else y


def _apply(op: int, x: float, y: float, z: float) -> float:
    """Apply operator ``op`` to its children ``x`` (first), ``y``, ``z`` (unused ones are 0)."""
    if op == ADD:
        return x + y
    if op == SUB:
        return x - y
    if op == MUL:
        return x * y
    if op == DIV:
        # `y == 0` is False for NaN, so x / NaN is NaN, not 1.
        return 1.0 if y == 0.0 else x / y
    if op == LOG:
        # `x > 0` is False for NaN, so log(NaN) is 0 by the protection rule.
        return math.log(x) if x > 0.0 else 0.0
    if op == MAX:
        return _max(x, y)
    if op == MIN:
        return _min(x, y)
    if op == TANH:
        return math.tanh(x)
    if op == GT:
        return _sign(x - y)
    if op == LT:
        return _sign(y - x)
    if op == IF:
        # A NaN condition is not > 0, so it takes z.
        return y if x > 0.0 else z
    raise ValueError(f"opcode {op} is not an operator")


def reference_tree_value(ops: np.ndarray, vals: np.ndarray, inputs: np.ndarray) -> float:
    """Evaluate a prefix-encoded GP tree on one input vector.

    The prefix array is walked from the end to the start with a value stack; an operator pops
    its children with the first child on top, so ``[SUB, a, b]`` is ``a - b``.

    Args:
        ops: (n,) int8 opcodes (see ``docs/architecture.md``).
        vals: (n,) float64; the constant for ``CONST``, the input index for ``VAR``, else 0.
        inputs: (21,) controller inputs.

    Returns:
        The raw tree value (it may be NaN or infinite; callers map non-finite values to 0).

    Raises:
        ValueError: if the arrays do not encode exactly one well-formed tree.
    """
    if len(ops) != len(vals) or len(ops) == 0:
        raise ValueError(
            f"ops and vals must be non-empty and of equal length, got {len(ops)} and {len(vals)}"
        )
    stack: list[float] = []
    for i in range(len(ops) - 1, -1, -1):
        op = int(ops[i])
        if op == CONST:
            stack.append(float(vals[i]))
            continue
        if op == VAR:
            index = int(vals[i])
            if not 0 <= index < len(inputs):
                raise ValueError(f"VAR at position {i} reads input {index}, outside 0..20")
            stack.append(float(inputs[index]))
            continue
        if not 0 <= op < len(ARITY):
            raise ValueError(f"unknown opcode {op} at position {i}; valid opcodes are 0..12")
        arity = ARITY[op]
        if len(stack) < arity:
            raise ValueError(f"operator {op} at position {i} lacks children: malformed prefix")
        children = [stack.pop() for _ in range(arity)] + [0.0] * (3 - arity)
        stack.append(_apply(op, children[0], children[1], children[2]))
    if len(stack) != 1:
        raise ValueError(f"prefix array leaves {len(stack)} values, expected 1: not one tree")
    return stack[0]


# --------------------------------------------------------------------------------------------
# Geometry and sensors
# --------------------------------------------------------------------------------------------


def wrap_angle(a: float) -> float:
    """Wrap an angle (radians) to ``[-pi, pi)`` as ``a - 2 pi floor((a + pi) / (2 pi))``."""
    two_pi = 2.0 * math.pi
    return a - two_pi * math.floor((a + math.pi) / two_pi)


def point_segment_distance(px: float, py: float, segment: Sequence[float]) -> float:
    """Euclidean distance (metres) from point ``(px, py)`` to the closed segment ``x1,y1,x2,y2``.

    Projection parameter ``t = ((p - a) . (b - a)) / |b - a|^2`` clamped to ``[0, 1]``; the
    distance is ``sqrt(ex*ex + ey*ey)`` to the clamped point (a zero-length segment is a point).
    """
    x1, y1, x2, y2 = (float(c) for c in segment)
    sx, sy = x2 - x1, y2 - y1
    length2 = sx * sx + sy * sy
    t = 0.0 if length2 == 0.0 else ((px - x1) * sx + (py - y1) * sy) / length2
    t = min(1.0, max(0.0, t))
    ex, ey = px - (x1 + t * sx), py - (y1 + t * sy)
    return math.sqrt(ex * ex + ey * ey)


def collides(pos: Sequence[float], segments: np.ndarray, radius: float) -> bool:
    """Whether a disc of ``radius`` (metres) centred at ``pos`` (2,) touches any segment.

    Touching means ``point_segment_distance <= radius`` (the sqrt distance is compared, not
    its square). ``segments`` is an (n, 4) array.
    """
    px, py = float(pos[0]), float(pos[1])
    return any(point_segment_distance(px, py, seg) <= radius for seg in segments)


def ray_segment_distance(
    px: float, py: float, dx: float, dy: float, segment: Sequence[float]
) -> float:
    """Distance (metres) along the unit ray ``p + t d`` to a closed segment, or ``inf``.

    A hit needs ``t >= 0`` and the crossing point on the segment, end points included. A ray
    parallel to the segment never hits it, collinear included.

    Arena walls are axis-aligned, and for those the distance is computed with a single
    rounding, the most accurate possible: for a horizontal segment at height ``c``, parallel
    means ``dy == 0.0`` exactly, ``t = (c - py) / dy`` and the hit test is
    ``lo <= px + t * dx <= hi`` (vertical: swap the axes). Because the rays decide where a
    policy steers, any other rounding differs by an ulp now and then, and that ulp grows into a
    different trajectory within a few hundred steps; the kernels use these same expressions.

    Any other segment ``q + u s`` (``w = q - p``, ``a x b = ax*by - ay*bx``) uses the general
    solution: ``den = d x s`` (parallel when ``den == 0.0``), ``t = (w x s) / den`` and
    ``u = (w x d) / den`` with ``0 <= u <= 1``.
    """
    x1, y1, x2, y2 = (float(c) for c in segment)
    if y1 == y2 and x1 != x2:  # horizontal
        if dy == 0.0:
            return math.inf
        t = (y1 - py) / dy
        cross = px + t * dx
        hit = t >= 0.0 and min(x1, x2) <= cross <= max(x1, x2)
        return t if hit else math.inf
    if x1 == x2 and y1 != y2:  # vertical
        if dx == 0.0:
            return math.inf
        t = (x1 - px) / dx
        cross = py + t * dy
        hit = t >= 0.0 and min(y1, y2) <= cross <= max(y1, y2)
        return t if hit else math.inf
    sx, sy = x2 - x1, y2 - y1
    den = dx * sy - dy * sx
    if den == 0.0:
        return math.inf
    wx, wy = x1 - px, y1 - py
    t = (wx * sy - wy * sx) / den
    u = (wx * dy - wy * dx) / den
    return t if t >= 0.0 and 0.0 <= u <= 1.0 else math.inf


def ray_distances(
    pos: Sequence[float],
    heading: float,
    segments: np.ndarray,
    angles: np.ndarray = RAY_ANGLES,
    cap: float = 0.5,
) -> np.ndarray:
    """Distances (metres) along rays from the robot centre to the nearest segment, capped.

    Ray ``j`` has the direction of the heading rotated by ``angles[j]``:
    ``dx = c cos(a) - s sin(a)``, ``dy = s cos(a) + c sin(a)`` with ``c, s = cos, sin(heading)``
    (one sine and cosine per step instead of one per ray; the kernels do the same); see
    :func:`ray_segment_distance` for the hit rules.

    Args:
        pos: (2,) robot centre.
        heading: robot heading, radians (unwrapped is fine).
        segments: (n, 4) segments ``x1, y1, x2, y2``.
        angles: (m,) ray offsets from the heading, radians.
        cap: maximum reported distance, metres.

    Returns:
        (m,) float64 distances in ``[0, cap]``.
    """
    px, py = float(pos[0]), float(pos[1])
    out = np.empty(len(angles))
    c, s = math.cos(heading), math.sin(heading)
    for j, offset in enumerate(angles):
        ca, sa = math.cos(float(offset)), math.sin(float(offset))
        dx, dy = c * ca - s * sa, s * ca + c * sa
        best = cap
        for seg in segments:
            best = min(best, ray_segment_distance(px, py, dx, dy, seg))
        out[j] = best
    return out


def observe(
    pose: Sequence[float],
    segments: np.ndarray,
    target: Sequence[float],
    *,
    sensor_range: float = 0.5,
) -> np.ndarray:
    """The 7 raw readings at a pose.

    Args:
        pose: (3,) ``x, y, theta`` (metres, metres, radians).
        segments: (n, 4) segments, frame included.
        target: (2,) target position, metres.
        sensor_range: cap of the rays and of the target distance, metres.

    Returns:
        (7,) float64: rays at ``RAY_ANGLES`` (metres, capped), target distance
        ``min(sqrt(dx*dx + dy*dy), sensor_range)`` (metres) and the target angle
        ``wrap_angle(atan2(ty - y, tx - x) - theta)`` in ``[-pi, pi)`` (radians, positive means
        the target is to the left).
    """
    x, y, theta = float(pose[0]), float(pose[1]), float(pose[2])
    rays = ray_distances((x, y), theta, segments, RAY_ANGLES, sensor_range)
    dx, dy = float(target[0]) - x, float(target[1]) - y
    distance = min(math.sqrt(dx * dx + dy * dy), sensor_range)
    angle = wrap_angle(math.atan2(dy, dx) - theta)
    return np.array([*rays, distance, angle])


def normalize(raw: np.ndarray, *, sensor_range: float = 0.5) -> np.ndarray:
    """Map raw readings (7,) to ``[-1, 1]``.

    Distances: ``v / (sensor_range / 2) - 1`` (``v / 0.25 - 1`` by default); angle: ``a / pi``.
    """
    half = sensor_range / 2.0
    out = np.empty(N_READINGS)
    for i in range(N_READINGS - 1):
        out[i] = float(raw[i]) / half - 1.0
    out[N_READINGS - 1] = float(raw[N_READINGS - 1]) / math.pi
    return out


def controller_inputs(history: Sequence[np.ndarray]) -> np.ndarray:
    """The 21 controller inputs from the last 5 normalized readings.

    Args:
        history: 5 arrays (7,), oldest first: ``o(k-4), ..., o(k)``.

    Returns:
        (21,) float64: ``o(k)``, then the trend ``o(k) - o(k-4)``, then the mean. The mean is
        summed strictly left to right, ``((((o(k-4) + o(k-3)) + o(k-2)) + o(k-1)) + o(k)) / 5``
        (a division by 5, not a multiplication by 0.2), so that the numba kernel can match it
        to the last bit.
    """
    if len(history) != HISTORY_LENGTH:
        raise ValueError(f"history must hold {HISTORY_LENGTH} readings, got {len(history)}")
    current, oldest = history[-1], history[0]
    out = np.empty(N_INPUTS)
    for i in range(N_READINGS):
        total = 0.0
        for reading in history:  # oldest first: this is the summation order
            total += float(reading[i])
        out[i] = float(current[i])
        out[N_READINGS + i] = float(current[i]) - float(oldest[i])
        out[2 * N_READINGS + i] = total / HISTORY_LENGTH
    return out


# --------------------------------------------------------------------------------------------
# Actuation and motion
# --------------------------------------------------------------------------------------------


def wheel_speeds(a: float, v_max: float = 0.01) -> tuple[float, float]:
    """Wheel speeds (metres per step) from the tree output ``a'``.

    ``h = tanh(a')`` (a non-finite ``a'`` counts as 0); ``left = v_max (1 + 2 min(0, h))``,
    ``right = v_max (1 - 2 max(0, h))``. So ``a' = 0`` drives straight, ``a' >> 0`` spins
    clockwise in place, ``a' << 0`` counter-clockwise.
    """
    if not math.isfinite(a):
        a = 0.0
    h = math.tanh(a)
    return v_max * (1.0 + 2.0 * min(0.0, h)), v_max * (1.0 - 2.0 * max(0.0, h))


def step(
    pose: Sequence[float],
    left: float,
    right: float,
    segments: np.ndarray,
    radius: float = 0.02,
) -> tuple[np.ndarray, bool]:
    """Advance the pose by one step: move along the current heading, then turn.

    The candidate centre is ``p + s (cos theta, sin theta)`` with ``s = (left + right) / 2``.
    If it touches a segment (:func:`collides`) the robot keeps its position and the step is a
    collision, even when ``s == 0``. The heading then changes by ``(right - left) / (2 radius)``
    whether or not the robot moved, and is not wrapped.

    Args:
        pose: (3,) ``x, y, theta``.
        left: left wheel speed, metres per step.
        right: right wheel speed, metres per step.
        segments: (n, 4) segments.
        radius: robot radius, metres.

    Returns:
        The new (3,) pose and whether the move was blocked.
    """
    x, y, theta = float(pose[0]), float(pose[1]), float(pose[2])
    s = (left + right) / 2.0
    nx, ny = x + s * math.cos(theta), y + s * math.sin(theta)
    blocked = collides((nx, ny), segments, radius)
    if not blocked:
        x, y = nx, ny
    theta = theta + (right - left) / (2.0 * radius)
    return np.array([x, y, theta]), blocked


# --------------------------------------------------------------------------------------------
# Episodes
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class ReferenceEpisode:
    """Record of one episode.

    Attributes:
        poses: (steps + 1, 3) ``x, y, theta`` of steps ``0 .. steps`` (metres, radians).
        distances: (steps,) post-move distances to the target ``d(1) .. d(steps)``, metres.
        final_distance: ``d(steps)``, metres.
        mean_distance: mean of ``d(1..steps)``, summed left to right then divided by ``steps``.
        min_distance: minimum of ``d(1..steps)``, metres.
        collisions: number of blocked steps.
        reached: ``final_distance < reach_threshold``
            (:func:`currigen.domains.navigation.sim._config.episode_reached`).
        fitness: ``f_single``, :func:`currigen.domains.navigation.sim._config.episode_fitness` of
        the final and
            mean distance (lower is better).
        inputs: (steps, 21) controller inputs of steps ``0 .. steps-1``, or None unless asked.
    """

    poses: np.ndarray
    distances: np.ndarray
    final_distance: float
    mean_distance: float
    min_distance: float
    collisions: int
    reached: bool
    fitness: float
    inputs: np.ndarray | None = None


def _check_layout(segments: np.ndarray, start: np.ndarray, target: np.ndarray, steps: int):
    segments = np.asarray(segments, dtype=np.float64)
    start = np.asarray(start, dtype=np.float64)
    target = np.asarray(target, dtype=np.float64)
    if segments.ndim != 2 or segments.shape[1] != 4:
        raise ValueError(f"segments must be an (n, 4) array of x1,y1,x2,y2, got {segments.shape}")
    if start.shape != (2,) or target.shape != (2,):
        raise ValueError(f"start and target must be (2,) arrays, got {start.shape}, {target.shape}")
    if steps < 1:
        raise ValueError(f"steps must be at least 1, got {steps}")
    return segments, start, target


def reference_policy_episode(
    policy_fn: Callable[[np.ndarray], float],
    segments: np.ndarray,
    start: np.ndarray,
    target: np.ndarray,
    *,
    steps: int = 600,
    radius: float = 0.02,
    v_max: float = 0.01,
    sensor_range: float = 0.5,
    record_inputs: bool = False,
    final_weight: float = FINAL_WEIGHT,
    reach_threshold: float = REACH_THRESHOLD,
) -> ReferenceEpisode:
    """Run one episode driven by any Python policy.

    Args:
        policy_fn: maps the (21,) inputs to ``a'``; called once per step, in step order, so a
            stateful closure may count steps. A non-finite output counts as 0.
        segments: (n, 4) segments, frame included (the frame is not added here).
        start: (2,) start position, metres; the heading starts at 0.
        target: (2,) target position, metres.
        steps: episode length in steps.
        radius: robot radius, metres.
        v_max: maximum wheel speed, metres per step.
        sensor_range: cap of rays and target distance, metres.
        record_inputs: also return the (steps, 21) inputs.
        final_weight: weight of ``d(steps)`` in the fitness (the mean gets the rest).
        reach_threshold: final distance below which the target counts as reached, metres.

    Returns:
        The :class:`ReferenceEpisode`.
    """
    segments, start, target = _check_layout(segments, start, target, steps)
    poses = np.empty((steps + 1, 3))
    poses[0] = (start[0], start[1], 0.0)
    distances = np.empty(steps)
    inputs_log = np.empty((steps, N_INPUTS)) if record_inputs else None
    history: deque[np.ndarray] = deque(maxlen=HISTORY_LENGTH)
    collisions = 0
    for k in range(steps):
        raw = observe(poses[k], segments, target, sensor_range=sensor_range)
        reading = normalize(raw, sensor_range=sensor_range)
        if k == 0:
            # Padding: before step 0 the history repeats the first reading.
            history.extend([reading] * (HISTORY_LENGTH - 1))
        history.append(reading)
        inputs = controller_inputs(history)
        if inputs_log is not None:
            inputs_log[k] = inputs
        left, right = wheel_speeds(float(policy_fn(inputs)), v_max)
        poses[k + 1], blocked = step(poses[k], left, right, segments, radius)
        collisions += int(blocked)
        dx, dy = target[0] - poses[k + 1, 0], target[1] - poses[k + 1, 1]
        distances[k] = math.sqrt(dx * dx + dy * dy)
    total = 0.0
    for d in distances:  # left to right, so the kernel's plain loop matches
        total += float(d)
    final, mean = float(distances[-1]), total / steps
    return ReferenceEpisode(
        poses=poses,
        distances=distances,
        final_distance=final,
        mean_distance=mean,
        min_distance=float(np.min(distances)),
        collisions=collisions,
        reached=bool(episode_reached(final, reach_threshold)),
        fitness=episode_fitness(final, mean, final_weight),
        inputs=inputs_log,
    )


def reference_episode(
    ops: np.ndarray,
    vals: np.ndarray,
    segments: np.ndarray,
    start: np.ndarray,
    target: np.ndarray,
    *,
    steps: int = 600,
    radius: float = 0.02,
    v_max: float = 0.01,
    sensor_range: float = 0.5,
    record_inputs: bool = False,
    final_weight: float = FINAL_WEIGHT,
    reach_threshold: float = REACH_THRESHOLD,
) -> ReferenceEpisode:
    """Run one episode driven by a prefix-encoded GP tree (see :func:`reference_tree_value`).

    Arguments other than ``ops``/``vals`` are those of :func:`reference_policy_episode`.
    """
    ops = np.asarray(ops, dtype=np.int8)
    vals = np.asarray(vals, dtype=np.float64)
    return reference_policy_episode(
        lambda inputs: reference_tree_value(ops, vals, inputs),
        segments,
        start,
        target,
        steps=steps,
        radius=radius,
        v_max=v_max,
        sensor_range=sensor_range,
        record_inputs=record_inputs,
        final_weight=final_weight,
        reach_threshold=reach_threshold,
    )
