"""The per-row collision test: `_near_segment` and `_collides` decide as the two-loop test did.

The thirteenth session split the collision test into a scalar per-row test and loops that end
on their condition, so that numba keeps no reference counts when it is inlined into the batch
kernel. `_previous_collides` is the test as it was written before (plain Python floats are the
same IEEE doubles), and the points include the cases where a rounding or a NaN would tell the
two apart.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from currigen.domains.navigation.sim._kernels import _collides, _near_segment

RADIUS = 0.05


def _previous_collides(px, py, hseg, vseg, radius):
    for y, lo, hi in hseg:
        ddy = py - y
        if abs(ddy) <= radius:
            if lo <= px <= hi:
                return True
            ddx = lo - px if px < lo else px - hi
            if math.sqrt(ddx * ddx + ddy * ddy) <= radius:
                return True
    for x, lo, hi in vseg:
        ddx = px - x
        if abs(ddx) <= radius:
            if lo <= py <= hi:
                return True
            ddy = lo - py if py < lo else py - hi
            if math.sqrt(ddx * ddx + ddy * ddy) <= radius:
                return True
    return False


def _points(rng, hseg, vseg, n):
    """Random points, plus points exactly r away from every row's line and from its ends."""
    pts = list(rng.uniform(-0.1, 1.1, size=(n, 2)))
    for y, lo, hi in hseg:
        pts += [(lo - RADIUS, y), (hi + RADIUS, y), ((lo + hi) / 2, y + RADIUS), (lo, y - RADIUS)]
    for x, lo, hi in vseg:
        pts += [(x, lo - RADIUS), (x, hi + RADIUS), (x + RADIUS, (lo + hi) / 2), (x - RADIUS, hi)]
    pts += [(math.nan, 0.5), (0.5, math.nan), (math.inf, 0.5), (-math.inf, -math.inf)]
    return pts


@pytest.mark.parametrize("seed", range(5))
def test_collides_decides_every_point_as_the_two_loop_test(seed):
    rng = np.random.default_rng(seed)
    hseg = np.column_stack([rng.uniform(0, 1, 6), rng.uniform(0, 0.5, 6), rng.uniform(0.5, 1, 6)])
    vseg = np.column_stack([rng.uniform(0, 1, 6), rng.uniform(0, 0.5, 6), rng.uniform(0.5, 1, 6)])
    for px, py in _points(rng, hseg, vseg, 3000):
        expected = _previous_collides(px, py, hseg, vseg, RADIUS)
        got = _collides(px, py, hseg, 0, len(hseg), vseg, 0, len(vseg), RADIUS)
        assert got == expected, (px, py)


def test_a_nan_gap_is_never_near():
    assert not _near_segment(0.5, math.nan, 0.5, 0.0, 1.0, RADIUS)
    assert not _near_segment(math.nan, 0.5, 0.5, 0.0, 1.0, RADIUS)


def test_exactly_radius_away_is_near_beside_and_beyond_the_ends():
    assert _near_segment(0.5, 0.5 + 0.25, 0.5, 0.0, 1.0, 0.25)  # beside: the plain gap
    assert _near_segment(1.25, 0.5, 0.5, 0.0, 1.0, 0.25)  # beyond the end, on the line
    assert not _near_segment(1.2, 0.7, 0.5, 0.0, 1.0, 0.25)  # beyond the end, off the line
