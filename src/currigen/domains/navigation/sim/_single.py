"""One episode through the batch kernel, with the reference's signature (for tests and tools)."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np

from currigen.domains.navigation.sim._batch_args import POSE_WIDTH, Robot, new_outputs
from currigen.domains.navigation.sim._compile import compile_program, pack_programs, prepare_program
from currigen.domains.navigation.sim._config import SimConfig
from currigen.domains.navigation.sim._episodes import register_file, simulate_batch
from currigen.domains.navigation.sim._geometry_pack import index_segments, pack_arenas
from currigen.domains.navigation.sim._interpreter import run_code
from currigen.gp._opcodes import N_INPUTS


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
    out = new_outputs(1, steps, record=True, inputs=record_inputs)
    compiled = compile_program(*prepare_program(ops, vals))
    robot = Robot(steps, radius, v_max, sensor_range)
    tasks = (np.array([0, 1]), np.array([0]))
    walls = (index.geometry(pack), index.slanted())
    simulate_batch(pack_programs([compiled]), *tasks, *walls, robot, out)
    traj = out.traj
    poses = traj[0, :, :3].copy()
    distances = np.hypot(poses[1:, 0] - target[0], poses[1:, 1] - target[1])
    cfg = SimConfig()
    return SimpleNamespace(
        poses=poses,
        distances=distances,
        final_distance=float(out.final_d[0]),
        mean_distance=float(out.mean_d[0]),
        min_distance=float(out.min_d[0]),
        collisions=int(out.collisions[0]),
        reached=bool(cfg.reached(out.final_d[0])),
        fitness=cfg.fitness(float(out.final_d[0]), float(out.mean_d[0])),
        inputs=traj[0, :steps, POSE_WIDTH:].copy() if record_inputs else None,
        steps_simulated=int(out.simulated[0]),
    )


def kernel_tree_value(ops, vals, inputs) -> float:
    """Evaluates a prefix program on one ``(21,)`` input row with the kernel's interpreter."""
    programs = pack_programs(
        [compile_program(np.asarray(ops, np.int8), np.asarray(vals, np.float64))]
    )
    reg = register_file(programs, 0, 1)
    reg[:N_INPUTS, 0] = inputs
    run_code(programs.code, 0, len(programs.code), reg, 1)
    return float(reg[programs.out_rows[0], 0])
