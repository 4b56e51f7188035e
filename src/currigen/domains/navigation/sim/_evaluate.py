"""Batch evaluation of trees on arenas, with exact simplification and a result cache.

The cache is keyed by the program the kernel runs (simplified and range-folded, see
``_compile.prepare_program``) and the arena geometry, so two genotypes that reduce to the same
program (a mutation in a dead branch, say) are simulated once. Cached records are exact: the
kernels are deterministic.
"""

from __future__ import annotations

import hashlib
from collections import OrderedDict
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from currigen.domains.navigation.sim._batch_args import Robot, new_outputs
from currigen.domains.navigation.sim._compile import pack_programs, prepare_and_compile_all
from currigen.domains.navigation.sim._config import SimConfig
from currigen.domains.navigation.sim._episodes import simulate_batch
from currigen.domains.navigation.sim._geometry_pack import (
    ArenaPack,
    SegmentIndex,
    index_segments,
    pack_arenas,
)
from currigen.gp import Tree

# Per-episode record stored in the cache: final, mean, min distance, collisions, final x, y.
_RECORD_WIDTH = 6


@dataclass(frozen=True)
class EpisodeBatch:
    """Results of P trees on C arenas; every array has leading shape ``(P, C)``.

    Attributes:
        fitness: ``f_single = w d(T) + (1 - w) mean_k d(k)`` (lower is better).
        final_distance: ``d(T)`` in metres (the *quality* shown to teachers).
        mean_distance, min_distance: over the post-move distances ``d(1..T)``, metres.
        collisions: number of blocked steps.
        reached: ``final_distance < reach_threshold``.
        final_position: ``(P, C, 2)`` robot position after the last step, metres.
        trajectories: ``(P, C, T+1, 3)`` poses ``(x, y, heading)`` or None.
        descriptors: ``(P, C, 2)`` the MAP-Elites descriptors when the simulator defines
            its own (the jgea profile's); None: the final offsets to the target.
    """

    fitness: np.ndarray
    final_distance: np.ndarray
    mean_distance: np.ndarray
    min_distance: np.ndarray
    collisions: np.ndarray
    reached: np.ndarray
    final_position: np.ndarray
    trajectories: np.ndarray | None = None
    descriptors: np.ndarray | None = None

    @property
    def shape(self) -> tuple[int, int]:
        return self.fitness.shape  # type: ignore[return-value]

    def case_records(self, names: Sequence[str], row: int = 0) -> list[dict]:
        """Tree ``row``'s result on each arena: ``{"name", "fitness", "final_distance",
        "reached"}``, the per-case record of policy files, run metrics and ``--json`` output."""
        return [
            {
                "name": name,
                "fitness": float(self.fitness[row, c]),
                "final_distance": float(self.final_distance[row, c]),
                "reached": bool(self.reached[row, c]),
            }
            for c, name in enumerate(names)
        ]


@dataclass
class EvaluatorStats:
    """Counters of the work an evaluator did (episodes and robot steps)."""

    episodes_requested: int = 0
    episodes_simulated: int = 0
    steps_simulated: int = 0  # robot steps of the episodes simulated, filled-in ones included
    steps_filled_in: int = 0  # of those, steps that repeated an exact earlier state
    nodes_interpreted: int = 0  # register instructions (operators) x steps x arenas

    @property
    def cache_hit_rate(self) -> float:
        if self.episodes_requested == 0:
            return 0.0
        return 1.0 - self.episodes_simulated / self.episodes_requested


def arena_key(arena) -> bytes:
    """Identity of an arena's geometry (segments, start and target)."""
    h = hashlib.sha1()
    for arr in (arena.segments, arena.start, arena.target):
        h.update(np.ascontiguousarray(arr, dtype=np.float64).tobytes())
    return h.digest()


@dataclass
class Evaluator:
    """Evaluates trees on arenas, simulating each (program, arena) pair at most once.

    Args:
        config: Physical and episode parameters.
        cache_size: Maximum number of cached episode records (least recently used go first);
            0 disables the cache.
        program_cache_size: Compiled programs kept between calls; when a call would pass it,
            the programs of earlier calls are forgotten (those of the call itself are kept).
    """

    config: SimConfig = field(default_factory=SimConfig)
    cache_size: int = 2_000_000
    program_cache_size: int = 200_000
    stats: EvaluatorStats = field(default_factory=EvaluatorStats)

    def __post_init__(self) -> None:
        self._records: OrderedDict[tuple[bytes, bytes], np.ndarray] = OrderedDict()
        self._programs: dict[bytes, tuple[bytes, tuple]] = {}
        # Packed geometry and its segment index, by the arenas' geometry keys.
        self._packs: dict[tuple[bytes, ...], tuple[ArenaPack, SegmentIndex]] = {}

    def _programs_of(self, trees: Sequence[Tree]) -> list[tuple[bytes, tuple]]:
        """The digest of each tree's simplified program and its compiled register code
        (the trees not seen before are prepared and compiled in one call)."""
        new: dict[bytes, Tree] = {}
        for tree in trees:
            if tree.key not in self._programs:
                new.setdefault(tree.key, tree)
        if new:
            if len(self._programs) + len(new) > self.program_cache_size:
                # Bounded memory over long runs. The programs this call already knows stay:
                # the lookup below needs one for every tree of the call (clearing them all
                # made a call with known and new trees fail with a KeyError).
                self._programs = {
                    t.key: self._programs[t.key] for t in trees if t.key in self._programs
                }
            prepared = prepare_and_compile_all(
                [t.ops for t in new.values()], [t.vals for t in new.values()]
            )
            for key, (ops, vals, compiled) in zip(new, prepared, strict=True):
                digest = hashlib.sha1(ops.tobytes() + vals.tobytes()).digest()
                self._programs[key] = (digest, compiled)
        return [self._programs[tree.key] for tree in trees]

    def evaluate(
        self, trees: Sequence[Tree], arenas: Sequence, *, trajectories: bool = False
    ) -> EpisodeBatch:
        """Evaluates every tree on every arena.

        Args:
            trees: P trees.
            arenas: C arenas (objects with ``segments``, ``start`` and ``target``).
            trajectories: Also return the ``(P, C, T+1, 3)`` poses (bypasses the cache).
        """
        n_p, n_c = len(trees), len(arenas)
        cfg = self.config
        records = np.empty((n_p, n_c, _RECORD_WIDTH))
        akeys = [arena_key(a) for a in arenas]
        use_cache = self.cache_size > 0 and not trajectories

        cache = self._records
        # The missing (program, arena) pairs by program: digest -> (compiled, missing arenas,
        # row of the first tree with that program). The cache does not change in this loop, so
        # a program has the same hits and misses for every tree that reduces to it: later trees
        # copy the first one's row at the end (their hits still count as uses for the LRU).
        pending: dict[bytes, tuple[tuple, list[int], int]] = {}
        first_row: dict[bytes, int] = {}
        hit_i: list[int] = []
        hit_c: list[int] = []
        hit_rec: list[np.ndarray] = []
        copy_to: list[int] = []
        copy_from: list[int] = []
        for i, (digest, compiled) in enumerate(self._programs_of(trees)):
            if digest in first_row:
                if use_cache:
                    for c in range(n_c):
                        if (digest, akeys[c]) in cache:
                            cache.move_to_end((digest, akeys[c]))
                copy_to.append(i)
                copy_from.append(first_row[digest])
                continue
            first_row[digest] = i
            missing = []
            for c in range(n_c):
                rec = cache.get((digest, akeys[c])) if use_cache else None
                if rec is None:
                    missing.append(c)
                    continue
                cache.move_to_end((digest, akeys[c]))
                hit_i.append(i)
                hit_c.append(c)
                hit_rec.append(rec)
            if missing:
                pending[digest] = (compiled, missing, i)
        if hit_rec:
            records[hit_i, hit_c] = hit_rec
        self.stats.episodes_requested += n_p * n_c

        traj = None
        if trajectories:
            traj = np.empty((n_p, n_c, cfg.steps + 1, 3))
        if pending:
            out, out_traj, task_list = self._simulate(pending, arenas, akeys, trajectories)
            rows_i: list[int] = []
            rows_c: list[int] = []
            rows_t: list[int] = []
            for digest, (_, cs, i) in pending.items():
                slots = task_list[digest]
                rows_i.extend([i] * len(cs))
                rows_c.extend(cs)
                rows_t.extend(slots)
                if use_cache:
                    for c, t in zip(cs, slots, strict=True):
                        cache[(digest, akeys[c])] = out[t]
            records[rows_i, rows_c] = out[rows_t]
            if trajectories:
                traj[rows_i, rows_c] = out_traj[rows_t]
            if use_cache:
                while len(cache) > self.cache_size:
                    cache.popitem(last=False)
        if copy_to:
            records[copy_to] = records[copy_from]  # misses included: the same values
            if trajectories:
                traj[copy_to] = traj[copy_from]
        return _batch_from_records(records, cfg, traj)

    def _simulate(self, pending, arenas, akeys, record_traj: bool):
        cfg = self.config
        packed = self._packs.get(tuple(akeys))
        if packed is None:  # a pack depends only on the geometry the arena keys identify
            if len(self._packs) > 1_000:
                self._packs.clear()
            pack = pack_arenas(arenas)
            index = index_segments(pack, ray_reach=cfg.sensor_range, disc_reach=cfg.radius)
            packed = self._packs[tuple(akeys)] = (pack, index)
        pack, index = packed
        # Costliest programs first: the kernel's threads claim them in this order, so the
        # batch ends with the cheap ones and neither thread waits long for the other.
        order = sorted(pending, key=lambda d: -_estimated_cost(pending[d][0], len(pending[d][1])))
        task_ptr = [0]
        tasks_arena: list[int] = []
        task_list: dict[bytes, list[int]] = {}
        for digest in order:
            compiled, cs, _ = pending[digest]
            base = len(tasks_arena)
            tasks_arena.extend(cs)
            task_ptr.append(len(tasks_arena))
            task_list[digest] = list(range(base, base + len(cs)))
        programs = pack_programs([pending[d][0] for d in order])
        n_t = len(tasks_arena)
        outputs = new_outputs(n_t, cfg.steps, record=record_traj)
        simulate_batch(
            programs,
            np.array(task_ptr, dtype=np.int64),
            np.array(tasks_arena, dtype=np.int64),
            index.geometry(pack),
            index.slanted(),
            Robot(cfg.steps, cfg.radius, cfg.v_max, cfg.sensor_range),
            outputs,
        )
        out_steps = outputs.simulated
        self.stats.episodes_simulated += n_t
        self.stats.steps_simulated += n_t * cfg.steps
        self.stats.steps_filled_in += int(n_t * cfg.steps - out_steps.sum())
        # Register instructions of each task's program times the steps it simulated.
        per_task = np.repeat(
            np.diff(programs.code_ptr), np.diff(np.array(task_ptr, dtype=np.int64))
        )
        self.stats.nodes_interpreted += int(per_task @ out_steps)
        o = outputs
        out = np.column_stack([o.final_d, o.mean_d, o.min_d, o.collisions, o.position])
        return out, o.traj, task_list


# Rough cost of one robot-step, in nanoseconds on one core: sensors and motion, plus one
# register instruction (measured with `currigen bench`; only the ordering matters).
_STEP_NS = 120.0
_INSTRUCTION_NS = 3.0


def _estimated_cost(compiled: tuple, n_arenas: int) -> float:
    """Relative cost of simulating a compiled program on ``n_arenas`` arenas."""
    return n_arenas * (_STEP_NS + _INSTRUCTION_NS * len(compiled[0]))


def _batch_from_records(records: np.ndarray, cfg: SimConfig, traj) -> EpisodeBatch:
    final = records[..., 0].copy()
    mean = records[..., 1].copy()
    return EpisodeBatch(
        fitness=cfg.fitness(final, mean),
        final_distance=final,
        mean_distance=mean,
        min_distance=records[..., 2].copy(),
        collisions=records[..., 3].astype(np.int64),
        reached=cfg.reached(final),
        final_position=records[..., 4:6].copy(),
        trajectories=traj,
    )


def evaluate_trees(
    trees: Sequence[Tree],
    arenas: Sequence,
    *,
    trajectories: bool = False,
    config: SimConfig | None = None,
) -> EpisodeBatch:
    """Evaluates trees on arenas without keeping a cache between calls."""
    ev = Evaluator(config=config or SimConfig(), cache_size=0)
    return ev.evaluate(trees, arenas, trajectories=trajectories)
