"""Walls at any angle: the kernel's slanted path gives the reference's episodes bit for bit,
its segment index loses no slanted wall, and arenas without one keep the axis-aligned build.

The hand-worked slanted cases (a ray meeting a 45 degree wall, a robot stopping at one) are in
``hand_cases.py`` with the others, so every implementation runs them.
"""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest
from hand_cases import CROSS_CHECK_CASES, FRAME, STRAIGHT, CrossCheckCase, as_arrays
from hypothesis import given, settings
from hypothesis import strategies as st

from currigen.domains.navigation.arena import random_arena
from currigen.domains.navigation.sim import Evaluator, NavigationEnv, SimConfig, pack_arenas
from currigen.domains.navigation.sim._geometry_pack import index_segments, split_segments
from currigen.domains.navigation.sim._kernels import _bin_of, _cast_slanted, _near_slanted
from currigen.domains.navigation.sim._reference import reference_episode
from currigen.domains.navigation.sim._single import kernel_episode
from currigen.gp import ramped_half_and_half

CFG = SimConfig()


def _slanted_arena(rng: np.random.Generator, n_slanted: int = 6) -> SimpleNamespace:
    """The unit frame, two axis-aligned walls and ``n_slanted`` walls at random angles."""
    walls = [(0.3, 0.2, 0.3, 0.5), (0.5, 0.8, 0.9, 0.8)]
    for _ in range(n_slanted):
        x1, y1 = rng.uniform(0.05, 0.95, 2)
        angle, length = rng.uniform(0.0, math.pi), rng.uniform(0.05, 0.6)
        walls.append((x1, y1, x1 + length * math.cos(angle), y1 + length * math.sin(angle)))
    segments = np.array([*FRAME, *walls])
    start, target = rng.uniform(0.1, 0.9, 2), rng.uniform(0.1, 0.9, 2)
    return SimpleNamespace(segments=segments, start=start, target=target)


def _same_episode(kernel, reference) -> bool:
    return (
        np.array_equal(kernel.poses, reference.poses)
        and kernel.collisions == reference.collisions
        and kernel.fitness == reference.fitness
        and kernel.min_distance == reference.min_distance
    )


@pytest.mark.parametrize("case", CROSS_CHECK_CASES, ids=lambda case: case.name)
def test_the_cross_check_cases_run_bit_for_bit_alike_in_the_kernel_and_the_reference(
    case: CrossCheckCase,
):
    ops, vals = as_arrays((case.ops, case.vals))
    layout = (case.segments, np.array(case.start), np.array(case.target))
    kernel = kernel_episode(ops, vals, *layout, steps=case.steps)
    reference = reference_episode(ops, vals, *layout, steps=case.steps)
    assert _same_episode(kernel, reference)


def test_random_trees_on_arenas_with_slanted_walls_give_the_references_episodes():
    rng = np.random.default_rng(11)
    trees = ramped_half_and_half(rng, 6)
    # A grid arena in the same batch runs through the slanted build with empty slanted lists.
    arenas = [_slanted_arena(rng), _slanted_arena(rng, 12), random_arena(rng)]
    batch = Evaluator(cache_size=0).evaluate(trees, arenas, trajectories=True)
    assert batch.collisions.sum() > 0  # the walls were met
    for i, tree in enumerate(trees):
        for c, arena in enumerate(arenas):
            ref = reference_episode(tree.ops, tree.vals, arena.segments, arena.start, arena.target)
            assert np.array_equal(batch.trajectories[i, c], ref.poses), (i, c)
            assert batch.fitness[i, c] == ref.fitness
            assert batch.collisions[i, c] == ref.collisions


def test_an_axis_aligned_arena_gives_the_same_records_with_or_without_a_slanted_one_beside_it():
    rng = np.random.default_rng(4)
    trees = ramped_half_and_half(rng, 20)
    grid = random_arena(rng)
    alone = Evaluator(cache_size=0).evaluate(trees, [grid])
    beside = Evaluator(cache_size=0).evaluate(trees, [grid, _slanted_arena(rng)])
    assert np.array_equal(alone.fitness[:, 0], beside.fitness[:, 0])
    assert np.array_equal(alone.final_position[:, 0], beside.final_position[:, 0])
    assert np.array_equal(alone.collisions[:, 0], beside.collisions[:, 0])


def test_only_a_batch_with_a_slanted_wall_gets_the_slanted_build():
    rng = np.random.default_rng(2)
    grids = pack_arenas([random_arena(rng) for _ in range(3)])
    index = index_segments(grids, ray_reach=CFG.sensor_range, disc_reach=CFG.radius)
    assert index.slanted() is None
    mixed = pack_arenas([random_arena(rng), _slanted_arena(rng, 3)])
    index = index_segments(mixed, ray_reach=CFG.sensor_range, disc_reach=CFG.radius)
    slanted = index.slanted()
    assert slanted is not None
    per_arena = index.bins**2 + 1
    assert slanted.hit_ptr[per_arena] == 0  # the grid arena lists no slanted wall anywhere
    assert slanted.hit_ptr[2 * per_arena] - slanted.hit_ptr[2 * per_arena - 1] == 3


def test_split_segments_keeps_the_slanted_walls_as_given_in_their_order():
    segments = np.array([[0.1, 0.1, 0.4, 0.5], [0.2, 0.3, 0.8, 0.3], [0.9, 0.1, 0.6, 0.2]])
    horizontal, vertical, slanted = split_segments(segments)
    assert horizontal.tolist() == [[0.3, 0.2, 0.8]]
    assert vertical.shape == (0, 3)
    assert slanted.tolist() == [[0.1, 0.1, 0.4, 0.5], [0.9, 0.1, 0.6, 0.2]]


def _index_of(seed: int, bins: int):
    rng = np.random.default_rng(seed)
    pack = pack_arenas([_slanted_arena(rng, int(rng.integers(1, 10))) for _ in range(3)])
    index = index_segments(pack, ray_reach=CFG.sensor_range, disc_reach=CFG.radius, bins=bins)
    return rng, pack, index


def _points(rng, pack, a: int, n: int) -> np.ndarray:
    """Points on and right around arena ``a``'s slanted walls, anywhere, and outside it."""
    seg = pack.sseg[pack.s_ptr[a] : pack.s_ptr[a + 1]]
    u = rng.random((len(seg), 1))
    on = seg[:, :2] + u * (seg[:, 2:] - seg[:, :2])
    near = on + rng.uniform(-0.03, 0.03, on.shape)
    return np.concatenate([on, near, rng.random((n, 2)), rng.uniform(-0.2, 1.2, (n, 2))])


@settings(max_examples=20, deadline=None)
@given(seed=st.integers(0, 2**31 - 1), bins=st.sampled_from([1, 3, 8]))
def test_every_ray_finds_the_same_nearest_slanted_wall_through_the_index(seed, bins):
    rng, pack, index = _index_of(seed, bins)
    slanted = index.slanted()
    headings = np.concatenate([rng.uniform(-math.pi, math.pi, 30), np.arange(8) * math.pi / 4])
    for a in range(len(pack.starts)):
        s0, s1 = pack.s_ptr[a], pack.s_ptr[a + 1]
        for x, y in _points(rng, pack, a, 30):
            cell = a * (bins**2 + 1) + _bin_of(x, y, index.box, a, bins)
            for th in rng.choice(headings, 4):
                dx, dy = math.cos(th), math.sin(th)
                full = _cast_slanted(x, y, dx, dy, pack.sseg, s0, s1, CFG.sensor_range)
                r0, r1 = slanted.ray_ptr[cell], slanted.ray_ptr[cell + 1]
                culled = _cast_slanted(x, y, dx, dy, slanted.ray, r0, r1, CFG.sensor_range)
                assert full == culled, (a, x, y, th)


@settings(max_examples=20, deadline=None)
@given(seed=st.integers(0, 2**31 - 1), bins=st.sampled_from([1, 3, 8]))
def test_every_disc_test_against_slanted_walls_gives_the_same_answer_through_the_index(seed, bins):
    rng, pack, index = _index_of(seed, bins)
    slanted = index.slanted()
    hits = 0
    for a in range(len(pack.starts)):
        s0, s1 = pack.s_ptr[a], pack.s_ptr[a + 1]
        for x, y in _points(rng, pack, a, 30):
            cell = a * (bins**2 + 1) + _bin_of(x, y, index.box, a, bins)
            full = _near_slanted(x, y, pack.sseg, s0, s1, CFG.radius)
            h0, h1 = slanted.hit_ptr[cell], slanted.hit_ptr[cell + 1]
            assert full == _near_slanted(x, y, slanted.hit, h0, h1, CFG.radius), (a, x, y)
            hits += full
    assert hits > 0


def test_the_environment_stops_at_a_45_degree_wall_where_the_kernel_does():
    wall = (0.5625, 0.3125, 0.875, 0.625)  # y = x - 0.25
    arena = SimpleNamespace(
        segments=np.array([*FRAME, wall]), start=np.array([0.505, 0.5]), target=np.array([0.2, 0.8])
    )
    env = NavigationEnv(arena=arena)
    env.reset()
    path, blocked = [], 0
    for _ in range(30):
        _, _, _, _, info = env.step(np.zeros(1))
        path.append(env._pose.copy())
        blocked += info["collided"]
    ops, vals = as_arrays(STRAIGHT)
    kernel = kernel_episode(ops, vals, arena.segments, arena.start, arena.target, steps=30)
    assert np.array_equal(np.array(path), kernel.poses[1:])
    assert blocked == kernel.collisions == 9
