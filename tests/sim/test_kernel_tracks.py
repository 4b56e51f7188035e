"""A mutant that starts from its parent's track gets the episode it would get on its own.

The evaluator keeps the step-by-step record (track) of recent episodes, and a tree mutated
from a tree with a track starts where it first steers differently (``simulate_batch_tracked``).
Every test here compares such episodes bit for bit with the plain step-by-step reference or
with the kernel run without tracks, and checks that steps really were taken from the parent
(a test of equality alone would pass if sharing never happened).
"""

from __future__ import annotations

import numpy as np
import pytest
from hand_cases import CONST, GT, IF, MUL, VAR, as_arrays, c, layout, tree, x
from hypothesis import given, settings
from hypothesis import strategies as st

from currigen.arena import load_builtin, random_arena
from currigen.domains.navigation import train_stage
from currigen.gp import Tree, TreeGenotype, ramped_half_and_half
from currigen.sim import Evaluator
from currigen.sim._evaluate import _TrackStore
from currigen.sim._reference import reference_episode


class _Layout:
    def __init__(self, segments, start, target):
        self.segments = segments
        self.start = np.array(start, dtype=np.float64)
        self.target = np.array(target, dtype=np.float64)


def _steer_when_angle_above(threshold: float, turn: float = 3.0) -> tuple:
    # Drives straight until the target's angle input exceeds the threshold, then turns.
    return tree(IF, GT, x(6), c(threshold), c(turn), MUL, x(13), c(0.0))


def _parent(ops_vals) -> Tree:
    return Tree(*as_arrays(ops_vals))


def _child_of(parent: Tree, ops_vals) -> Tree:
    child = Tree(*as_arrays(ops_vals))
    child.note_origin(parent)
    return child


def _assert_matches_reference(batch, row, trees_col_arena):
    tree_, col, arena = trees_col_arena
    ref = reference_episode(tree_.ops, tree_.vals, arena.segments, arena.start, arena.target)
    assert batch.final_distance[row, col] == ref.final_distance
    assert batch.mean_distance[row, col] == ref.mean_distance
    assert batch.min_distance[row, col] == ref.min_distance
    assert batch.collisions[row, col] == ref.collisions
    np.testing.assert_array_equal(batch.final_position[row, col], ref.poses[-1, :2])


# Start south-west of the target, heading east: the target's angle grows as the robot drives,
# so a lower threshold makes the mutant turn earlier than its parent, part of the way in.
OPEN = _Layout(layout(), (0.2, 0.2), (0.5, 0.5))
# The same robot driving straight into a wall: it stalls, and the rest is filled in.
WALLED = _Layout(layout((0.35, 0.05, 0.35, 0.95)), (0.2, 0.2), (0.5, 0.5))


def _simulated(ev: Evaluator) -> int:
    """Robot-steps the kernel really simulated (not filled in, not taken from a parent)."""
    return ev.stats.steps_simulated - ev.stats.steps_filled_in - ev.stats.steps_shared


def test_a_mutant_that_turns_earlier_shares_the_steps_before_it_turns():
    parent = _parent(_steer_when_angle_above(0.45))
    child = _child_of(parent, _steer_when_angle_above(0.35))
    ev = Evaluator()
    ev.evaluate([parent], [OPEN])
    batch = ev.evaluate([child], [OPEN])
    _assert_matches_reference(batch, 0, (child, 0, OPEN))
    assert 0 < ev.stats.steps_shared < 600, "the mutant parts from its parent part of the way"


def test_a_mutant_that_steers_the_same_throughout_takes_the_whole_episode():
    # tanh(30) and tanh(40) are both exactly 1.0: the two trees steer the same at every step.
    parent = _parent(_steer_when_angle_above(0.45, turn=30.0))
    child = _child_of(parent, _steer_when_angle_above(0.45, turn=40.0))
    ev = Evaluator()
    ev.evaluate([parent], [OPEN, WALLED])
    parent_steps = _simulated(ev)
    batch = ev.evaluate([child], [OPEN, WALLED])
    for col, arena in enumerate([OPEN, WALLED]):
        _assert_matches_reference(batch, 0, (child, col, arena))
    assert ev.stats.steps_shared == parent_steps
    assert _simulated(ev) == parent_steps, "the mutant's episodes were not simulated again"


def test_a_stalled_parent_gives_its_mutant_the_filled_in_rest():
    parent = _parent(tree(MUL, x(2), c(0.0)))  # drives straight into the wall and stalls
    # The same while the front ray sees the wall more than 2.5 mm away: throughout. (It reads
    # only what the parent read; a mutant reading more starts from scratch.)
    child = _child_of(parent, tree(IF, GT, x(2), c(-0.99), MUL, x(2), c(0.0), c(3.0)))
    ev = Evaluator()
    ev.evaluate([parent], [WALLED])
    assert ev.stats.steps_filled_in > 0
    parent_steps = _simulated(ev)
    batch = ev.evaluate([child], [WALLED])
    _assert_matches_reference(batch, 0, (child, 0, WALLED))
    assert ev.stats.steps_shared == parent_steps


def test_a_mutant_that_reads_what_its_parent_did_not_starts_from_scratch():
    parent = _parent(tree(MUL, x(2), c(0.0)))
    child = _child_of(parent, tree(IF, GT, x(5), c(-0.99), MUL, x(2), c(0.0), c(3.0)))
    ev = Evaluator()
    ev.evaluate([parent], [WALLED])
    batch = ev.evaluate([child], [WALLED])
    _assert_matches_reference(batch, 0, (child, 0, WALLED))
    assert ev.stats.steps_shared == 0


def _records(batch) -> list[np.ndarray]:
    return [batch.final_distance, batch.mean_distance, batch.min_distance,
            batch.collisions, batch.final_position]  # fmt: skip


def _assert_same(a, b):
    for x_, y_ in zip(_records(a), _records(b), strict=True):
        np.testing.assert_array_equal(x_.view(np.uint8), y_.view(np.uint8))  # bits, -0.0 too


def _stall_prone(rng) -> Tree:
    # if(input_i > k, a, b) with a, b in {0, +-0.5, 50}: stalls, rocking and straight runs.
    k = float(rng.uniform(-1, 1))
    a, b = rng.choice([0.0, 0.0, 0.5, -0.5, 50.0], size=2)
    ops = np.array([IF, GT, VAR, CONST, CONST, CONST], np.int8)
    return Tree(ops, np.array([0.0, 0.0, float(rng.integers(21)), k, a, b]))


def _generations(seed: int, evaluator: Evaluator, n_gen: int = 3):
    """Three generations of mutants (each tree knows its parent) on three arenas, evaluated
    generation by generation with ``evaluator``; returns the trees and batches."""
    rng = np.random.default_rng(seed)
    arenas = [random_arena(rng) for _ in range(2)] + [WALLED]
    genotype = TreeGenotype()
    population = ramped_half_and_half(rng, 6) + [_stall_prone(rng) for _ in range(4)]
    out = []
    for _ in range(n_gen):
        out.append((population, evaluator.evaluate(population, arenas)))
        parents = [population[i] for i in rng.integers(len(population), size=12)]
        population = genotype.mutate_all(rng, parents)
    return arenas, out


@settings(max_examples=15, deadline=None)
@given(st.integers(0, 2**32 - 1))
def test_mutants_over_generations_equal_the_kernel_without_tracks(seed):
    with_tracks = Evaluator()
    arenas, generations = _generations(seed, with_tracks)
    plain = Evaluator(cache_size=0, track_slots=0)
    for trees, batch in generations:
        _assert_same(batch, plain.evaluate(trees, arenas))


def test_generations_of_mutants_share_steps_and_match_the_reference():
    ev = Evaluator()
    arenas, generations = _generations(7, ev, n_gen=4)
    assert ev.stats.steps_shared > 0.05 * ev.stats.steps_simulated
    trees, batch = generations[-1]  # grandchildren of grandchildren: tracks of tracks
    for row in range(0, len(trees), 3):
        for col, arena in enumerate(arenas):
            _assert_matches_reference(batch, row, (trees[row], col, arena))


def test_a_store_too_small_for_a_batch_gives_the_same_results():
    arenas, tiny = _generations(3, Evaluator(track_slots=5))
    _, plain = _generations(3, Evaluator(track_slots=0))
    for (_, a), (_, b) in zip(tiny, plain, strict=True):
        _assert_same(a, b)


def test_a_run_with_tracks_equals_a_run_without_them():
    arenas = load_builtin("expert")[:3]

    def run(evaluator):
        warm, fitness = None, []
        for i in range(1, 4):
            result = train_stage(arenas[:i], evaluations=400, seed=i, warm_start=warm,
                                 evaluator=evaluator)  # fmt: skip
            warm = result.archive
            fitness.append([e.fitness for e in result.archive.elites])
        return fitness

    tracked = Evaluator()
    assert run(tracked) == run(Evaluator(track_slots=0))
    assert tracked.stats.steps_shared > 0


def test_the_store_never_gives_away_a_track_that_the_same_call_reads():
    store = _TrackStore(slots=3, steps=4)
    a, b, c_ = (b"a", b"x"), (b"b", b"x"), (b"c", b"x")
    assert store.claim([a, b, c_], protected=0).tolist() == [0, 1, 2]
    assert store.find(a) == 0  # a is now the most recently used, and read by this call
    # Two new tracks: b and c go (least recently used first); a, protected, stays.
    assert store.claim([(b"d", b"x"), (b"e", b"x"), (b"f", b"x")], protected=1).tolist() == [
        1, 2, -1,
    ]  # fmt: skip
    assert store.find(a) == 0
    assert store.find(b) == -1


def test_the_same_arena_twice_in_a_bag_claims_one_slot():
    store = _TrackStore(slots=4, steps=4)
    key = (b"p", b"arena")
    assert store.claim([key, key], protected=0).tolist() == [0, -1]
    assert store.claim([(b"q", b"arena")], protected=0).tolist() == [1]


@pytest.mark.parametrize("make", [lambda p: p, lambda p: Tree.from_dict(p.to_dict())])
def test_the_origin_is_a_hint_outside_the_trees_value(make):
    parent = _parent(_steer_when_angle_above(0.45))
    child = _child_of(parent, _steer_when_angle_above(0.35))
    assert child.origin == parent.key
    copy = make(child)
    assert copy == child and hash(copy) == hash(child)
    assert "origin" not in str(child.to_dict())
    assert Tree.from_dict(child.to_dict()).origin is None
