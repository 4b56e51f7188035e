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
from currigen.domains.navigation.sim._batch_args import POSE_WIDTH, Robot, new_outputs
from currigen.domains.navigation.sim._compile import compile_program, pack_programs, prepare_program
from currigen.domains.navigation.sim._episodes import (
    _used_inputs,
    blocked_at,
    candidate_position,
    ray_distance,
    register_file,
    simulate_batch,
)
from currigen.domains.navigation.sim._geometry_pack import index_segments
from currigen.domains.navigation.sim._interpreter import run_code, run_code_scalar
from currigen.domains.navigation.sim._kernels import N_READINGS, _bin_of, _wrap, wheel_speeds
from currigen.gp._opcodes import N_INPUTS

# The replays are compiled as the kernel is (sim._episodes), with the NumPy error model, and
# call the kernel's own helpers, so each part costs here what it costs there.


@numba.njit(cache=True, error_model="numpy")
def _replay_tree(programs, task_ptr, traj, steps, outs):
    """The register code of every program on its recorded inputs, all its arenas together."""
    code = programs.code
    for p in range(programs.code_ptr.shape[0] - 1):
        t0, t1 = task_ptr[p], task_ptr[p + 1]
        c0, c1 = programs.code_ptr[p], programs.code_ptr[p + 1]
        n = t1 - t0
        reg = register_file(programs, p, n)
        for s in range(steps):
            for j in range(n):
                for i in range(N_INPUTS):
                    reg[i, j] = traj[t0 + j, s, POSE_WIDTH + i]
            if n == 1:
                run_code_scalar(code, c0, c1, reg, 0)
            else:
                run_code(code, c0, c1, reg, n)
            for j in range(n):
                outs[t0 + j, s] = reg[programs.out_rows[p], j]


@numba.njit(cache=True, error_model="numpy")
def _replay_rays(traj, steps, need, tasks_arena, geometry, slanted, cap):
    """The rays each program reads and the target angle, at every recorded pose."""
    acc = 0.0
    half = cap / 2.0
    bins = geometry.bins
    per_arena = bins * bins + 1
    for t in range(traj.shape[0]):
        a = tasks_arena[t]
        for k in range(steps):
            x, y, th = traj[t, k, 0], traj[t, k, 1], traj[t, k, 2]
            c = math.cos(th)
            s = math.sin(th)
            cell = a * per_arena + _bin_of(x, y, geometry.box, a, bins)
            for r in range(5):
                if need[t, r]:
                    d = ray_distance(x, y, c, s, r, cell, geometry, slanted, cap)
                    acc += d / half - 1.0
            if need[t, 6]:
                tx, ty = geometry.targets[a, 0], geometry.targets[a, 1]
                acc += _wrap(math.atan2(ty - y, tx - x) - th) / math.pi
    return acc


@numba.njit(cache=True, error_model="numpy")
def _candidates(traj, steps, outs, v_max):
    """The position each recorded step tried to move to."""
    cand = np.empty((traj.shape[0], steps, 2))
    for t in range(traj.shape[0]):
        for k in range(steps):
            left, right = wheel_speeds(outs[t, k], v_max)
            th = traj[t, k, 2]
            x, y = candidate_position(
                traj[t, k, 0], traj[t, k, 1], math.cos(th), math.sin(th), left, right
            )
            cand[t, k, 0] = x
            cand[t, k, 1] = y
    return cand


@numba.njit(cache=True, error_model="numpy")
def _replay_collisions(cand, tasks_arena, geometry, slanted, radius):
    """The wall test at every candidate position."""
    hits = 0
    bins = geometry.bins
    per_arena = bins * bins + 1
    for t in range(cand.shape[0]):
        a = tasks_arena[t]
        for k in range(cand.shape[1]):
            x, y = cand[t, k, 0], cand[t, k, 1]
            cell = a * per_arena + _bin_of(x, y, geometry.box, a, bins)
            hits += blocked_at(x, y, cell, geometry, slanted, radius)
    return hits


def _min_cpu(fn, repeats: int) -> float:
    best = math.inf
    for _ in range(repeats):
        t0 = time.process_time()
        fn()
        best = min(best, time.process_time() - t0)
    return best


def step_split(
    trees: Sequence, arenas: Sequence, *, repeats: int = 5, config: SimConfig = SimConfig()
) -> dict:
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
    geometry = index.geometry(pack)
    slanted = index.slanted()
    robot = Robot(steps, config.radius, config.v_max, config.sensor_range)

    def run(record: bool):
        outputs = new_outputs(n_t, steps, record=record, inputs=record)
        simulate_batch(programs, task_ptr, tasks_arena, geometry, slanted, robot, outputs)
        return outputs.simulated, outputs.traj

    previous = numba.get_num_threads()
    numba.set_num_threads(1)
    try:
        simulated, traj = run(True)
        need = np.zeros((n_t, N_READINGS), dtype=np.bool_)
        for p, (code, _, out_row, _, _) in enumerate(compiled):
            need[p * n_a : (p + 1) * n_a] = _used_inputs(code, 0, len(code), out_row, False)[1]
        outs = np.empty((n_t, steps))
        _replay_tree(programs, task_ptr, traj, steps, outs)
        cand = _candidates(traj, steps, outs, config.v_max)
        cap, radius = config.sensor_range, config.radius
        full = _min_cpu(lambda: run(False), repeats)
        tree = _min_cpu(lambda: _replay_tree(programs, task_ptr, traj, steps, outs), repeats)
        rays = _min_cpu(
            lambda: _replay_rays(traj, steps, need, tasks_arena, geometry, slanted, cap), repeats
        )
        coll = _min_cpu(
            lambda: _replay_collisions(cand, tasks_arena, geometry, slanted, radius), repeats
        )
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
