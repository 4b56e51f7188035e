"""The ``jgea`` profile's simulator: episodes as the authors' Java code runs them (design §8).

:func:`simulate_jgea` is the entry point; the ``jgea`` profile's evaluator, the CLI and the
tests call it. It takes programs (:class:`currigen.gp.Tree` or anything with prefix ``ops`` and
``vals``) and arenas in JGEA's coordinates (:class:`JgeaArena`), and returns per-episode
statistics (:class:`JgeaEpisodes`) that match the authors' simulator: the fitness, the final
and mean distance, the normalized final offsets and the blocked steps. The semantics are in
:mod:`currigen.domains.navigation.sim._jgea_episodes`; ``tests/data/oracle/`` holds what the
authors' code computed, and the oracle tests compare against it.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

from currigen.domains.navigation.sim._jgea_episodes import (
    DX,
    DY,
    EXTENT_X,
    EXTENT_Y,
    FINAL_D,
    FINAL_HEADING,
    FINAL_X,
    FINAL_Y,
    FITNESS,
    HEADING,
    MEAN_D,
    N_COLLISIONS,
    N_OBS,
    N_RESULTS,
    POSE_COLUMNS,
    START_X,
    START_Y,
    STEPS,
    TARGET_X,
    TARGET_Y,
    TRACE_COLUMNS,
    simulate_tasks,
)
from currigen.domains.navigation.sim._jgea_geometry import segment_table
from currigen.domains.navigation.sim._jgea_tree import VARIANTS
from currigen.gp import Tree
from currigen.gp._opcodes import N_INPUTS

__all__ = ["OPERATORS", "STEPS", "JgeaArena", "JgeaEpisodes", "simulate_jgea"]

#: Operator variants: ``jan11`` (the authors' jar of 2026-01-11) and ``jan29``.
OPERATORS = VARIANTS


class Program(Protocol):
    ops: np.ndarray
    vals: np.ndarray


@dataclass(frozen=True)
class JgeaArena:
    """An arena in JGEA's coordinates: metres, x to the right, **y downward**.

    Attributes:
        segments: ``(n, 4)`` walls ``x1, y1, x2, y2`` (n may be 0). The frame is not among
            them: the kernel adds the four sides of ``extent`` first, as JGEA's
            ``Arena.segments()`` does. Keep each wall's end points in JGEA's order: the order
            changes results in the last bit.
        start: the robot's start ``(x, y)``.
        heading: the start heading in radians (0 = +x; +π/2 points down, to +y).
        target: ``(x, y)``.
        extent: ``(width, height)``; the frame spans ``[0, width] x [0, height]``.
    """

    segments: np.ndarray
    start: tuple[float, float]
    heading: float
    target: tuple[float, float]
    extent: tuple[float, float]

    def __post_init__(self) -> None:
        seg = np.array(self.segments, dtype=np.float64).reshape(-1, 4)
        if not np.isfinite(seg).all():
            raise ValueError("JgeaArena.segments must be finite numbers (x1, y1, x2, y2)")
        numbers = (*self.start, self.heading, *self.target, *self.extent)
        if len(self.start) != 2 or len(self.target) != 2 or len(self.extent) != 2:
            raise ValueError("JgeaArena.start, .target and .extent are (x, y) pairs")
        if not all(np.isfinite(numbers)):
            raise ValueError("JgeaArena.start, .heading, .target and .extent must be finite")
        if not (self.extent[0] > 0 and self.extent[1] > 0):
            raise ValueError(f"JgeaArena.extent must be positive, got {tuple(self.extent)}")
        seg.flags.writeable = False
        object.__setattr__(self, "segments", seg)

    @classmethod
    def from_geometry(cls, geometry) -> JgeaArena:
        """The arena of an ``ArenaGeometry`` in the jgea frame (``arena.jgea_geometry()``).

        Its first four segments are the frame in ``Arena.boundaries()`` order; they are left
        out, since the kernel adds the frame itself.

        Raises:
            ValueError: the geometry is in the paper frame (y upward).
        """
        if not getattr(geometry, "y_down", False):
            raise ValueError(
                "JgeaArena needs the jgea frame (y downward): pass arena.jgea_geometry(), "
                "not arena.paper_geometry()"
            )
        arena = cls(
            segments=np.asarray(geometry.segments, dtype=np.float64),
            start=tuple(float(v) for v in geometry.start),
            heading=float(geometry.heading),
            target=tuple(float(v) for v in geometry.target),
            extent=tuple(float(v) for v in geometry.extent),
        )
        frame = arena.frame_and_walls()[:4]
        walls = arena.segments
        if walls.shape[0] >= 4 and np.array_equal(walls[:4], frame):
            walls = walls[4:]
        return cls(walls, arena.start, arena.heading, arena.target, arena.extent)

    def frame_and_walls(self) -> np.ndarray:
        """``(4 + n, 4)``: ``Arena.boundaries()`` in JGEA's order and direction, then the
        walls."""
        w, h = float(self.extent[0]), float(self.extent[1])
        frame = np.array([[0, 0, w, 0], [0, 0, 0, h], [w, h, w, 0], [w, h, 0, h]], np.float64)
        return np.concatenate([frame, self.segments])

    def row(self) -> np.ndarray:
        """The kernel's arena row (START_X .. EXTENT_Y)."""
        out = np.empty(7)
        out[START_X], out[START_Y] = self.start
        out[HEADING] = self.heading
        out[TARGET_X], out[TARGET_Y] = self.target
        out[EXTENT_X], out[EXTENT_Y] = self.extent
        return out


@dataclass(frozen=True)
class JgeaEpisodes:
    """Results of :func:`simulate_jgea`; every array has shape ``(P, A)`` (programs x arenas)
    unless noted.

    Attributes:
        fitness: ``0.1 * mean_d + 0.9 * final_d`` (to minimize), in metres.
        final_d: the distance to the target after the last step (m).
        mean_d: the mean distance over the 600 states, the start included (m).
        dx, dy: the final robot position minus the target, each divided by the arena's extent
            (JGEA's ``-(frx;ftx)`` on normalized points): the descriptors' inputs.
        n_collision_steps: steps in which the robot was blocked (int).
        final_pose: ``(P, A, 3)`` the final ``x, y, heading``.
        poses: ``(P, A, STEPS, 3)`` the pose ``x, y, heading`` after each step k = 0..599
            (k = 0 is the start: the first step has dT = 0), or None.
        outputs: ``(P, A, STEPS)`` the tree output at each step, or None.
        observations: ``(P, A, STEPS, 7)`` the readings the agent saw at step k (all zeros at
            k = 0), in JGEA's order ``[target distance, target angle, rays -1.57 .. 1.57]``,
            or None.
        inputs: ``(P, A, STEPS, 21)`` the tree's inputs (x0..x20, JGEA's i01..i21), or None.
        actions: ``(P, A, STEPS, 2)`` the left and right wheel commands, or None.
    """

    fitness: np.ndarray
    final_d: np.ndarray
    mean_d: np.ndarray
    dx: np.ndarray
    dy: np.ndarray
    n_collision_steps: np.ndarray
    final_pose: np.ndarray
    poses: np.ndarray | None = field(default=None, repr=False)
    outputs: np.ndarray | None = field(default=None, repr=False)
    observations: np.ndarray | None = field(default=None, repr=False)
    inputs: np.ndarray | None = field(default=None, repr=False)
    actions: np.ndarray | None = field(default=None, repr=False)


def simulate_jgea(
    programs: Sequence[Program],
    arenas: JgeaArena | Sequence[JgeaArena],
    *,
    operators: str = "jan11",
    record_poses: bool = False,
    record_observations: bool = False,
) -> JgeaEpisodes:
    """Simulates every program in every arena with the semantics of the authors' Java code.

    Args:
        programs: GP trees as prefix programs (``currigen.gp.Tree``, or any object with
            ``ops`` int opcodes and ``vals`` floats of ``currigen.gp``'s encoding). They run as
            written: no simplification (JGEA's mapper does none).
        arenas: one :class:`JgeaArena` or a sequence of them.
        operators: the protected operators, ``"jan11"`` (p÷ by 0 = 1, plog of x <= 0 = 0,
            ternary on x0 > 0) or ``"jan29"`` (1E9, -1E9, x0 >= 0).
        record_poses: also return ``poses`` and ``outputs``.
        record_observations: also return ``observations``, ``inputs`` and ``actions``
            (about 250 kB per episode).

    Returns:
        A :class:`JgeaEpisodes` of ``(len(programs), len(arenas))`` arrays.

    Raises:
        ValueError: an unknown ``operators`` name, or no programs or arenas.
        currigen.gp.TreeFormatError: a program is not a well-formed prefix tree.
    """
    if operators not in VARIANTS:
        raise ValueError(f"operators must be one of {', '.join(VARIANTS)}, not {operators!r}")
    arena_list = [arenas] if isinstance(arenas, JgeaArena) else list(arenas)
    if not arena_list:
        raise ValueError("simulate_jgea needs at least one arena")
    ops, vals, prog_ptr = _pack_programs(programs)
    n_p, n_a = prog_ptr.shape[0] - 1, len(arena_list)
    tables = [segment_table(a.frame_and_walls()) for a in arena_list]
    seg_ptr = np.zeros(n_a + 1, dtype=np.int64)
    np.cumsum([t.shape[0] for t in tables], out=seg_ptr[1:])
    seg = np.ascontiguousarray(np.concatenate(tables))
    rows = np.stack([a.row() for a in arena_list])
    task_prog = np.repeat(np.arange(n_p, dtype=np.int64), n_a)
    task_arena = np.tile(np.arange(n_a, dtype=np.int64), n_p)
    n_t = task_prog.shape[0]
    res = np.empty((n_t, N_RESULTS))
    pose_rec = np.empty((n_t if record_poses else 0, STEPS, POSE_COLUMNS))
    trace_rec = np.empty((n_t if record_observations else 0, STEPS, TRACE_COLUMNS))
    simulate_tasks(
        ops,
        vals,
        prog_ptr,
        seg,
        seg_ptr,
        rows,
        VARIANTS.index(operators),
        task_prog,
        task_arena,
        res,
        pose_rec,
        trace_rec,
    )
    return _episodes(res.reshape(n_p, n_a, N_RESULTS), pose_rec, trace_rec, n_p, n_a)


def _pack_programs(programs: Sequence[Program]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    if len(programs) == 0:
        raise ValueError("simulate_jgea needs at least one program")
    # A Tree is well formed by construction; anything else is checked the same way (the
    # kernel trusts its arrays: a malformed prefix would read past its stack).
    trees = [p if isinstance(p, Tree) else Tree(p.ops, p.vals) for p in programs]
    ops = [t.ops for t in trees]
    vals = [t.vals for t in trees]
    ptr = np.zeros(len(ops) + 1, dtype=np.int64)
    np.cumsum([o.shape[0] for o in ops], out=ptr[1:])
    return np.concatenate(ops), np.concatenate(vals), ptr


def _episodes(res, pose_rec, trace_rec, n_p, n_a) -> JgeaEpisodes:
    poses = outputs = observations = inputs = actions = None
    if pose_rec.shape[0]:
        pose_rec = pose_rec.reshape(n_p, n_a, STEPS, POSE_COLUMNS)
        poses, outputs = pose_rec[..., :3], pose_rec[..., 3]
    if trace_rec.shape[0]:
        trace_rec = trace_rec.reshape(n_p, n_a, STEPS, TRACE_COLUMNS)
        observations = trace_rec[..., :N_OBS]
        inputs = trace_rec[..., N_OBS : N_OBS + N_INPUTS]
        actions = trace_rec[..., N_OBS + N_INPUTS :]
    return JgeaEpisodes(
        fitness=res[..., FITNESS],
        final_d=res[..., FINAL_D],
        mean_d=res[..., MEAN_D],
        dx=res[..., DX],
        dy=res[..., DY],
        n_collision_steps=res[..., N_COLLISIONS].astype(np.int64),
        final_pose=res[..., [FINAL_X, FINAL_Y, FINAL_HEADING]],
        poses=poses,
        outputs=outputs,
        observations=observations,
        inputs=inputs,
        actions=actions,
    )
