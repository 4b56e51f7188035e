"""Numba kernels that simulate P trees x C arenas (SPEC §3, §5b; docs/architecture.md).

Why numba: a paper-sized run is 216 M robot steps, each interpreting a GP tree of ~100 nodes
and casting 5 rays against the walls. The kernels interpret each tree once per time step for
all of its arenas together (the stack holds one value per arena), take only flat arrays, and
run trees in parallel. Trees are independent, so results do not depend on the thread count.

Walls are axis-aligned, which makes ray casting and the collision test a few multiplications
per segment. Segments are split per arena into horizontal rows ``(y, x_lo, x_hi)`` and
vertical rows ``(x, y_lo, y_hi)``.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from currigen.gp._opcodes import (
    ADD,
    DIV,
    GT,
    LOG,
    LT,
    MAX,
    MIN,
    MUL,
    SUB,
    TANH,
)
from currigen.gp._scalar import sign as _sign

#: Ray directions relative to the heading, in radians.
RAY_ANGLES = np.array([-math.pi / 2, -math.pi / 4, 0.0, math.pi / 4, math.pi / 2])
# Rays are the heading direction rotated by each offset (one sin/cos per step, not per ray).
RAY_COS = np.array([math.cos(a) for a in RAY_ANGLES])
RAY_SIN = np.array([math.sin(a) for a in RAY_ANGLES])

N_READINGS = 7
HISTORY = 5  # o(k-4) .. o(k)


@numba.njit(cache=True)
def run_code(code, c0, c1, reg, n):
    """Executes register instructions ``code[c0:c1]`` on the ``(rows, C)`` file ``reg``.

    Each instruction reads its operands at column j before writing column j, so a result may
    overwrite an operand's temporary in place.
    """
    for i in range(c0, c1):
        op = code[i, 0]
        d = code[i, 1]
        a = code[i, 2]
        b = code[i, 3]
        if op == ADD:
            for j in range(n):
                reg[d, j] = reg[a, j] + reg[b, j]
        elif op == SUB:
            for j in range(n):
                reg[d, j] = reg[a, j] - reg[b, j]
        elif op == MUL:
            for j in range(n):
                reg[d, j] = reg[a, j] * reg[b, j]
        elif op == DIV:
            for j in range(n):
                y = reg[b, j]
                reg[d, j] = 1.0 if y == 0.0 else reg[a, j] / y
        elif op == TANH:
            for j in range(n):
                reg[d, j] = math.tanh(reg[a, j])
        elif op == LOG:
            for j in range(n):
                x = reg[a, j]
                reg[d, j] = math.log(x) if x > 0.0 else 0.0
        elif op == MAX:
            for j in range(n):
                x = reg[a, j]
                y = reg[b, j]
                if x != x or y != y:
                    reg[d, j] = np.nan
                else:
                    reg[d, j] = x if x >= y else y
        elif op == MIN:
            for j in range(n):
                x = reg[a, j]
                y = reg[b, j]
                if x != x or y != y:
                    reg[d, j] = np.nan
                else:
                    reg[d, j] = x if x <= y else y
        elif op == GT:
            for j in range(n):
                reg[d, j] = _sign(reg[a, j] - reg[b, j])
        elif op == LT:
            for j in range(n):
                reg[d, j] = _sign(reg[b, j] - reg[a, j])
        else:  # IF
            c = code[i, 4]
            for j in range(n):
                reg[d, j] = reg[b, j] if reg[a, j] > 0.0 else reg[c, j]


@numba.njit(cache=True, inline="always")
def _cast(px, py, dx, dy, hseg, h0, h1, vseg, v0, v1, cap):
    """Distance along the unit ray (dx, dy) from (px, py) to the nearest segment, capped."""
    best = cap
    if dy != 0.0:
        for s in range(h0, h1):
            t = (hseg[s, 0] - py) / dy
            if t >= 0.0 and t < best:
                x = px + t * dx
                if hseg[s, 1] <= x <= hseg[s, 2]:
                    best = t
    if dx != 0.0:
        for s in range(v0, v1):
            t = (vseg[s, 0] - px) / dx
            if t >= 0.0 and t < best:
                y = py + t * dy
                if vseg[s, 1] <= y <= vseg[s, 2]:
                    best = t
    return best


@numba.njit(cache=True, inline="always")
def _collides(px, py, hseg, h0, h1, vseg, v0, v1, radius):
    """True if the point is within ``radius`` of any segment (distance <= r).

    Beside a segment the distance is the plain coordinate gap (no squaring), so a robot that
    drives square onto a wall stops exactly where the spec's ``distance <= r`` says.
    """
    for s in range(h0, h1):
        ddy = py - hseg[s, 0]
        if abs(ddy) <= radius:
            if hseg[s, 1] <= px <= hseg[s, 2]:
                return True
            ddx = hseg[s, 1] - px if px < hseg[s, 1] else px - hseg[s, 2]
            if math.sqrt(ddx * ddx + ddy * ddy) <= radius:
                return True
    for s in range(v0, v1):
        ddx = px - vseg[s, 0]
        if abs(ddx) <= radius:
            if vseg[s, 1] <= py <= vseg[s, 2]:
                return True
            ddy = vseg[s, 1] - py if py < vseg[s, 1] else py - vseg[s, 2]
            if math.sqrt(ddx * ddx + ddy * ddy) <= radius:
                return True
    return False


@numba.njit(cache=True, inline="always")
def _wrap(a):
    return a - 2.0 * math.pi * math.floor((a + math.pi) / (2.0 * math.pi))


@numba.njit(cache=True)
def _observe(x, y, th, tx, ty, hseg, h0, h1, vseg, v0, v1, cap, out):
    """Writes the 7 normalized readings of one pose into ``out`` (7,)."""
    c = math.cos(th)
    s = math.sin(th)
    for k in range(5):
        dx = c * RAY_COS[k] - s * RAY_SIN[k]
        dy = s * RAY_COS[k] + c * RAY_SIN[k]
        d = _cast(x, y, dx, dy, hseg, h0, h1, vseg, v0, v1, cap)
        out[k] = d / (cap / 2.0) - 1.0
    ddx = tx - x
    ddy = ty - y
    dist = math.sqrt(ddx * ddx + ddy * ddy)
    out[5] = min(dist, cap) / (cap / 2.0) - 1.0
    out[6] = _wrap(math.atan2(ddy, ddx) - th) / math.pi


@numba.njit(cache=True, inline="always")
def wheel_speeds(out, v_max):
    """Tree output ``a'`` -> ``(left, right)`` wheel speeds in metres per step."""
    if not math.isfinite(out):
        out = 0.0  # a NaN or infinite tree output drives straight
    return steering_speeds(math.tanh(out), v_max)


@numba.njit(cache=True, inline="always")
def steering_speeds(h, v_max):
    """Steering ``h = tanh(a')`` in [-1, 1] -> ``(left, right)`` wheel speeds."""
    return v_max * (1.0 + 2.0 * min(0.0, h)), v_max * (1.0 - 2.0 * max(0.0, h))


@numba.njit(cache=True, inline="always")
def drive(x, y, th, left, right, hseg, h0, h1, vseg, v0, v1, radius):
    """Moves along the heading unless blocked, then turns.

    Returns:
        ``(x, y, heading, blocked)`` after the step.
    """
    s = (left + right) / 2.0
    nx = x + s * math.cos(th)
    ny = y + s * math.sin(th)
    blocked = _collides(nx, ny, hseg, h0, h1, vseg, v0, v1, radius)
    if blocked:
        nx = x
        ny = y
    return nx, ny, th + (right - left) / (2.0 * radius), blocked


@numba.njit(cache=True, inline="always")
def move(x, y, th, out, hseg, h0, h1, vseg, v0, v1, radius, v_max):
    """One actuation from the raw tree output: wheel speeds, then ``drive``."""
    left, right = wheel_speeds(out, v_max)
    return drive(x, y, th, left, right, hseg, h0, h1, vseg, v0, v1, radius)


@numba.njit(cache=True)
def observe(x, y, th, tx, ty, hseg, h0, h1, vseg, v0, v1, cap):
    """The 7 normalized readings of one pose, ``(7,)``."""
    out = np.empty(N_READINGS)
    _observe(x, y, th, tx, ty, hseg, h0, h1, vseg, v0, v1, cap, out)
    return out


@numba.njit(cache=True)
def _simulate_tree(
    code, c0, c1, consts, k0, k1, out_row, n_rows, tasks_arena, t0, t1,
    hseg, h_ptr, vseg, v_ptr, starts, targets,
    steps, radius, v_max, cap,
    out_final, out_mean, out_min, out_coll, out_pos, record, out_traj,
):  # fmt: skip
    n = t1 - t0
    xs = np.empty(n)
    ys = np.empty(n)
    ths = np.zeros(n)
    hist = np.empty((n, HISTORY, N_READINGS))
    reg = np.empty((n_rows, n))
    for k in range(k0, k1):
        for j in range(n):
            reg[3 * N_READINGS + k - k0, j] = consts[k]
    sum_d = np.zeros(n)
    min_d = np.full(n, np.inf)
    last_d = np.zeros(n)
    coll = np.zeros(n, dtype=np.int64)
    obs = np.empty(N_READINGS)
    # A trajectory array wider than the pose also receives the 21 inputs used at each step.
    record_inputs = record and out_traj.shape[2] >= 3 + 3 * N_READINGS
    for j in range(n):
        a = tasks_arena[t0 + j]
        xs[j] = starts[a, 0]
        ys[j] = starts[a, 1]
        if record:
            out_traj[t0 + j, 0, 0] = xs[j]
            out_traj[t0 + j, 0, 1] = ys[j]
            out_traj[t0 + j, 0, 2] = 0.0
    for k in range(steps):
        slot = k % HISTORY
        old = (k + 1) % HISTORY  # holds o(k-4)
        for j in range(n):
            a = tasks_arena[t0 + j]
            _observe(
                xs[j], ys[j], ths[j], targets[a, 0], targets[a, 1],
                hseg, h_ptr[a], h_ptr[a + 1], vseg, v_ptr[a], v_ptr[a + 1], cap, obs,
            )  # fmt: skip
            if k == 0:
                for h in range(HISTORY):
                    for i in range(N_READINGS):
                        hist[j, h, i] = obs[i]
            else:
                for i in range(N_READINGS):
                    hist[j, slot, i] = obs[i]
            for i in range(N_READINGS):
                reg[i, j] = obs[i]
                reg[N_READINGS + i, j] = obs[i] - hist[j, old, i]
                # Oldest first, as the reference sums: o(k-4) + ... + o(k).
                acc = hist[j, old, i]
                for h in range(1, HISTORY):
                    acc += hist[j, (old + h) % HISTORY, i]
                reg[2 * N_READINGS + i, j] = acc / HISTORY
            if record_inputs:
                for i in range(3 * N_READINGS):
                    out_traj[t0 + j, k, 3 + i] = reg[i, j]
        run_code(code, c0, c1, reg, n)
        for j in range(n):
            a = tasks_arena[t0 + j]
            h0, h1, v0, v1 = h_ptr[a], h_ptr[a + 1], v_ptr[a], v_ptr[a + 1]
            nx, ny, nth, blocked = move(
                xs[j], ys[j], ths[j], reg[out_row, j], hseg, h0, h1, vseg, v0, v1, radius, v_max
            )
            xs[j] = nx
            ys[j] = ny
            ths[j] = nth
            if blocked:
                coll[j] += 1
            ddx = xs[j] - targets[a, 0]
            ddy = ys[j] - targets[a, 1]
            d = math.sqrt(ddx * ddx + ddy * ddy)
            sum_d[j] += d
            if d < min_d[j]:
                min_d[j] = d
            last_d[j] = d
            if record:
                out_traj[t0 + j, k + 1, 0] = xs[j]
                out_traj[t0 + j, k + 1, 1] = ys[j]
                out_traj[t0 + j, k + 1, 2] = ths[j]
    for j in range(n):
        t = t0 + j
        out_final[t] = last_d[j]
        out_mean[t] = sum_d[j] / steps
        out_min[t] = min_d[j]
        out_coll[t] = coll[j]
        out_pos[t, 0] = xs[j]
        out_pos[t, 1] = ys[j]


@numba.njit(cache=True, parallel=True)
def simulate_batch(
    code, code_ptr, consts, const_ptr, out_rows, n_rows, task_ptr, tasks_arena,
    hseg, h_ptr, vseg, v_ptr, starts, targets,
    steps, radius, v_max, cap,
    out_final, out_mean, out_min, out_coll, out_pos, record, out_traj,
):  # fmt: skip
    """Simulates every compiled program on its arenas; one parallel item per program.

    Args:
        code: ``(M, 5)`` concatenated register instructions (see ``_compile``); program p is
            ``code[code_ptr[p]:code_ptr[p+1]]`` with constants
            ``consts[const_ptr[p]:const_ptr[p+1]]``, result row ``out_rows[p]`` and a
            register file of ``n_rows[p]`` rows.
        task_ptr: ``(P+1,)``; program p runs on tasks ``task_ptr[p]:task_ptr[p+1]``.
        tasks_arena: ``(T,)`` arena index of each task.
        hseg, vseg: ``(H, 3)``/``(V, 3)`` horizontal ``(y, x_lo, x_hi)`` and vertical
            ``(x, y_lo, y_hi)`` segments; arena a owns rows ``h_ptr[a]:h_ptr[a+1]`` etc.
        starts, targets: ``(A, 2)`` positions in metres.
        steps: episode length; radius (m), v_max (m/step), cap (m, sensor range).
        out_*: ``(T,)`` outputs (final, mean and min distance in metres, collisions) and
            ``(T, 2)`` final positions; ``out_traj`` is ``(T, steps+1, 3)`` poses when
            ``record``, or ``(T, steps+1, 24)`` to also get the inputs of each step in
            columns 3..23 (the last row's inputs are left untouched).
    """
    n_prog = code_ptr.shape[0] - 1
    for p in numba.prange(n_prog):
        t0 = task_ptr[p]
        t1 = task_ptr[p + 1]
        if t1 > t0:
            _simulate_tree(
                code, code_ptr[p], code_ptr[p + 1], consts, const_ptr[p], const_ptr[p + 1],
                out_rows[p], n_rows[p], tasks_arena, t0, t1,
                hseg, h_ptr, vseg, v_ptr, starts, targets, steps, radius, v_max, cap,
                out_final, out_mean, out_min, out_coll, out_pos, record, out_traj,
            )  # fmt: skip
