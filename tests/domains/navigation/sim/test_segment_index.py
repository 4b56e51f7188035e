"""The segment index: against the culled lists, every ray and collision test gives exactly what
it gives against all of an arena's segments, wherever the robot is and whichever way it looks."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from currigen.domains.navigation.arena import ARENA_KINDS, generate_arena
from currigen.domains.navigation.sim import SimConfig, pack_arenas
from currigen.domains.navigation.sim._geometry_pack import index_segments
from currigen.domains.navigation.sim._kernels import _bin_of, _cast, _cast_near, _collides

CFG = SimConfig()


def _arenas(seed: int, n: int = 3):
    rng = np.random.default_rng(seed)
    kinds = [ARENA_KINDS[int(rng.integers(len(ARENA_KINDS)))] for _ in range(n)]
    return [generate_arena(rng, kind=k, difficulty=float(rng.random())) for k in kinds]


def _ray_both_ways(pack, index, a, x, y, dx, dy):
    """The nearest hit against all segments and against the index lists, as the kernel picks."""
    full = _cast(
        x,
        y,
        dx,
        dy,
        pack.hseg,
        pack.h_ptr[a],
        pack.h_ptr[a + 1],
        pack.vseg,
        pack.v_ptr[a],
        pack.v_ptr[a + 1],
        CFG.sensor_range,
    )
    side0 = (a * (index.bins**2 + 1) + _bin_of(x, y, index.box, a, index.bins)) * 2
    culled = _cast_near(
        x,
        y,
        dx,
        dy,
        side0,
        index.ray_h,
        index.ray_h_ptr,
        index.ray_v,
        index.ray_v_ptr,
        CFG.sensor_range,
    )
    return full, culled


def _hit_both_ways(pack, index, a, x, y):
    full = _collides(x, y, pack.hseg, pack.h_ptr[a], pack.h_ptr[a + 1], pack.vseg,
                     pack.v_ptr[a], pack.v_ptr[a + 1], CFG.radius)  # fmt: skip
    i = a * (index.bins**2 + 1) + _bin_of(x, y, index.box, a, index.bins)
    culled = _collides(
        x,
        y,
        index.hit_h,
        index.hit_h_ptr[i],
        index.hit_h_ptr[i + 1],
        index.hit_v,
        index.hit_v_ptr[i],
        index.hit_v_ptr[i + 1],
        CFG.radius,
    )
    return full, culled


def _positions(rng, n: int, bins: int) -> np.ndarray:
    """Random points, points on bin edges and corners, just off them, and outside the arena."""
    edges = np.arange(bins + 1) / bins
    on_edge = np.column_stack([rng.choice(edges, n), rng.random(n)])
    corners = np.column_stack([rng.choice(edges, n), rng.choice(edges, n)])
    nudged = corners + rng.choice([-1e-12, 0.0, 1e-12], size=(n, 2))
    outside = rng.uniform(-0.2, 1.2, size=(n, 2))
    points = np.concatenate([rng.random((n, 2)), on_edge, on_edge[:, ::-1], nudged, outside])
    return points


@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 2**31 - 1), bins=st.sampled_from([1, 3, 8, 16]))
def test_every_ray_finds_the_same_nearest_hit(seed, bins):
    rng = np.random.default_rng(seed)
    pack = pack_arenas(_arenas(seed))
    index = index_segments(pack, ray_reach=CFG.sensor_range, disc_reach=CFG.radius, bins=bins)
    # Headings include the axis directions, where one of dx and dy is exactly zero.
    headings = np.concatenate([rng.uniform(-math.pi, math.pi, 40), np.arange(8) * math.pi / 4])
    for a in range(len(pack.starts)):
        for x, y in _positions(rng, 40, bins):
            for th in rng.choice(headings, 6):
                dx, dy = math.cos(th), math.sin(th)
                full, culled = _ray_both_ways(pack, index, a, float(x), float(y), dx, dy)
                assert full == culled, (a, x, y, th, full, culled)


@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 2**31 - 1), bins=st.sampled_from([1, 3, 8, 16]))
def test_every_collision_test_gives_the_same_answer(seed, bins):
    rng = np.random.default_rng(seed)
    pack = pack_arenas(_arenas(seed))
    index = index_segments(pack, ray_reach=CFG.sensor_range, disc_reach=CFG.radius, bins=bins)
    hits = 0
    for a in range(len(pack.starts)):
        # Points right around the walls, where the answer changes, and anywhere else.
        h = pack.hseg[pack.h_ptr[a] : pack.h_ptr[a + 1]]
        near = np.column_stack([rng.uniform(h[:, 1] - 0.03, h[:, 2] + 0.03),
                                h[:, 0] + rng.uniform(-0.03, 0.03, len(h))])  # fmt: skip
        for x, y in np.concatenate([near, _positions(rng, 40, bins)]):
            full, culled = _hit_both_ways(pack, index, a, float(x), float(y))
            assert full == culled, (a, x, y)
            hits += full
    assert hits > 0  # the walls were actually touched


def test_a_position_outside_the_arena_is_checked_against_every_segment():
    pack = pack_arenas(_arenas(7, n=1))
    index = index_segments(pack, ray_reach=CFG.sensor_range, disc_reach=CFG.radius)
    every = index.bins**2  # the last bin
    assert _bin_of(-0.5, 0.5, index.box, 0, index.bins) == every
    assert _bin_of(0.5, float("nan"), index.box, 0, index.bins) == every
    n_h = pack.h_ptr[1] - pack.h_ptr[0]
    assert index.ray_h_ptr[every * 2 + 1] - index.ray_h_ptr[every * 2] == n_h
    assert index.hit_h_ptr[every + 1] - index.hit_h_ptr[every] == n_h


def test_the_lists_are_much_shorter_than_the_arena():
    # The point of the index: a ray tests a fraction of the segments, the disc almost none.
    pack = pack_arenas(_arenas(3, n=8))
    index = index_segments(pack, ray_reach=CFG.sensor_range, disc_reach=CFG.radius)
    per_arena = len(pack.hseg) / 8 + len(pack.vseg) / 8
    ray = np.mean(np.diff(index.ray_h_ptr)) + np.mean(np.diff(index.ray_v_ptr))
    disc = np.mean(np.diff(index.hit_h_ptr)) + np.mean(np.diff(index.hit_v_ptr))
    assert ray < 0.6 * per_arena and disc < 0.3 * per_arena, (ray, disc, per_arena)
