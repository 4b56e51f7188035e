"""One episode through the batch kernel, with the reference's signature (for tests and tools)."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np

from currigen.domains.navigation.sim._compile import compile_program, pack_programs, prepare_program
from currigen.domains.navigation.sim._config import SimConfig
from currigen.domains.navigation.sim._episodes import simulate_batch
from currigen.domains.navigation.sim._geometry_pack import index_segments, pack_arenas
from currigen.domains.navigation.sim._interpreter import run_code


def kernel_episode(
    ops,
    vals,
    segments,
    start,
    target,
    *,
    steps=600,
    record_inputs=False,
    radius=0.02,
    v_max=0.01,
    sensor_range=0.5,
) -> SimpleNamespace:
    """Runs one program on one layout with the numba kernel, as the evaluator does.

    The program is simplified and range-folded first (``prepare_program``), like every
    program the evaluator simulates.

    Returns an object with the attributes of ``ReferenceEpisode``; ``inputs`` is the
    ``(steps, 21)`` array of controller inputs when ``record_inputs``, and
    ``steps_simulated`` the steps simulated before an exact repeat filled in the rest.
    """
    pack = pack_arenas([SimpleNamespace(segments=segments, start=start, target=target)])
    index = index_segments(pack, ray_reach=sensor_range, disc_reach=radius)
    final, mean, mn = np.empty(1), np.empty(1), np.empty(1)
    coll, pos, simulated = np.empty(1, np.int64), np.empty((1, 2)), np.empty(1, np.int64)
    traj = np.zeros((1, steps + 1, 24 if record_inputs else 3))
    compiled = compile_program(*prepare_program(ops, vals))
    simulate_batch(
        *pack_programs([compiled]), np.array([0, 1]), np.array([0]),
        *index.kernel_arrays(), pack.starts, pack.targets,
        steps, radius, v_max, sensor_range, final, mean, mn, coll, pos, simulated, True, traj,
    )  # fmt: skip
    poses = traj[0, :, :3].copy()
    distances = np.hypot(poses[1:, 0] - target[0], poses[1:, 1] - target[1])
    cfg = SimConfig()
    return SimpleNamespace(
        poses=poses,
        distances=distances,
        final_distance=float(final[0]),
        mean_distance=float(mean[0]),
        min_distance=float(mn[0]),
        collisions=int(coll[0]),
        reached=bool(cfg.reached(final[0])),
        fitness=cfg.fitness(float(final[0]), float(mean[0])),
        inputs=traj[0, :steps, 3:].copy() if record_inputs else None,
        steps_simulated=int(simulated[0]),
    )


def kernel_tree_value(ops, vals, inputs) -> float:
    """Evaluates a prefix program on one ``(21,)`` input row with the kernel's interpreter."""
    code, consts, out_row, n_rows, n_memo = compile_program(
        np.asarray(ops, np.int8), np.asarray(vals, np.float64)
    )
    reg = np.zeros((n_rows, 1))
    reg[: len(inputs), 0] = inputs
    reg[len(inputs) : len(inputs) + len(consts), 0] = consts
    memo0 = len(inputs) + len(consts)
    reg[memo0 : memo0 + 2 * n_memo, 0] = np.nan
    run_code(code, 0, len(code), reg, 1)
    return float(reg[out_row, 0])
