"""The JGEA-semantics episode kernel: P programs x A arenas, as the authors' Java runs them.

Why numba: the ``jgea`` profile runs whole MAP-Elites campaigns on this kernel, and every step
casts 5 rays against every segment. Why a kernel of its own: the paper profile's kernel
(:mod:`currigen.domains.navigation.sim._episodes`) follows the paper's text; this one follows
the authors' code (jsdynsym ``NavigationEnvironment``, ``EnhancedInput`` and
``SingleAgentTask``; JGEA's tree evaluation), step for step and operation for operation, so
that a stable episode matches their simulator to the last bit (``tests/data/oracle/``).

One episode (``tests/data/oracle/README.md`` states the same semantics):

- ``t`` runs 0, 0.1, 0.2, ... (a float sum) while ``t <= 60``: 600 steps. Each step the agent
  sees the previous observation (all zeros at first), then the environment moves with
  ``dT = t - t_previous``, which is 0 at the first step: the robot does not move then.
- Agent: the 21 inputs are the 7 readings, their trend ``(o - o_first) / (t - t_first)`` and
  their mean over the samples no older than 0.5 s (5 or 6 of them, with Java's compensated
  sum); the tree gives ``y``, and the wheels get ``1 + 2 min(0, tanh y)`` and
  ``1 - 2 max(0, tanh y)``.
- Environment: each wheel's speed is ``clip(a, -1, 1) * 0.1 * dT`` (NaN -> 0); the robot moves
  along its old heading by the mean of the two, and turns by
  ``asin(((v2 - v1) / 2 % r) / r)``, r = 0.02 m. It is blocked (keeps its position, still
  turns) if the new position is within r of a segment, or its path crosses one.
- Observation: ``[target distance, target angle, 5 rays]``, each mapped to [-1, 1]: distances
  clipped to [r, 0.5] m, the angle ``(atan2 - heading) % 2π`` over [-2π, 2π], a ray that hits
  nothing reads 1.
- Record: the distance to the target after every step (600 states, the start included); the
  fitness is ``0.1 * mean + 0.9 * final``.

The only intended difference from Java is in ``sin``, ``cos`` and ``log``, which are the
platform's (see :mod:`currigen.domains.navigation.sim._jgea_math`).

Skipped work, all of it exactly (the oracle and property tests check the results are the
same bits): an input that the program never reads is not computed, nor a ray that none of its
inputs needs; the rays' sines and cosines are kept while the heading does not change, and the
observation while the pose does not; segments too far to change a result are left out of the
blocking test and the rays (see ``_move`` and ``_observe``); a hit clearly behind a ray is
turned away without its ``atan2``.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from currigen.domains.navigation.sim._jgea_geometry import (
    LA,
    LB,
    POINT,
    box_gap,
    line_from,
    magnitude,
    path_crosses,
    point_segment_distance,
    ray_hit,
)
from currigen.domains.navigation.sim._jgea_math import (
    java_asin,
    java_atan2,
    java_clip,
    java_max,
    java_min,
    java_rem,
    java_tanh,
)
from currigen.domains.navigation.sim._jgea_tree import eval_tree
from currigen.gp._opcodes import N_INPUTS, VAR

# The authors' configuration (exp-files/winning.txt and the builders' defaults).
DT = 0.1  # s per step
T_MAX = 60.0  # s; steps run while t <= T_MAX
RADIUS = 0.02  # m
MAX_V = 0.1  # m/s (relative speed: a wheel moves MAX_V * dT per step)
SENSOR_RANGE = 0.5  # m
WINDOW = 0.5  # s, the enhanced inputs' memory


def _java_points(lo: float, hi: float, n: int) -> tuple[float, ...]:
    """jnb's ``DoubleRange(lo, hi).points(n)``: ``lo``, ``lo + step``, ... while ``<= hi``."""
    step = (hi - lo) / float(n)
    out = []
    v = lo
    while v <= hi:
        out.append(v)
        v = v + step
    return tuple(out)


#: Ray directions relative to the heading (radians): ``range(-1.57, 1.57).points(4)``.
SENSOR_ANGLES = np.array(_java_points(-1.57, 1.57, 4))
N_RAYS = SENSOR_ANGLES.shape[0]
N_OBS = N_RAYS + 2


def _count_steps() -> int:
    t, n = 0.0, 0
    while t <= T_MAX:
        n += 1
        t = t + DT
    return n


#: Steps per episode (600).
STEPS = _count_steps()

# Columns of the per-task result row.
FITNESS, FINAL_D, MEAN_D, DX, DY, N_COLLISIONS, FINAL_X, FINAL_Y, FINAL_HEADING = range(9)
N_RESULTS = 9
# Columns of the per-arena row.
START_X, START_Y, HEADING, TARGET_X, TARGET_Y, EXTENT_X, EXTENT_Y = range(7)
# Per-step records: the pose after the step and the tree output; the observation the agent
# saw, its 21 inputs and the two wheel commands.
POSE_COLUMNS = 4
TRACE_COLUMNS = N_OBS + N_INPUTS + 2

_TWO_PI = 2.0 * math.pi
_LO_ANGLE = -2.0 * math.pi
_SPAN_ANGLE = _TWO_PI - _LO_ANGLE
_SPAN_DIST = SENSOR_RANGE - RADIUS
_RAY_ANGLES = SENSOR_ANGLES
# Segments farther than these (box gaps, m) are left out where they cannot change a result:
# beyond the sensor range for rays, beyond 5 * MAX_V * dT (0.05 m) for the blocking tests.
_RAY_FAR = SENSOR_RANGE + 0.01
_NEAR = 0.06


@numba.njit(cache=True, error_model="numpy")
def needed_inputs(ops, vals, p0, p1):
    """Which of the 21 inputs program ``ops[p0:p1]`` reads."""
    used = np.zeros(N_INPUTS, dtype=np.bool_)
    for i in range(p0, p1):
        if ops[i] == VAR:
            used[int(vals[i])] = True
    return used


@numba.njit(cache=True, error_model="numpy", inline="always")
def _to_unit(v):
    """``SYMMETRIC_UNIT.denormalize``: [0, 1] -> [-1, 1], clipped."""
    return java_clip(v * 2.0 + -1.0, -1.0, 1.0)


@numba.njit(cache=True, error_model="numpy", inline="always")
def _dist_reading(d):
    """``DoubleRange(r, sensorRange).normalize``."""
    return (java_clip(d, RADIUS, SENSOR_RANGE) - RADIUS) / _SPAN_DIST


@numba.njit(cache=True, error_model="numpy")
def _observe(x, y, th, tx, ty, seg, s0, s1, need, ray_cs, far, obs):
    """The 7 readings at pose ``(x, y, th)`` into ``obs`` (``NavigationEnvironment.step``'s
    observation); ``ray_cs`` ``(N_RAYS, 2)`` holds ``cos, sin`` of each ray's angle. A reading
    the program does not need (``need`` (N_OBS,)) is left at 0. ``far`` is scratch space of
    ``s1 - s0`` booleans."""
    for s in range(s0, s1):
        far[s - s0] = box_gap(x, y, seg, s) > _RAY_FAR
    for r in range(N_RAYS):
        if not need[2 + r]:
            obs[2 + r] = 0.0
            continue
        angle = _RAY_ANGLES[r] + th
        rcos = ray_cs[r, 0]
        rsin = ray_cs[r, 1]
        ra, rb, rc = line_from(x, y, x + rcos, y + rsin)
        best = math.inf
        for s in range(s0, s1):
            # A segment whose box lies beyond the sensor range can only give a reading of 1,
            # the same as no hit, unless its line is parallel to the ray's (then Java's
            # intercept can come out NaN): skip the others.
            if far[s - s0] and ra * seg[s, LB] - seg[s, LA] * rb != 0.0:
                continue
            found, d = ray_hit(x, y, angle, rcos, rsin, ra, rb, rc, seg, s)
            if found:
                best = java_min(best, _dist_reading(d))
        obs[2 + r] = _to_unit(best)
    if need[0]:
        obs[0] = _to_unit(_dist_reading(magnitude(x - tx, y - ty)))
    else:
        obs[0] = 0.0
    if need[1]:
        a = java_rem(java_atan2(ty - y, tx - x) - th, _TWO_PI)
        obs[1] = _to_unit((java_clip(a, _LO_ANGLE, _TWO_PI) - _LO_ANGLE) / _SPAN_ANGLE)
    else:
        obs[1] = 0.0


@numba.njit(cache=True, error_model="numpy")
def _move(x, y, th, left, right, dt, seg, s0, s1):
    """One environment step from pose ``(x, y, th)`` with wheel commands ``left, right``:
    ``(x, y, th, blocked)`` after it."""
    max_v = MAX_V * dt
    v1 = java_clip(left, -1.0, 1.0) * max_v
    v2 = java_clip(right, -1.0, 1.0) * max_v
    if v1 != v1:
        v1 = 0.0
    if v2 != v2:
        v2 = 0.0
    r = (v1 + v2) / 2.0
    nx = x + r * math.cos(th)
    ny = y + r * math.sin(th)
    turn = java_asin(java_rem((v2 - v1) / 2.0, RADIUS) / RADIUS)
    min_d = math.inf
    for s in range(s0, s1):
        # Only the two tests below read min_d, and a segment this far cannot change them
        # (its distance is never NaN unless it has no length).
        if box_gap(nx, ny, seg, s) > _NEAR and seg[s, POINT] == 0.0:
            continue
        min_d = java_min(min_d, point_segment_distance(nx, ny, seg, s))
    blocked = min_d <= RADIUS
    if not blocked and min_d < 5.0 * max_v:  # Java tests crossings only this close
        for s in range(s0, s1):
            if path_crosses(seg, s, x, y, nx, ny):
                blocked = True
                break
    if blocked:
        return x, y, th + turn, True
    return nx, ny, th + turn, False


@numba.njit(cache=True, error_model="numpy", inline="always")
def _compensated_mean(hist, first, last, i):
    """``DoubleStream.average()`` of ``hist[first:last + 1, i]``: Java's compensated (Kahan)
    sum, as ``Collectors.sumWithCompensation`` and ``computeFinalSum`` (JDK 18+) do it."""
    total = 0.0
    comp = 0.0
    simple = 0.0
    for k in range(first, last + 1):
        v = hist[k, i]
        tmp = v - comp
        velvel = total + tmp
        comp = (velvel - total) - tmp
        total = velvel
        simple += v
    s = total - comp
    if s != s and math.isinf(simple):
        s = simple
    return s / (last - first + 1)


@numba.njit(cache=True, error_model="numpy", inline="always")
def _enhanced_inputs(hist, times, first, k, used, inputs):
    """``EnhancedInput.step``'s inputs from the samples ``first..k`` (the window): the 21 of
    them where ``used`` (N_INPUTS,) says so, 0 elsewhere."""
    t = times[k]
    dt = t - times[first]
    for i in range(N_OBS):
        o = hist[k, i]
        inputs[i] = o
        trend = 0.0
        if used[N_OBS + i] and dt != 0.0:
            trend = (o - hist[first, i]) / dt
        inputs[N_OBS + i] = trend
        inputs[2 * N_OBS + i] = _compensated_mean(hist, first, k, i) if used[2 * N_OBS + i] else 0.0


@numba.njit(cache=True, error_model="numpy", inline="always")
def _finish(res, arena, compensated, simple, n, d, n_coll, x, y, th):
    """Writes the result row: ``compensated`` and ``simple`` are the two sums of the ``n``
    distances to the target (``computeFinalSum``), ``d`` the last one, ``(x, y, th)`` the
    final pose."""
    s = compensated
    if s != s and math.isinf(simple):
        s = simple
    mean_d = s / n
    w = arena[EXTENT_X]
    h = arena[EXTENT_Y]
    tx = arena[TARGET_X]
    ty = arena[TARGET_Y]
    res[FITNESS] = 0.1 * mean_d + 0.9 * d
    res[FINAL_D] = d
    res[MEAN_D] = mean_d
    # NavigationFunctions.finalRobotP/finalTargetP (normalized), then "-(frx;ftx)"
    res[DX] = (java_clip(x, 0.0, w) - 0.0) / (w - 0.0) - (java_clip(tx, 0.0, w) - 0.0) / (w - 0.0)
    res[DY] = (java_clip(y, 0.0, h) - 0.0) / (h - 0.0) - (java_clip(ty, 0.0, h) - 0.0) / (h - 0.0)
    res[N_COLLISIONS] = n_coll
    res[FINAL_X] = x
    res[FINAL_Y] = y
    res[FINAL_HEADING] = th


@numba.njit(cache=True, error_model="numpy")
def _episode(ops, vals, p0, p1, seg, s0, s1, arena, variant, used, res, pose_rec, trace_rec):
    """One episode of program ``ops[p0:p1]`` in the arena of segments ``seg[s0:s1]`` and row
    ``arena``; writes the result row ``res`` (N_RESULTS,) and, when they have ``STEPS`` rows,
    the per-step records ``pose_rec`` (STEPS, POSE_COLUMNS) and ``trace_rec``
    (STEPS, TRACE_COLUMNS). Only the inputs ``used`` (N_INPUTS,) marks are computed."""
    need = np.zeros(N_OBS, dtype=np.bool_)  # the readings those inputs are made of
    for u in range(N_INPUTS):
        if used[u]:
            need[u % N_OBS] = True
    hist = np.empty((STEPS, N_OBS))  # the observation the agent saw at each step
    times = np.empty(STEPS)
    inputs = np.empty(N_INPUTS)
    stack = np.empty(max(p1 - p0, 1))
    obs = np.zeros(N_OBS)  # the environment's initial observation
    ray_cs = np.empty((N_RAYS, 2))
    far = np.empty(s1 - s0, dtype=np.bool_)
    record_poses = pose_rec.shape[0] == STEPS
    record_trace = trace_rec.shape[0] == STEPS
    x = arena[START_X]
    y = arena[START_Y]
    th = arena[HEADING]
    tx = arena[TARGET_X]
    ty = arena[TARGET_Y]
    ray_th = math.nan  # the heading ray_cs was computed for
    total = 0.0  # compensated sum of the distances to the target, as in _compensated_mean
    comp = 0.0
    simple = 0.0
    d = 0.0
    n_coll = 0
    t = 0.0
    prev_t = 0.0
    first = 0
    k = 0
    while t <= T_MAX:
        times[k] = t
        hist[k, :] = obs
        oldest = t - WINDOW
        while times[first] < oldest:
            first += 1
        _enhanced_inputs(hist, times, first, k, used, inputs)
        out = eval_tree(ops, vals, p0, p1, inputs, stack, variant)
        squashed = java_tanh(out)
        left = 1.0 + 2.0 * java_min(0.0, squashed)
        right = 1.0 - 2.0 * java_max(0.0, squashed)
        px, py, pth = x, y, th
        x, y, th, blocked = _move(x, y, th, left, right, t - prev_t, seg, s0, s1)
        prev_t = t
        if th != ray_th:
            for r in range(N_RAYS):
                angle = _RAY_ANGLES[r] + th
                ray_cs[r, 0] = math.cos(angle)
                ray_cs[r, 1] = math.sin(angle)
            ray_th = th
        # The observation is a function of the pose: a robot that neither moved nor turned
        # sees what it saw (but the first observation, all zeros, was not seen from a pose).
        if k == 0 or x != px or y != py or th != pth:
            _observe(x, y, th, tx, ty, seg, s0, s1, need, ray_cs, far, obs)
        d = magnitude(x - tx, y - ty)
        tmp = d - comp
        velvel = total + tmp
        comp = (velvel - total) - tmp
        total = velvel
        simple += d
        if blocked:
            n_coll += 1
        if record_poses:
            pose_rec[k, 0] = x
            pose_rec[k, 1] = y
            pose_rec[k, 2] = th
            pose_rec[k, 3] = out
        if record_trace:
            trace_rec[k, :N_OBS] = hist[k]
            trace_rec[k, N_OBS : N_OBS + N_INPUTS] = inputs
            trace_rec[k, N_OBS + N_INPUTS] = left
            trace_rec[k, N_OBS + N_INPUTS + 1] = right
        t = t + DT
        k += 1
    _finish(res, arena, total - comp, simple, k, d, n_coll, x, y, th)


@numba.njit(cache=True, error_model="numpy", parallel=True)
def simulate_tasks(
    ops,
    vals,
    prog_ptr,
    seg,
    seg_ptr,
    arenas,
    variant,
    task_prog,
    task_arena,
    res,
    pose_rec,
    trace_rec,
):
    """Runs every task (program ``task_prog[i]`` in arena ``task_arena[i]``) in parallel.

    Args:
        ops, vals, prog_ptr: programs concatenated; program p is ``ops[prog_ptr[p]:
            prog_ptr[p + 1]]``.
        seg, seg_ptr: ``segment_table`` rows, frame included; arena a owns
            ``seg[seg_ptr[a]:seg_ptr[a + 1]]``.
        arenas: ``(A, 7)`` rows (START_X .. EXTENT_Y).
        variant: index into ``_jgea_tree.VARIANTS``.
        res: ``(T, N_RESULTS)`` output.
        pose_rec, trace_rec: ``(T, STEPS, POSE_COLUMNS)`` and ``(T, STEPS, TRACE_COLUMNS)``
            outputs, or arrays with no rows to record nothing.

    Tasks are independent, so results do not depend on the number of threads.
    """
    n = task_prog.shape[0]
    empty_pose = np.empty((0, POSE_COLUMNS))
    empty_trace = np.empty((0, TRACE_COLUMNS))
    for i in numba.prange(n):
        p = task_prog[i]
        a = task_arena[i]
        p0 = prog_ptr[p]
        p1 = prog_ptr[p + 1]
        used = needed_inputs(ops, vals, p0, p1)
        rec_trace = trace_rec.shape[0] == n
        if rec_trace:
            used[:] = True
        _episode(
            ops,
            vals,
            p0,
            p1,
            seg,
            seg_ptr[a],
            seg_ptr[a + 1],
            arenas[a],
            variant,
            used,
            res[i],
            pose_rec[i] if pose_rec.shape[0] == n else empty_pose,
            trace_rec[i] if rec_trace else empty_trace,
        )
