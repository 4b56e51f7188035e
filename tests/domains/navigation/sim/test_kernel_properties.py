"""Property: evolved-style random policies in random valid arenas never pass through a wall."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from currigen.domains.navigation.arena import random_arena
from currigen.domains.navigation.sim import evaluate_trees
from currigen.gp import ramped_half_and_half

RADIUS = 0.02


def _crosses(p, q, seg) -> bool:
    """True if the open path p->q properly crosses the segment (x1, y1, x2, y2)."""
    (x1, y1, x2, y2) = seg

    def orient(ax, ay, bx, by, cx, cy):
        return np.sign((bx - ax) * (cy - ay) - (by - ay) * (cx - ax))

    d1 = orient(x1, y1, x2, y2, *p)
    d2 = orient(x1, y1, x2, y2, *q)
    d3 = orient(*p, *q, x1, y1)
    d4 = orient(*p, *q, x2, y2)
    return d1 * d2 < 0 and d3 * d4 < 0


def _distance_to_segment(points: np.ndarray, seg) -> np.ndarray:
    a = np.array(seg[:2])
    b = np.array(seg[2:])
    ab = b - a
    t = np.clip(((points - a) @ ab) / (ab @ ab), 0.0, 1.0)
    closest = a + t[:, None] * ab
    return np.linalg.norm(points - closest, axis=1)


@settings(max_examples=15, deadline=None)
@given(st.integers(0, 2**32 - 1))
def test_random_trees_in_random_arenas_never_cross_or_touch_a_wall(seed):
    rng = np.random.default_rng(seed)
    arenas = [random_arena(rng) for _ in range(2)]
    trees = ramped_half_and_half(rng, 6)
    batch = evaluate_trees(trees, arenas, trajectories=True)
    for c, arena in enumerate(arenas):
        for i in range(len(trees)):
            path = batch.trajectories[i, c, :, :2]
            for seg in arena.segments:
                # Never within r of a wall (the start is a free cell centre, 1/30 m away).
                assert _distance_to_segment(path, seg).min() > RADIUS - 1e-12
                moved = np.flatnonzero(np.any(path[1:] != path[:-1], axis=1))
                for k in moved:
                    assert not _crosses(path[k], path[k + 1], seg)
