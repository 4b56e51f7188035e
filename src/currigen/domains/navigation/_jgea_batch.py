"""The ``jgea`` profile's batch evaluator: the authors' simulator behind the evaluator interface.

:class:`JgeaEvaluator` runs :func:`currigen.domains.navigation.sim._jgea.simulate_jgea` (the
authors' semantics, to the last bit) on each arena's geometry in JGEA's frame (metres, y
downward; a grid at ``cell_size`` a cell, as JGEA's ``fromString`` builds it) and returns an
:class:`~currigen.domains.navigation.sim.EpisodeBatch`, as the ``paper`` evaluator does, so
the optimizer, the assessor and the pictures take either. Two things are translated:

- positions and trajectories go back to the arena's own (paper) frame, y upward and scaled
  to its drawn extent, so every picture draws them over the arena as it draws the paper
  profile's;
- the descriptors are JGEA's (the final robot minus target offsets, each divided by the
  arena's extent, in JGEA's frame) and travel in ``EpisodeBatch.descriptors``.

The fitness, distances and collision counts are the kernel's, untouched. JGEA's simulator
records no minimum distance, so ``min_distance`` is None. Results are cached by tree and
arena geometry (the kernel is deterministic), as the paper evaluator caches them.
"""

from __future__ import annotations

import hashlib
from collections import OrderedDict
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from currigen.domains.navigation.sim import REACH_THRESHOLD, EpisodeBatch, EvaluatorStats

# Per-episode record kept in the cache: the kernel's statistics and final pose (JGEA frame).
_FITNESS, _FINAL_D, _MEAN_D, _DX, _DY, _COLLISIONS, _X, _Y, _HEADING = range(9)
_WIDTH = 9


def _geometry_key(geometry) -> bytes:
    h = hashlib.sha1()
    for arr in (geometry.segments, geometry.start, geometry.target):
        h.update(np.ascontiguousarray(arr, dtype=np.float64).tobytes())
    h.update(np.array([geometry.heading, *geometry.extent], dtype=np.float64).tobytes())
    return h.digest()


@dataclass
class JgeaEvaluator:
    """Evaluates trees on arenas with the authors' simulator, each pair at most once.

    Args:
        operators: ``"jan11"`` or ``"jan29"``: whose protected operators the trees use.
        cell_size: A grid's cell side in metres (JGEA's ``fromString`` default 0.1).
        cache_size: Episode records kept (least recently used go first); 0 disables it.
        reach_threshold: An episode "reached" the target if its final distance is below this.
    """

    operators: str = "jan11"
    cell_size: float = 0.1
    cache_size: int = 2_000_000
    reach_threshold: float = REACH_THRESHOLD
    stats: EvaluatorStats = field(default_factory=EvaluatorStats)

    def __post_init__(self) -> None:
        self._records: OrderedDict[tuple[bytes, bytes], np.ndarray] = OrderedDict()

    def geometry(self, arena):
        """An arena in the kernel's terms: its JGEA-frame geometry as a ``JgeaArena`` (a
        ``JgeaArena`` is taken as it is)."""
        from currigen.domains.navigation.sim._jgea import JgeaArena

        if isinstance(arena, JgeaArena):
            return arena
        return JgeaArena.from_geometry(arena.jgea_geometry(self.cell_size))

    def evaluate(
        self, trees: Sequence, arenas: Sequence, *, trajectories: bool = False
    ) -> EpisodeBatch:
        """Evaluates every tree on every arena.

        Args:
            trees: P trees (as evolved: JGEA simplifies nothing, neither does this).
            arenas: C arenas (grids or arenas of segments).
            trajectories: Also return the ``(P, C, 600, 3)`` poses in the arenas' own frame
                (bypasses the cache).
        """
        geometries = [self.geometry(a) for a in arenas]
        gkeys = [_geometry_key(g) for g in geometries]
        n_p, n_c = len(trees), len(arenas)
        records = np.empty((n_p, n_c, _WIDTH))
        use_cache = self.cache_size > 0 and not trajectories
        missing: dict[bytes, list[int]] = {}  # tree key -> rows that need simulating
        for i, tree in enumerate(trees):
            cached = [self._records.get((tree.key, k)) if use_cache else None for k in gkeys]
            if any(r is None for r in cached):
                missing.setdefault(tree.key, []).append(i)
                continue
            for key in gkeys:
                self._records.move_to_end((tree.key, key))
            records[i] = cached
        self.stats.episodes_requested += n_p * n_c
        poses = None
        if missing:
            rows = [rows[0] for rows in missing.values()]
            episodes = self._simulate([trees[i] for i in rows], geometries, trajectories)
            for (key, targets), fresh in zip(missing.items(), episodes[0], strict=True):
                records[targets] = fresh
                if use_cache:
                    for c, gkey in enumerate(gkeys):
                        self._records[(key, gkey)] = fresh[c]
            if trajectories:
                poses = np.empty((n_p, n_c, *episodes[1].shape[2:]))
                for targets, traj in zip(missing.values(), episodes[1], strict=True):
                    poses[targets] = traj
            while len(self._records) > self.cache_size:
                self._records.popitem(last=False)
        return self._batch(records, arenas, geometries, poses)

    def _simulate(self, programs, geometries, record_poses: bool):
        from currigen.domains.navigation.sim._jgea import simulate_jgea

        out = simulate_jgea(
            programs, geometries, operators=self.operators, record_poses=record_poses
        )
        n_p, n_c = out.fitness.shape
        rec = np.empty((n_p, n_c, _WIDTH))
        rec[..., _FITNESS], rec[..., _FINAL_D], rec[..., _MEAN_D] = (
            out.fitness,
            out.final_d,
            out.mean_d,
        )
        rec[..., _DX], rec[..., _DY] = out.dx, out.dy
        rec[..., _COLLISIONS] = out.n_collision_steps
        rec[..., _X:] = out.final_pose
        self.stats.episodes_simulated += n_p * n_c
        self.stats.steps_simulated += n_p * n_c * 600
        return rec, out.poses

    def _batch(self, records, arenas, geometries, poses) -> EpisodeBatch:
        scale = np.array([_scale(a, g) for a, g in zip(arenas, geometries, strict=True)])
        final = records[..., _FINAL_D].copy()
        position = to_arena_frame(records[..., _X:], scale)[..., :2]
        trajectories = None if poses is None else to_arena_frame(poses, scale[:, None, :])
        return EpisodeBatch(
            fitness=records[..., _FITNESS].copy(),
            final_distance=final,
            mean_distance=records[..., _MEAN_D].copy(),
            min_distance=None,
            collisions=records[..., _COLLISIONS].astype(np.int64),
            reached=final < self.reach_threshold,
            final_position=position,
            trajectories=trajectories,
            descriptors=records[..., [_DX, _DY]].copy(),
        )


def _scale(arena, geometry) -> tuple[float, float, float]:
    """``(sx, sy, height)``: paper x = sx * x, paper y = height - sy * y."""
    width, height = arena.extent
    return (width / geometry.extent[0], height / geometry.extent[1], height)


def to_arena_frame(poses: np.ndarray, scale: np.ndarray) -> np.ndarray:
    """Poses ``(..., 3)`` of JGEA's frame in the arena's own frame (y upward, its extent).

    ``scale`` is ``(..., 3)`` rows of ``(sx, sy, height)`` broadcast against ``poses``; the
    heading turns the other way once y points up.
    """
    out = np.empty(poses.shape)
    out[..., 0] = poses[..., 0] * scale[..., 0]
    out[..., 1] = scale[..., 2] - poses[..., 1] * scale[..., 1]
    out[..., 2] = -poses[..., 2]
    return out


__all__ = ["JgeaEvaluator", "to_arena_frame"]
