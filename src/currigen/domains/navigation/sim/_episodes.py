"""The batch kernel: P compiled programs x their arenas, 600 steps each (design §3, §5b).

Why numba: a paper-sized run is 216 M robot steps. Each program runs on all of its arenas
together, so its register code is decoded once per step for all of them
(:mod:`currigen.domains.navigation.sim._interpreter`); programs run in parallel and are
independent, so results do not depend on the thread count or the schedule. The arguments come
in groups (:mod:`currigen.domains.navigation.sim._batch_args`); walls at other angles than the
axes take a separate path that numba compiles only for batches that have them.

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
(``docs/reproduction/bench/README.md``).
Where a divisor can be zero, its quotient is discarded or replaced (``_cast`` skips rows
parallel to the ray, ``_cast_slanted`` drops the hit of a parallel one, ``_div`` replaces a
zero divisor); every other divisor is a positive constant of the configuration (``SimConfig``
refuses others), so the results are exactly those of the Python model. Functions inlined into
a caller take the caller's model, so every kernel function states it.

**No reference counts in a step.** Every array (or named tuple of arrays) handed to a helper
inlined into the step loop gets an atomic reference-count pair per call, which costs as much
as the arithmetic of a robot-step unless numba's pruner removes it (a first draft of this
module that passed the column state to its helpers freely ran 5 times slower). The pruner
removes a pair when the helper's last use of the array lies on a path every call takes and no
loop of another inlined helper lies between the helper's first and last use of it. So the
helpers load the column's state, compute, and store it back in one place (:func:`_sense`
stores before it casts the rays); the wall test runs in the loop itself, between
:func:`_aim` and :func:`_settle`, rather than inside a helper that holds the state; the
repeat check is one loop without ``break``; and ``_collides`` ends its loops on their
condition. Compiled, the step loop keeps no reference-count call.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numba
import numpy as np

from currigen.domains.navigation.sim._batch_args import POSE_WIDTH
from currigen.domains.navigation.sim._interpreter import run_code, run_code_scalar
from currigen.domains.navigation.sim._kernels import (
    HISTORY,
    N_READINGS,
    RAY_COS,
    RAY_SIN,
    _bin_of,
    _cast_near,
    _cast_slanted,
    _collides,
    _near_slanted,
    _wrap,
    wheel_speeds,
)
from currigen.domains.navigation.sim._work_queue import claim_next
from currigen.gp._opcodes import ARITY, N_INPUTS

#: Longest cycle (in steps) the kernel looks for while a robot stands still.
MAX_PERIOD = 4
_RING = 8  # recent poses, distances and collisions kept per arena (> MAX_PERIOD)
_ARITY = ARITY


class Columns(NamedTuple):
    """The state of a program's episodes, one column per arena still simulated.

    Column ``j`` simulates task ``task[j]``. When an arena finishes early, the last active
    column moves into its place (:func:`_move_column`), so the active columns are always
    ``0 .. n_act-1`` and the tree runs on no finished one.
    """

    task: np.ndarray  # (n,) task of each column
    x: np.ndarray  # (n,) pose
    y: np.ndarray
    heading: np.ndarray
    cos: np.ndarray  # (n,) cosine and sine of the heading, kept while it is unchanged
    sin: np.ndarray
    angle: np.ndarray  # (n,) atan2 towards the target, kept while the robot does not move
    moved: np.ndarray  # (n,) bool: the last step changed the position, the heading
    turned: np.ndarray
    hist: np.ndarray  # (n, HISTORY, N_READINGS) normalized readings, a ring over steps
    sum_d: np.ndarray  # (n,) running sum, least and last post-move target distance
    min_d: np.ndarray
    last_d: np.ndarray
    collisions: np.ndarray  # (n,) blocked steps
    # (n,) the robot's bin in the segment index (arena a's bins start at a * per_arena).
    # Looked up once per step, at the position the disc is tested at, which is where the
    # robot then stands unless it is blocked.
    cell: np.ndarray
    last_out: np.ndarray  # (n,) the last tree output and its wheel speeds
    last_left: np.ndarray
    last_right: np.ndarray
    # (n, MAX_PERIOD + 1): match[j, q] counts consecutive steps whose new pose equals the
    # pose q steps before it.
    match: np.ndarray
    ring: np.ndarray  # (n, _RING, 5) x, y, heading of pose m; d and blocked of step m-1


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
def register_file(programs, p, n):
    """Program ``p``'s ``(rows, n)`` register file for ``n`` columns, ready for step 0.

    The constants sit in the rows after the ``N_INPUTS`` input rows, then the memo pairs of
    ``tanh``/``log``, whose NaN operand no step's operand equals, so the first use computes.
    """
    k0 = programs.const_ptr[p]
    k1 = programs.const_ptr[p + 1]
    reg = np.empty((programs.n_rows[p], n))
    for k in range(k0, k1):
        reg[N_INPUTS + k - k0, :] = programs.consts[k]
    memo0 = N_INPUTS + k1 - k0
    reg[memo0 : memo0 + 2 * programs.n_memo[p], :] = np.nan
    return reg


@numba.njit(cache=True, error_model="numpy")
def _start_columns(tasks_arena, t0, t1, geometry, outputs):
    """The :class:`Columns` of tasks ``t0 .. t1-1`` at their starts, heading 0 (pose 0 is
    recorded if asked)."""
    n = t1 - t0
    cols = Columns(
        task=np.arange(t0, t1),
        x=np.empty(n),
        y=np.empty(n),
        heading=np.zeros(n),
        cos=np.empty(n),
        sin=np.empty(n),
        angle=np.empty(n),
        moved=np.ones(n, dtype=np.bool_),
        turned=np.ones(n, dtype=np.bool_),
        hist=np.empty((n, HISTORY, N_READINGS)),
        sum_d=np.zeros(n),
        min_d=np.full(n, np.inf),
        last_d=np.zeros(n),
        collisions=np.zeros(n, dtype=np.int64),
        cell=np.empty(n, dtype=np.int64),
        last_out=np.full(n, np.nan),
        last_left=np.zeros(n),
        last_right=np.zeros(n),
        match=np.zeros((n, MAX_PERIOD + 1), dtype=np.int64),
        ring=np.empty((n, _RING, 5)),
    )
    per_arena = geometry.bins * geometry.bins + 1
    for j in range(n):
        t = cols.task[j]
        a = tasks_arena[t]
        x = geometry.starts[a, 0]
        y = geometry.starts[a, 1]
        cols.x[j] = x
        cols.y[j] = y
        cols.cell[j] = a * per_arena + _bin_of(x, y, geometry.box, a, geometry.bins)
        cols.match[j, 1] = HISTORY - 1  # the history before step 0 repeats the first reading
        cols.ring[j, 0, 0] = x
        cols.ring[j, 0, 1] = y
        cols.ring[j, 0, 2] = 0.0
        if outputs.record:
            outputs.traj[t, 0, 0] = x
            outputs.traj[t, 0, 1] = y
            outputs.traj[t, 0, 2] = 0.0
    return cols


@numba.njit(cache=True, error_model="numpy", inline="always")
def ray_distance(x, y, c, s, r, cell, geometry, slanted, cap):
    """Distance along ray ``r`` from ``(x, y)``, heading ``(c, s) = (cos, sin)``, capped.

    Only the walls the segment index lists within the sensor range of the robot's bin
    ``cell`` (the axis-aligned ones on the side the ray points to), the slanted ones only if
    the batch has any: the same nearest hit as against all of them. The slanted rows come
    first and their hit caps the axis-aligned search, so that no array of theirs is held
    across its loops (see "No reference counts in a step" above).
    """
    dx = c * RAY_COS[r] - s * RAY_SIN[r]
    dy = s * RAY_COS[r] + c * RAY_SIN[r]
    best = cap
    if slanted is not None:
        s0, s1 = slanted.ray_ptr[cell], slanted.ray_ptr[cell + 1]
        best = _cast_slanted(x, y, dx, dy, slanted.ray, s0, s1, best)
    h, h_ptr, v, v_ptr = geometry.ray_h, geometry.ray_h_ptr, geometry.ray_v, geometry.ray_v_ptr
    return _cast_near(x, y, dx, dy, cell * 2, h, h_ptr, v, v_ptr, best)


@numba.njit(cache=True, error_model="numpy", inline="always")
def blocked_at(x, y, cell, geometry, slanted, radius):
    """Whether the disc at ``(x, y)``, in bin ``cell`` of the index, touches a wall: the
    slanted walls near the bin if the batch has any, and the axis-aligned ones (both tested,
    for the reason of :func:`ray_distance`)."""
    near = False
    if slanted is not None:
        s0, s1 = slanted.hit_ptr[cell], slanted.hit_ptr[cell + 1]
        near = _near_slanted(x, y, slanted.hit, s0, s1, radius)
    h0, h1 = geometry.hit_h_ptr[cell], geometry.hit_h_ptr[cell + 1]
    v0, v1 = geometry.hit_v_ptr[cell], geometry.hit_v_ptr[cell + 1]
    return near | _collides(x, y, geometry.hit_h, h0, h1, geometry.hit_v, v0, v1, radius)


@numba.njit(cache=True, error_model="numpy", inline="always")
def _sense(k, j, a, cols, obs, need, geometry, slanted, cap):
    """Writes into ``obs`` the normalized readings of column ``j`` at step ``k`` that the
    program needs (``need``), reusing what cannot have changed since the last step.

    The column's state is read first and written back at once (unchanged values included),
    before the rays: see "No reference counts in a step" above.
    """
    x = cols.x[j]
    y = cols.y[j]
    th = cols.heading[j]
    c = cols.cos[j]
    s = cols.sin[j]
    if cols.turned[j]:
        c = math.cos(th)
        s = math.sin(th)
    tx = geometry.targets[a, 0]
    ty = geometry.targets[a, 1]
    angle = cols.angle[j]
    if need[6] and cols.moved[j]:
        angle = math.atan2(ty - y, tx - x)
    dist = cols.last_d[j]  # the post-move distance of the previous step
    cell = cols.cell[j]
    cols.cos[j] = c
    cols.sin[j] = s
    cols.angle[j] = angle
    half = cap / 2.0
    if need[5]:
        if k == 0:
            ddx = tx - x
            ddy = ty - y
            dist = math.sqrt(ddx * ddx + ddy * ddy)
        obs[5] = min(dist, cap) / half - 1.0
    if need[6]:
        obs[6] = _wrap(angle - th) / math.pi
    for r in range(5):
        if need[r]:
            d = ray_distance(x, y, c, s, r, cell, geometry, slanted, cap)
            obs[r] = d / half - 1.0


@numba.njit(cache=True, error_model="numpy", inline="always")
def _write_inputs(k, j, obs, need, used_rows, hist, reg):
    """Pushes step ``k``'s readings into column ``j``'s history and writes the input rows the
    program reads: ``o(k)``, the trend ``o(k) - o(k-4)`` and the mean of ``o(k-4) .. o(k)``."""
    slot = k % HISTORY
    old = (k + 1) % HISTORY  # holds o(k-4)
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


@numba.njit(cache=True, error_model="numpy", inline="always")
def candidate_position(x, y, c, s, left, right):
    """Where the wheel speeds take the robot at ``(x, y)``, heading ``(c, s) = (cos, sin)``,
    in one step, before the wall test (the turn follows the move)."""
    speed = (left + right) / 2.0
    return x + speed * c, y + speed * s


@numba.njit(cache=True, error_model="numpy", inline="always")
def _aim(j, out, cols, robot):
    """Where column ``j``'s robot tries to go for the tree output ``out``: the wheel speeds
    (reused while the output repeats) and the candidate position, as ``(nx, ny)``."""
    last_out = cols.last_out[j]
    left = cols.last_left[j]
    right = cols.last_right[j]
    if out != last_out:
        left, right = wheel_speeds(out, robot.v_max)
    cols.last_out[j] = out
    cols.last_left[j] = left
    cols.last_right[j] = right
    return candidate_position(cols.x[j], cols.y[j], cols.cos[j], cols.sin[j], left, right)


@numba.njit(cache=True, error_model="numpy", inline="always")
def _settle(k, j, nx, ny, cell, blocked, tx, ty, cols, robot):
    """Moves column ``j`` to the candidate ``(nx, ny)`` in bin ``cell``, or keeps it where it
    is if ``blocked``, turns it, and counts the step's collision and post-move distance to
    the target ``(tx, ty)``; returns that distance.

    A helper of its own, apart from :func:`_aim`, so that no helper holds the column state
    across the loops of the wall test (see "No reference counts in a step" above).
    """
    x = cols.x[j]
    y = cols.y[j]
    th = cols.heading[j]
    left = cols.last_left[j]
    right = cols.last_right[j]
    d = cols.last_d[j]
    if blocked:
        nx = x
        ny = y
        cell = cols.cell[j]
    nth = th + (right - left) / (2.0 * robot.radius)
    moved = not (nx == x and ny == y)
    if moved or k == 0:
        ddx = nx - tx
        ddy = ny - ty
        d = math.sqrt(ddx * ddx + ddy * ddy)
    cols.x[j] = nx
    cols.y[j] = ny
    cols.heading[j] = nth
    cols.moved[j] = moved
    cols.turned[j] = nth != th
    cols.cell[j] = cell
    cols.collisions[j] += 1 if blocked else 0
    cols.sum_d[j] += d
    cols.min_d[j] = d if d < cols.min_d[j] else cols.min_d[j]
    cols.last_d[j] = d
    return d


@numba.njit(cache=True, error_model="numpy", inline="always")
def _repeat_period(j, m, blocked, d, cols):
    """Stores pose ``m`` (just written to column ``j``) in its ring and returns ``q`` if the
    last five poses equal the five ``q`` steps earlier, else 0.

    Cycles are looked for only while the robot stands still (where they occur): a step that
    moves resets every count. One loop over every ``q`` without ``break`` and the ring written
    after it (see "No reference counts in a step" above); the counts past the period found
    are never read again, since the column then stops.
    """
    nx = cols.x[j]
    ny = cols.y[j]
    nth = cols.heading[j]
    still = not cols.moved[j]
    ring = cols.ring
    match = cols.match
    period = 0
    for q in range(MAX_PERIOD + 1):
        pq = (m - q) % _RING  # pose m - q
        same = still & (q >= 1) & (q <= m)
        same = same & (ring[j, pq, 0] == nx) & (ring[j, pq, 1] == ny) & (ring[j, pq, 2] == nth)
        count = match[j, q] + 1 if same else 0
        match[j, q] = count
        period = q if (period == 0) & (count >= HISTORY) else period
    slot = m % _RING
    ring[j, slot, 0] = nx
    ring[j, slot, 1] = ny
    ring[j, slot, 2] = nth
    ring[j, slot, 3] = d
    ring[j, slot, 4] = 1.0 if blocked else 0.0
    return period


@numba.njit(cache=True, error_model="numpy")
def _fill_in(cols, j, q, m0, steps, outputs, record_inputs):
    """Steps ``m0 .. steps-1`` of column ``j`` repeat the steps ``q`` earlier: adds their
    distances to the running sum one by one in step order (so the mean is the same float),
    counts their collisions and records their poses and inputs."""
    ring = cols.ring[j]
    t = cols.task[j]
    traj = outputs.traj
    for m in range(m0, steps):
        r = (m + 1) % _RING
        src = (m + 1 - q) % _RING
        for f in range(5):
            ring[r, f] = ring[src, f]
        cols.sum_d[j] += ring[r, 3]
        if ring[r, 4] != 0.0:
            cols.collisions[j] += 1
        if outputs.record:
            traj[t, m + 1, 0] = ring[r, 0]
            traj[t, m + 1, 1] = ring[r, 1]
            traj[t, m + 1, 2] = ring[r, 2]
            if record_inputs:
                for i in range(POSE_WIDTH, traj.shape[2]):
                    traj[t, m, i] = traj[t, m - q, i]


@numba.njit(cache=True, error_model="numpy", inline="always")
def _finish(outputs, t, simulated, x, y, final_d, mean_d, min_d, collisions):
    """Writes task ``t``'s record."""
    outputs.final_d[t] = final_d
    outputs.mean_d[t] = mean_d
    outputs.min_d[t] = min_d
    outputs.collisions[t] = collisions
    outputs.position[t, 0] = x
    outputs.position[t, 1] = y
    outputs.simulated[t] = simulated


@numba.njit(cache=True, error_model="numpy")
def _move_column(src, dst, reg, cols):
    """Moves column ``src`` into ``dst`` (whose arena has finished)."""
    reg[:, dst] = reg[:, src]
    for arr in (
        cols.x,
        cols.y,
        cols.heading,
        cols.cos,
        cols.sin,
        cols.angle,
        cols.sum_d,
        cols.min_d,
        cols.last_d,
        cols.last_out,
        cols.last_left,
        cols.last_right,
    ):
        arr[dst] = arr[src]
    cols.task[dst] = cols.task[src]
    cols.moved[dst] = cols.moved[src]
    cols.turned[dst] = cols.turned[src]
    cols.collisions[dst] = cols.collisions[src]
    cols.cell[dst] = cols.cell[src]
    cols.hist[dst] = cols.hist[src]
    cols.match[dst] = cols.match[src]
    cols.ring[dst] = cols.ring[src]


@numba.njit(cache=True, error_model="numpy")
def _simulate_program(programs, p, tasks_arena, t0, t1, geometry, slanted, robot, outputs):
    """Simulates program ``p`` on tasks ``t0 .. t1-1``, all arenas together, step by step:
    sense the readings the program reads, run its register code once for all columns, move."""
    code = programs.code
    c0 = programs.code_ptr[p]
    c1 = programs.code_ptr[p + 1]
    out_row = programs.out_rows[p]
    traj = outputs.traj
    record_inputs = outputs.record and traj.shape[2] >= POSE_WIDTH + N_INPUTS
    used_rows, need = _used_inputs(code, c0, c1, out_row, record_inputs)
    reg = register_file(programs, p, t1 - t0)
    cols = _start_columns(tasks_arena, t0, t1, geometry, outputs)
    obs = np.empty(N_READINGS)
    per_arena = geometry.bins * geometry.bins + 1
    steps = robot.steps
    n_act = t1 - t0
    for k in range(steps):
        if n_act == 0:
            break
        for j in range(n_act):
            t = cols.task[j]
            _sense(k, j, tasks_arena[t], cols, obs, need, geometry, slanted, robot.cap)
            _write_inputs(k, j, obs, need, used_rows, cols.hist, reg)
            if record_inputs:
                for i in range(N_INPUTS):
                    traj[t, k, POSE_WIDTH + i] = reg[i, j]
        if n_act == 1:
            run_code_scalar(code, c0, c1, reg, 0)
        else:
            run_code(code, c0, c1, reg, n_act)
        # Move every active column; one whose episode now repeats exactly gets the rest of
        # its steps filled in and its record written, and leaves the active columns.
        m = k + 1
        j = 0
        while j < n_act:
            t = cols.task[j]
            a = tasks_arena[t]
            nx, ny = _aim(j, reg[out_row, j], cols, robot)
            cell = a * per_arena + _bin_of(nx, ny, geometry.box, a, geometry.bins)
            blocked = blocked_at(nx, ny, cell, geometry, slanted, robot.radius)
            tx = geometry.targets[a, 0]
            ty = geometry.targets[a, 1]
            d = _settle(k, j, nx, ny, cell, blocked, tx, ty, cols, robot)
            if outputs.record:
                traj[t, m, 0] = cols.x[j]
                traj[t, m, 1] = cols.y[j]
                traj[t, m, 2] = cols.heading[j]
            period = _repeat_period(j, m, blocked, d, cols)
            if period > 0 and m < steps:
                _fill_in(cols, j, period, m, steps, outputs, record_inputs)
                r = steps % _RING
                ring = cols.ring
                mean_d = cols.sum_d[j] / steps
                _finish(
                    outputs,
                    t,
                    m,
                    ring[j, r, 0],
                    ring[j, r, 1],
                    ring[j, r, 3],
                    mean_d,
                    cols.min_d[j],
                    cols.collisions[j],
                )
                n_act -= 1
                if j != n_act:
                    _move_column(n_act, j, reg, cols)
                continue
            j += 1
    for j in range(n_act):
        mean_d = cols.sum_d[j] / steps
        _finish(
            outputs,
            cols.task[j],
            steps,
            cols.x[j],
            cols.y[j],
            cols.last_d[j],
            mean_d,
            cols.min_d[j],
            cols.collisions[j],
        )


@numba.njit(cache=True, error_model="numpy", parallel=True)
def _simulate_batch(n_workers, programs, task_ptr, tasks_arena, geometry, slanted, robot, outputs):
    """Simulates every program on its tasks, ``n_workers`` threads claiming the programs.

    Args:
        n_workers: Workers (one per thread); each claims the next program until none is left.
        programs: The compiled :class:`~currigen.domains.navigation.sim._batch_args.Programs`.
        task_ptr: ``(P+1,)``; program p runs on tasks ``task_ptr[p]:task_ptr[p+1]``.
        tasks_arena: ``(T,)`` arena index of each task.
        geometry: The arenas' :class:`~currigen.domains.navigation.sim._batch_args.Geometry`.
        slanted: Their :class:`~currigen.domains.navigation.sim._batch_args.Slanted` walls, or
            None when all walls are axis-aligned (the slanted tests are then compiled out).
        robot: :class:`~currigen.domains.navigation.sim._batch_args.Robot`.
        outputs: :class:`~currigen.domains.navigation.sim._batch_args.Outputs`, written.
    """
    n_prog = programs.code_ptr.shape[0] - 1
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
            if t1 > t0:
                _simulate_program(
                    programs, p, tasks_arena, t0, t1, geometry, slanted, robot, outputs
                )


def simulate_batch(programs, task_ptr, tasks_arena, geometry, slanted, robot, outputs) -> None:
    """:func:`_simulate_batch` with one worker per numba thread (same arguments, without
    ``n_workers``). Results do not depend on the number of threads."""
    _simulate_batch(
        numba.get_num_threads(),
        programs,
        task_ptr,
        tasks_arena,
        geometry,
        slanted,
        robot,
        outputs,
    )
