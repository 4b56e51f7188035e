"""The batch kernel: P compiled programs x their arenas, 600 steps each (design §3, §5b).

Why numba: a paper-sized run is 216 M robot steps. Each program runs on all of its arenas
together, so its register code is decoded once per step for all of them
(:mod:`currigen.domains.navigation.sim._interpreter`); programs run in parallel and are
independent, so results do
not depend on the thread count or the schedule.

Work the kernel skips, all of it exactly (the results are bit-for-bit those of the plain
step-by-step simulation, which the reference tests check):

- **Readings the program never reads.** A ray, the target distance or the angle is computed
  only if the program reads it, its trend or its mean.
- **Values that cannot have changed.** The heading's cosine and sine are computed once per
  step and shared by the rays and the move (and kept while the heading is unchanged); the angle
  to the target keeps its ``atan2`` while the robot does not move, and the target distance of
  a step is the post-move distance of the previous one; the wheel speeds are reused while the
  tree output repeats.
- **Exact repeats.** The future of an episode depends only on the last five poses (the pose and
  the history of its readings). When those five poses equal the five poses ``q`` steps earlier
  (q = 1: a robot blocked against a wall with identical inputs every step; q > 1: a cycle,
  such as a robot rocking its heading back and forth against a wall), every later step repeats
  the step ``q`` earlier. The kernel then stops simulating that arena and fills in the rest:
  the same distances added to the running sum one by one in step order (so the mean is the
  same float), the same collisions, poses and inputs. The arena leaves the program's active
  columns, so the tree runs on fewer of them.

**No zero-division checks.** The kernel modules (this one, ``_kernels``, ``_interpreter``) are
compiled with numba's NumPy error model. Under the default Python model every ``/`` first tests
its divisor so that it can raise ``ZeroDivisionError``; that test costs about 2% of a robot-step
(``docs/reproduction/bench/README.md``). Nothing here divides by zero: every divisor is
a positive constant of the configuration (``SimConfig`` refuses others) or is guarded
(``_cast`` skips rows parallel to the ray, ``_div`` replaces a zero divisor), so the results are
exactly those of the Python model.
Functions inlined into a caller take the caller's model, so every kernel function states it.

**No reference counts in a step.** numba's reference-count pruning can fail for an array
passed into an inlined function, and every count left is an atomic call pair a robot-step. The
exact-repeat check is therefore written in the step loop, and ``_collides`` ends its loops on
their condition, which the pruner handles: 1.04-1.06x, identical records
(``docs/reproduction/bench/README.md``).
"""

from __future__ import annotations

import math

import numba
import numpy as np

from currigen.domains.navigation.sim._interpreter import run_code, run_code_scalar
from currigen.domains.navigation.sim._kernels import (
    HISTORY,
    N_READINGS,
    RAY_COS,
    RAY_SIN,
    _bin_of,
    _cast_near,
    _collides,
    _wrap,
    wheel_speeds,
)
from currigen.domains.navigation.sim._work_queue import claim_next
from currigen.gp._opcodes import ARITY, N_INPUTS

#: Longest cycle (in steps) the kernel looks for while a robot stands still.
MAX_PERIOD = 4
_RING = 8  # recent poses, distances and collisions kept per arena (> MAX_PERIOD)
_ARITY = ARITY


@numba.njit(cache=True, error_model="numpy")
def _used_inputs(code, c0, c1, out_row, all_inputs):
    """Input rows the program reads, and which of the 7 readings it needs to compute."""
    used = np.zeros(N_INPUTS, dtype=np.bool_)
    for i in range(c0, c1):
        for q in range(_ARITY[code[i, 0]]):  # tanh/log keep a memo row, not an operand, in b
            if code[i, 2 + q] < N_INPUTS:
                used[code[i, 2 + q]] = True
    if out_row < N_INPUTS:
        used[out_row] = True
    if all_inputs:
        used[:] = True
    need = np.zeros(N_READINGS, dtype=np.bool_)
    for u in range(N_INPUTS):
        if used[u]:
            need[u % N_READINGS] = True
    return np.flatnonzero(used), need


@numba.njit(cache=True, error_model="numpy")
def _simulate_program(
    code, c0, c1, consts, k0, k1, n_memo, out_row, n_rows, tasks_arena, t0, t1,
    bins, box, ray_h, ray_h_ptr, ray_v, ray_v_ptr, hit_h, hit_h_ptr, hit_v, hit_v_ptr,
    starts, targets, steps, radius, v_max, cap,
    out_final, out_mean, out_min, out_coll, out_pos, out_steps, record, out_traj,
):  # fmt: skip
    n = t1 - t0
    per_arena = bins * bins + 1
    record_inputs = record and out_traj.shape[2] >= 3 + 3 * N_READINGS
    used_rows, need = _used_inputs(code, c0, c1, out_row, record_inputs)
    half = cap / 2.0

    reg = np.empty((n_rows, n))
    for k in range(k0, k1):
        reg[N_INPUTS + k - k0, :] = consts[k]
    memo0 = N_INPUTS + k1 - k0
    reg[memo0 : memo0 + 2 * n_memo, :] = np.nan

    # Per-column state; column j simulates task col_task[j] (columns are compacted as arenas
    # finish early, so the active ones are always 0 .. n_act-1).
    col_task = np.arange(t0, t1)
    xs = np.empty(n)
    ys = np.empty(n)
    ths = np.zeros(n)
    cs = np.empty(n)
    sn = np.empty(n)
    ang = np.empty(n)
    moved = np.ones(n, dtype=np.bool_)
    turned = np.ones(n, dtype=np.bool_)
    hist = np.empty((n, HISTORY, N_READINGS))
    sum_d = np.zeros(n)
    min_d = np.full(n, np.inf)
    last_d = np.zeros(n)
    coll = np.zeros(n, dtype=np.int64)
    last_out = np.full(n, np.nan)
    last_left = np.zeros(n)
    last_right = np.zeros(n)
    # match[j, q]: consecutive steps whose new pose equals the pose q steps before it.
    match = np.zeros((n, MAX_PERIOD + 1), dtype=np.int64)
    ring = np.empty((n, _RING, 5))  # x, y, heading of pose m; d and blocked of step m-1
    obs = np.empty(N_READINGS)
    # cell[j]: the robot's bin in the segment index (arena a's bins start at a * per_arena).
    # Looked up once per step, at the position the disc is tested at, which is where the
    # robot then stands unless it is blocked.
    cell = np.empty(n, dtype=np.int64)
    for j in range(n):
        a = tasks_arena[col_task[j]]
        xs[j] = starts[a, 0]
        ys[j] = starts[a, 1]
        cell[j] = a * per_arena + _bin_of(xs[j], ys[j], box, a, bins)
        match[j, 1] = HISTORY - 1  # the history before step 0 repeats the first reading
        ring[j, 0, 0] = xs[j]
        ring[j, 0, 1] = ys[j]
        ring[j, 0, 2] = 0.0
        if record:
            out_traj[col_task[j], 0, 0] = xs[j]
            out_traj[col_task[j], 0, 1] = ys[j]
            out_traj[col_task[j], 0, 2] = 0.0

    n_act = n
    for k in range(steps):
        if n_act == 0:
            break
        slot = k % HISTORY
        old = (k + 1) % HISTORY  # holds o(k-4)
        for j in range(n_act):
            t = col_task[j]
            a = tasks_arena[t]
            x = xs[j]
            y = ys[j]
            th = ths[j]
            if turned[j]:
                cs[j] = math.cos(th)
                sn[j] = math.sin(th)
            c = cs[j]
            s = sn[j]
            # Only the segments within the sensor range of the robot's bin, on the side each
            # ray points to (SegmentIndex): the same nearest hit as against all of them.
            side0 = cell[j] * 2
            for r in range(5):
                if need[r]:
                    dx = c * RAY_COS[r] - s * RAY_SIN[r]
                    dy = s * RAY_COS[r] + c * RAY_SIN[r]
                    d = _cast_near(x, y, dx, dy, side0, ray_h, ray_h_ptr, ray_v, ray_v_ptr, cap)
                    obs[r] = d / half - 1.0
            tx = targets[a, 0]
            ty = targets[a, 1]
            if need[5]:
                dist = last_d[j]  # the post-move distance of the previous step
                if k == 0:
                    ddx = tx - x
                    ddy = ty - y
                    dist = math.sqrt(ddx * ddx + ddy * ddy)
                obs[5] = min(dist, cap) / half - 1.0
            if need[6]:
                if moved[j]:
                    ang[j] = math.atan2(ty - y, tx - x)
                obs[6] = _wrap(ang[j] - th) / math.pi
            for i in range(N_READINGS):
                if need[i]:
                    if k == 0:
                        for h in range(HISTORY):
                            hist[j, h, i] = obs[i]
                    else:
                        hist[j, slot, i] = obs[i]
            for u in used_rows:
                if u < N_READINGS:
                    reg[u, j] = obs[u]
                elif u < 2 * N_READINGS:
                    i = u - N_READINGS
                    reg[u, j] = obs[i] - hist[j, old, i]
                else:
                    i = u - 2 * N_READINGS
                    # Oldest first, as the reference sums: o(k-4) + ... + o(k).
                    acc = hist[j, old, i]
                    for h in range(1, HISTORY):
                        acc += hist[j, (old + h) % HISTORY, i]
                    reg[u, j] = acc / HISTORY
            if record_inputs:
                for i in range(3 * N_READINGS):
                    out_traj[t, k, 3 + i] = reg[i, j]

        if n_act == 1:
            run_code_scalar(code, c0, c1, reg, 0)
        else:
            run_code(code, c0, c1, reg, n_act)

        j = 0
        while j < n_act:
            t = col_task[j]
            a = tasks_arena[t]
            out = reg[out_row, j]
            if out == last_out[j]:
                left = last_left[j]
                right = last_right[j]
            else:
                left, right = wheel_speeds(out, v_max)
                last_out[j] = out
                last_left[j] = left
                last_right[j] = right
            x = xs[j]
            y = ys[j]
            th = ths[j]
            speed = (left + right) / 2.0
            nx = x + speed * cs[j]
            ny = y + speed * sn[j]
            ic = a * per_arena + _bin_of(nx, ny, box, a, bins)
            blocked = _collides(
                nx, ny, hit_h, hit_h_ptr[ic], hit_h_ptr[ic + 1], hit_v, hit_v_ptr[ic],
                hit_v_ptr[ic + 1], radius,
            )  # fmt: skip
            if blocked:
                nx = x
                ny = y
            else:
                cell[j] = ic
            nth = th + (right - left) / (2.0 * radius)
            moved[j] = not (nx == x and ny == y)
            turned[j] = nth != th
            if moved[j] or k == 0:
                ddx = nx - targets[a, 0]
                ddy = ny - targets[a, 1]
                d = math.sqrt(ddx * ddx + ddy * ddy)
            else:
                d = last_d[j]
            xs[j] = nx
            ys[j] = ny
            ths[j] = nth
            if blocked:
                coll[j] += 1
            sum_d[j] += d
            if d < min_d[j]:
                min_d[j] = d
            last_d[j] = d
            if record:
                out_traj[t, k + 1, 0] = nx
                out_traj[t, k + 1, 1] = ny
                out_traj[t, k + 1, 2] = nth
            # Record pose m = k + 1 and look for an exact repeat (period q). Written here: as
            # an inlined helper taking ring and match, in every form tried, it made numba keep
            # reference counts on both every step.
            m = k + 1
            slot_m = m % _RING
            ring[j, slot_m, 0] = nx
            ring[j, slot_m, 1] = ny
            ring[j, slot_m, 2] = nth
            ring[j, slot_m, 3] = d
            ring[j, slot_m, 4] = 1.0 if blocked else 0.0
            period = 0
            if moved[j]:
                # Cycles are looked for only while the robot stands still (where they occur).
                for q in range(MAX_PERIOD + 1):
                    match[j, q] = 0
            else:
                for q in range(1, min(MAX_PERIOD, m) + 1):
                    pq = (m - q) % _RING  # pose m - q
                    if ring[j, pq, 0] == nx and ring[j, pq, 1] == ny and ring[j, pq, 2] == nth:
                        match[j, q] += 1
                        if match[j, q] >= HISTORY:
                            period = q
                            break
                    else:
                        match[j, q] = 0
            if period > 0 and m < steps:
                _fill_in(
                    ring[j], period, m, steps, t, record, record_inputs, out_traj,
                    sum_d, coll, j,
                )  # fmt: skip
                _finish(t, m, ring[j, steps % _RING], sum_d[j], min_d[j], coll[j], steps,
                        out_final, out_mean, out_min, out_coll, out_pos, out_steps)  # fmt: skip
                n_act -= 1
                if j != n_act:
                    _move_column(n_act, j, reg, col_task, xs, ys, ths, cs, sn, ang, moved,
                                 turned, hist, sum_d, min_d, last_d, coll, cell, last_out,
                                 last_left, last_right, match, ring)  # fmt: skip
                continue
            j += 1

    for j in range(n_act):
        pose = np.array([xs[j], ys[j], ths[j], last_d[j], 0.0])
        _finish(col_task[j], steps, pose, sum_d[j], min_d[j], coll[j], steps,
                out_final, out_mean, out_min, out_coll, out_pos, out_steps)  # fmt: skip


@numba.njit(cache=True, error_model="numpy")
def _fill_in(ring, q, m0, steps, t, record, record_inputs, out_traj, sum_d, coll, j):
    """Steps ``m0 .. steps-1`` repeat the steps ``q`` earlier: add their distances in order."""
    for m in range(m0, steps):
        r = (m + 1) % _RING
        src = (m + 1 - q) % _RING
        for f in range(5):
            ring[r, f] = ring[src, f]
        sum_d[j] += ring[r, 3]
        if ring[r, 4] != 0.0:
            coll[j] += 1
        if record:
            out_traj[t, m + 1, 0] = ring[r, 0]
            out_traj[t, m + 1, 1] = ring[r, 1]
            out_traj[t, m + 1, 2] = ring[r, 2]
            if record_inputs:
                for i in range(3, out_traj.shape[2]):
                    out_traj[t, m, i] = out_traj[t, m - q, i]


@numba.njit(cache=True, error_model="numpy", inline="always")
def _finish(t, simulated, pose, sum_d, min_d, coll, steps,
            out_final, out_mean, out_min, out_coll, out_pos, out_steps):  # fmt: skip
    """Writes task t's record; ``pose`` is ``(x, y, heading, d, _)`` after the last step."""
    out_final[t] = pose[3]
    out_mean[t] = sum_d / steps
    out_min[t] = min_d
    out_coll[t] = coll
    out_pos[t, 0] = pose[0]
    out_pos[t, 1] = pose[1]
    out_steps[t] = simulated


@numba.njit(cache=True, error_model="numpy")
def _move_column(
    src, dst, reg, col_task, xs, ys, ths, cs, sn, ang, moved, turned, hist,
    sum_d, min_d, last_d, coll, cell, last_out, last_left, last_right, match, ring,
):  # fmt: skip
    """Moves column ``src`` into ``dst`` (whose arena has finished)."""
    reg[:, dst] = reg[:, src]
    for arr in (xs, ys, ths, cs, sn, ang, sum_d, min_d, last_d, last_out, last_left, last_right):
        arr[dst] = arr[src]
    col_task[dst] = col_task[src]
    moved[dst] = moved[src]
    turned[dst] = turned[src]
    coll[dst] = coll[src]
    cell[dst] = cell[src]
    hist[dst] = hist[src]
    match[dst] = match[src]
    ring[dst] = ring[src]


@numba.njit(cache=True, error_model="numpy", parallel=True)
def _simulate_batch(
    n_workers, code, code_ptr, consts, const_ptr, out_rows, n_rows, n_memo, task_ptr, tasks_arena,
    bins, box, ray_h, ray_h_ptr, ray_v, ray_v_ptr, hit_h, hit_h_ptr, hit_v, hit_v_ptr,
    starts, targets, steps, radius, v_max, cap,
    out_final, out_mean, out_min, out_coll, out_pos, out_steps, record, out_traj,
):  # fmt: skip
    """Simulates every compiled program on its arenas, ``n_workers`` threads claiming them.

    Args:
        n_workers: Workers (one per thread); each claims the next program until none is left.
        code: ``(M, 5)`` concatenated register instructions (see ``_compile``); program p is
            ``code[code_ptr[p]:code_ptr[p+1]]`` with constants
            ``consts[const_ptr[p]:const_ptr[p+1]]``, ``n_memo[p]`` memo pairs, result row
            ``out_rows[p]`` and a register file of ``n_rows[p]`` rows.
        task_ptr: ``(P+1,)``; program p runs on tasks ``task_ptr[p]:task_ptr[p+1]``.
        tasks_arena: ``(T,)`` arena index of each task.
        bins .. hit_v_ptr: the arenas' segments, listed per bin of a grid over each arena
            (:class:`~currigen.domains.navigation.sim._geometry_pack.SegmentIndex`, built for this
            ``cap`` and
            ``radius``).
        starts, targets: ``(A, 2)`` positions in metres.
        steps: episode length; radius (m), v_max (m/step), cap (m, sensor range).
        out_*: ``(T,)`` outputs (final, mean and min distance in metres, collisions, steps
            simulated before an exact repeat filled in the rest) and ``(T, 2)`` final
            positions; ``out_traj`` is ``(T, steps+1, 3)`` poses when ``record``, or
            ``(T, steps+1, 24)`` to also get the inputs of each step in columns 3..23 (the
            last row's inputs are left untouched).
    """
    n_prog = code_ptr.shape[0] - 1
    counter = np.zeros(1, dtype=np.int64)
    # One worker per thread, each claiming the next program until none is left (see
    # _work_queue: prange alone splits the programs into one fixed block per thread).
    for _ in numba.prange(n_workers):
        while True:
            p = claim_next(counter)
            if p >= n_prog:
                break
            t0 = task_ptr[p]
            t1 = task_ptr[p + 1]
            if t1 == t0:
                continue
            _simulate_program(
                code, code_ptr[p], code_ptr[p + 1], consts, const_ptr[p], const_ptr[p + 1],
                n_memo[p], out_rows[p], n_rows[p], tasks_arena, t0, t1,
                bins, box, ray_h, ray_h_ptr, ray_v, ray_v_ptr, hit_h, hit_h_ptr, hit_v,
                hit_v_ptr, starts, targets, steps, radius, v_max, cap,
                out_final, out_mean, out_min, out_coll, out_pos, out_steps, record, out_traj,
            )  # fmt: skip


def simulate_batch(*args) -> None:
    """:func:`_simulate_batch` with one worker per numba thread (same arguments, without
    ``n_workers``). Results do not depend on the number of threads."""
    _simulate_batch(numba.get_num_threads(), *args)
