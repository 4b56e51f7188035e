"""Where a robot-step's time goes: the tree, the rays, the collision test, and the rest.

Why replay: the three parts cannot be switched off inside the kernel without changing the
trajectories (and so the work). Instead the kernel first runs normally and records every pose
and input; then each part alone is timed on that recording, with the kernel's own functions:

- **tree**: the register code on the recorded inputs, all arenas of a program together;
- **rays**: the observation of the recorded poses (sine and cosine of the heading, the rays the
  program reads, the target angle);
- **collision**: the wall test at every candidate position the recorded run tried.

"rest" is what the full kernel takes beyond the three (history, inputs, motion, bookkeeping).
Times are CPU seconds of one thread, the minimum over repeats (the least disturbed run on a
shared machine), per *simulated* robot-step; steps that the kernel filled in after an exact
repeat cost next to nothing and count only in the throughput (robot-steps per second).
"""

from __future__ import annotations

import math
import time
from collections.abc import Sequence

import numba
import numpy as np

from currigen.domains.navigation.sim import SimConfig, pack_arenas
from currigen.domains.navigation.sim._compile import compile_program, pack_programs, prepare_program
from currigen.domains.navigation.sim._episodes import _used_inputs, simulate_batch
from currigen.domains.navigation.sim._geometry_pack import index_segments
from currigen.domains.navigation.sim._interpreter import run_code, run_code_scalar
from currigen.domains.navigation.sim._kernels import (
    RAY_COS,
    RAY_SIN,
    _bin_of,
    _cast_near,
    _collides,
    _wrap,
    wheel_speeds,
)


@numba.njit(cache=True, error_model="numpy")  # as the kernel (sim._episodes)
def _replay_tree(code, code_ptr, consts, const_ptr, out_rows, n_rows, n_memo, task_ptr,
                 traj, steps, outs):  # fmt: skip
    for p in range(code_ptr.shape[0] - 1):
        t0, t1 = task_ptr[p], task_ptr[p + 1]
        n = t1 - t0
        reg = np.empty((n_rows[p], n))
        k0, k1 = const_ptr[p], const_ptr[p + 1]
        for k in range(k0, k1):
            reg[21 + k - k0, :] = consts[k]
        m0 = 21 + k1 - k0
        reg[m0 : m0 + 2 * n_memo[p], :] = np.nan
        for s in range(steps):
            for j in range(n):
                for i in range(21):
                    reg[i, j] = traj[t0 + j, s, 3 + i]
            if n == 1:
                run_code_scalar(code, code_ptr[p], code_ptr[p + 1], reg, 0)
            else:
                run_code(code, code_ptr[p], code_ptr[p + 1], reg, n)
            for j in range(n):
                outs[t0 + j, s] = reg[out_rows[p], j]


@numba.njit(cache=True, error_model="numpy")  # as the kernel (sim._episodes)
def _replay_rays(traj, steps, need, tasks_arena, bins, box, ray_h, ray_h_ptr, ray_v, ray_v_ptr,
                 targets, cap):  # fmt: skip
    acc = 0.0
    half = cap / 2.0
    per_arena = bins * bins + 1
    for t in range(traj.shape[0]):
        a = tasks_arena[t]
        for k in range(steps):
            x, y, th = traj[t, k, 0], traj[t, k, 1], traj[t, k, 2]
            c = math.cos(th)
            s = math.sin(th)
            side0 = (a * per_arena + _bin_of(x, y, box, a, bins)) * 2
            for r in range(5):
                if need[t, r]:
                    dx = c * RAY_COS[r] - s * RAY_SIN[r]
                    dy = s * RAY_COS[r] + c * RAY_SIN[r]
                    d = _cast_near(x, y, dx, dy, side0, ray_h, ray_h_ptr, ray_v, ray_v_ptr, cap)
                    acc += d / half - 1.0
            if need[t, 6]:
                acc += _wrap(math.atan2(targets[a, 1] - y, targets[a, 0] - x) - th) / math.pi
    return acc


@numba.njit(cache=True, error_model="numpy")  # as the kernel (sim._episodes)
def _candidates(traj, steps, outs, v_max):
    cand = np.empty((traj.shape[0], steps, 2))
    for t in range(traj.shape[0]):
        for k in range(steps):
            left, right = wheel_speeds(outs[t, k], v_max)
            s = (left + right) / 2.0
            cand[t, k, 0] = traj[t, k, 0] + s * math.cos(traj[t, k, 2])
            cand[t, k, 1] = traj[t, k, 1] + s * math.sin(traj[t, k, 2])
    return cand


@numba.njit(cache=True, error_model="numpy")  # as the kernel (sim._episodes)
def _replay_collisions(cand, tasks_arena, bins, box, hit_h, hit_h_ptr, hit_v, hit_v_ptr, radius):
    hits = 0
    per_arena = bins * bins + 1
    for t in range(cand.shape[0]):
        a = tasks_arena[t]
        for k in range(cand.shape[1]):
            x, y = cand[t, k, 0], cand[t, k, 1]
            i = a * per_arena + _bin_of(x, y, box, a, bins)
            hits += _collides(x, y, hit_h, hit_h_ptr[i], hit_h_ptr[i + 1], hit_v, hit_v_ptr[i],
                              hit_v_ptr[i + 1], radius)  # fmt: skip
    return hits


def _min_cpu(fn, repeats: int) -> float:
    best = math.inf
    for _ in range(repeats):
        t0 = time.process_time()
        fn()
        best = min(best, time.process_time() - t0)
    return best


def step_split(trees: Sequence, arenas: Sequence, *, repeats: int = 5,
               config: SimConfig = SimConfig()) -> dict:  # fmt: skip
    """Nanoseconds per simulated robot-step (one thread) of every part, and the throughput.

    Args:
        trees: Trees to simulate, each on every arena.
        arenas: The bag.
        repeats: Timings per part; the minimum is kept.

    Returns:
        ``{"steps", "steps_filled_in", "steps_per_s", "ns_per_step": {"full", "tree", "rays",
        "collision", "rest"}}``.
    """
    n_p, n_a = len(trees), len(arenas)
    steps = config.steps
    compiled = [compile_program(*prepare_program(t.ops, t.vals)) for t in trees]
    programs = pack_programs(compiled)
    pack = pack_arenas(arenas)
    task_ptr = np.arange(n_p + 1, dtype=np.int64) * n_a
    tasks_arena = np.tile(np.arange(n_a, dtype=np.int64), n_p)
    n_t = n_p * n_a
    index = index_segments(pack, ray_reach=config.sensor_range, disc_reach=config.radius)
    geometry = (*index.kernel_arrays(), pack.starts, pack.targets,
                steps, config.radius, config.v_max, config.sensor_range)  # fmt: skip

    def run(record: bool) -> tuple[np.ndarray, np.ndarray]:
        outs = [np.empty(n_t), np.empty(n_t), np.empty(n_t), np.empty(n_t, np.int64),
                np.empty((n_t, 2)), np.empty(n_t, np.int64)]  # fmt: skip
        traj = np.empty((n_t if record else 0, steps + 1, 24 if record else 3))
        simulate_batch(*programs, task_ptr, tasks_arena, *geometry, *outs, record, traj)
        return outs[5], traj

    previous = numba.get_num_threads()
    numba.set_num_threads(1)
    try:
        simulated, traj = run(True)
        need = np.zeros((n_t, 7), dtype=np.bool_)
        for p, (code, _, out_row, _, _) in enumerate(compiled):
            need[p * n_a : (p + 1) * n_a] = _used_inputs(code, 0, len(code), out_row, False)[1]
        outs = np.empty((n_t, steps))
        tree_args = (*programs, task_ptr, traj, steps, outs)
        _replay_tree(*tree_args)
        cand = _candidates(traj, steps, outs, config.v_max)
        ray_geo = (tasks_arena, index.bins, index.box, index.ray_h, index.ray_h_ptr,
                   index.ray_v, index.ray_v_ptr)  # fmt: skip
        hit_geo = (tasks_arena, index.bins, index.box, index.hit_h, index.hit_h_ptr,
                   index.hit_v, index.hit_v_ptr)  # fmt: skip
        full = _min_cpu(lambda: run(False), repeats)
        tree = _min_cpu(lambda: _replay_tree(*tree_args), repeats)
        rays = _min_cpu(lambda: _replay_rays(traj, steps, need, *ray_geo, pack.targets,
                                             config.sensor_range), repeats)  # fmt: skip
        coll = _min_cpu(lambda: _replay_collisions(cand, *hit_geo, config.radius), repeats)
    finally:
        numba.set_num_threads(previous)
    n_sim = int(simulated.sum())
    n_all = n_t * steps
    per = 1e9 / n_sim
    return {
        "steps": n_all,
        "steps_filled_in": n_all - n_sim,
        "steps_per_s": n_all / full,
        "ns_per_step": {
            "full": full * per,
            # The replays run every step; the kernel only the simulated ones.
            "tree": tree / n_all * 1e9,
            "rays": rays / n_all * 1e9,
            "collision": coll / n_all * 1e9,
            "rest": full * per - (tree + rays + coll) / n_all * 1e9,
        },
    }
