"""The argument groups of the batch kernel (:mod:`currigen.domains.navigation.sim._episodes`).

Why named tuples: the kernel reads some thirty arrays and numbers. numba compiles a named
tuple into a plain struct of its fields, so a field read costs what a separate argument costs,
while the kernel's signatures shrink to a handful of groups that say what each array is for.
The caller builds them once per batch: :func:`~currigen.domains.navigation.sim._compile.
pack_programs` returns the :class:`Programs`, the methods ``geometry`` and ``slanted`` of
:class:`~currigen.domains.navigation.sim._geometry_pack.SegmentIndex` the :class:`Geometry` and
the :class:`Slanted` walls (or None).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from currigen.gp._opcodes import N_INPUTS

#: Columns of a recorded trajectory row: the pose (x, y, heading), then the inputs if asked.
POSE_WIDTH = 3


class Programs(NamedTuple):
    """The compiled programs of a batch, one after the other (see ``_compile``).

    Program ``p`` is ``code[code_ptr[p]:code_ptr[p+1]]``, ``(m, 5)`` register instructions,
    with constants ``consts[const_ptr[p]:const_ptr[p+1]]``, ``n_memo[p]`` memo pairs, result
    row ``out_rows[p]`` and a register file of ``n_rows[p]`` rows.
    """

    code: np.ndarray
    code_ptr: np.ndarray
    consts: np.ndarray
    const_ptr: np.ndarray
    out_rows: np.ndarray
    n_rows: np.ndarray
    n_memo: np.ndarray


class Geometry(NamedTuple):
    """The axis-aligned walls of the batch's arenas, indexed by bin, and where robots go.

    ``bins`` .. ``hit_v_ptr`` are those of
    :class:`~currigen.domains.navigation.sim._geometry_pack.SegmentIndex` (built for the
    sensor range and the radius of the :class:`Robot`); ``starts`` and ``targets`` are ``(A, 2)``
    positions in metres.
    """

    bins: int
    box: np.ndarray
    ray_h: np.ndarray
    ray_h_ptr: np.ndarray
    ray_v: np.ndarray
    ray_v_ptr: np.ndarray
    hit_h: np.ndarray
    hit_h_ptr: np.ndarray
    hit_v: np.ndarray
    hit_v_ptr: np.ndarray
    starts: np.ndarray
    targets: np.ndarray


class Slanted(NamedTuple):
    """Walls at any other angle, ``(x1, y1, x2, y2)`` rows listed per bin of the segment index
    like its axis-aligned rows: bin ``i = a * (bins * bins + 1) + b`` casts rays against
    ``ray[ray_ptr[i]:ray_ptr[i+1]]`` and tests the disc against ``hit[hit_ptr[i]:
    hit_ptr[i+1]]``. The kernel gets None instead when no arena of the batch has one, and
    numba then compiles the slanted tests out."""

    ray: np.ndarray
    ray_ptr: np.ndarray
    hit: np.ndarray
    hit_ptr: np.ndarray


class Robot(NamedTuple):
    """Episode length (steps), radius (m), top wheel speed (m/step) and sensor range (m)."""

    steps: int
    radius: float
    v_max: float
    cap: float


class Outputs(NamedTuple):
    """Where the kernel writes each task's record, all ``(T,)`` but ``position``.

    Attributes:
        final_d, mean_d, min_d: Final, mean and least post-move distance to the target (m).
        collisions: Blocked steps.
        position: ``(T, 2)`` final position.
        simulated: Steps simulated before an exact repeat filled in the rest.
        record: Whether to fill ``traj``.
        traj: ``(T, steps+1, 3)`` poses, or ``(T, steps+1, 24)`` to also get the inputs of
            each step in columns 3..23 (the last row's inputs are left untouched); a
            ``(0, steps+1, 3)`` array when ``record`` is False.
    """

    final_d: np.ndarray
    mean_d: np.ndarray
    min_d: np.ndarray
    collisions: np.ndarray
    position: np.ndarray
    simulated: np.ndarray
    record: bool
    traj: np.ndarray


def new_outputs(n_tasks: int, steps: int, *, record: bool = False, inputs: bool = False):
    """Empty :class:`Outputs` for ``n_tasks`` tasks (``inputs``: record the inputs too)."""
    width = POSE_WIDTH + N_INPUTS if inputs else POSE_WIDTH
    return Outputs(
        final_d=np.empty(n_tasks),
        mean_d=np.empty(n_tasks),
        min_d=np.empty(n_tasks),
        collisions=np.empty(n_tasks, dtype=np.int64),
        position=np.empty((n_tasks, 2)),
        simulated=np.empty(n_tasks, dtype=np.int64),
        record=record,
        traj=np.zeros((n_tasks if record else 0, steps + 1, width)),
    )
