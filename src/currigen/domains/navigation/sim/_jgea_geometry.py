"""jsdynsym's plane geometry, operation for operation (design §8).

Why a port and not textbook geometry: the authors' simulator decides rays, distances and
collisions with these exact formulas (``geometry/Line.java``, ``Point.java``, ``Segment.java``,
``Semiline.java`` of FrancescoRusin/jsdynsym @ 77962c1a), and some of their quirks change what
the robot does. A ray whose direction lies beyond ±π can miss a wall straight ahead, depending
on the last bit of an ``atan2``; parallel lines are found by ``a1 / a2 == b1 / b2``, which
misses the axis-aligned cases, so their intercept comes out as an infinity or a NaN. The
functions here keep every such step, in Java's order, so that the kernel decides as Java does.

A line is ``(a, b, c)`` with ``a·x + b·y + c = 0`` as ``Line.from`` builds it. A segment is a
row of :func:`segment_table`: its two points in their given order (the order matters to the
last bit), its line, its bounding box and the direction of its normal.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from currigen.domains.navigation.sim._jgea_math import (
    java_atan2,
    java_max,
    java_min,
    java_rem,
    java_same,
)

# Columns of a segment table row.
X1, Y1, X2, Y2, LA, LB, LC, XMIN, XMAX, YMIN, YMAX, NCOS, NSIN, POINT = range(14)
N_COLUMNS = 14

_TWO_PI = 2.0 * math.pi
_HALF_PI = math.pi / 2.0


@numba.njit(cache=True, error_model="numpy", inline="always")
def line_from(x1, y1, x2, y2):
    """``Line.from(p1, p2)``: ``(a, b, c)``; vertical and horizontal lines are special."""
    if x1 == x2:
        return 1.0, 0.0, -x1
    if y1 == y2:
        return 0.0, 1.0, -y1
    dx = x2 - x1
    dy = y2 - y1
    return 1.0 / dx, -1.0 / dy, -x1 / dx + y1 / dy


@numba.njit(cache=True, error_model="numpy", inline="always")
def line_segment_point(a, b, c, seg, s):
    """``Line.interception(Segment)``: ``(found, x, y)`` where line ``(a, b, c)`` meets segment
    ``seg[s]``, tested against the segment's bounding box as Java does (NaN passes)."""
    la = seg[s, LA]
    lb = seg[s, LB]
    lc = seg[s, LC]
    if java_same(la, a) and java_same(lb, b) and java_same(lc, c):
        return False, 0.0, 0.0
    if a / la == b / lb:
        return False, 0.0, 0.0
    d = a * lb - la * b
    x = (b * lc - lb * c) / d
    y = (c * la - lc * a) / d
    if x < seg[s, XMIN] or x > seg[s, XMAX] or y < seg[s, YMIN] or y > seg[s, YMAX]:
        return False, 0.0, 0.0
    return True, x, y


@numba.njit(cache=True, error_model="numpy", inline="always")
def magnitude(x, y):
    """``Point.magnitude``."""
    return math.sqrt(x * x + y * y)


@numba.njit(cache=True, error_model="numpy", inline="always")
def point_segment_distance(px, py, seg, s):
    """``Point.distance(Segment)``: the least of the distances to the foot of the normal (if it
    falls on the segment) and to both end points; NaN if any is NaN."""
    a, b, c = line_from(px, py, px + seg[s, NCOS], py + seg[s, NSIN])
    found, fx, fy = line_segment_point(a, b, c, seg, s)
    foot = magnitude(fx - px, fy - py) if found else math.inf
    d1 = magnitude(px - seg[s, X1], py - seg[s, Y1])
    d2 = magnitude(px - seg[s, X2], py - seg[s, Y2])
    return java_min(java_min(foot, d1), d2)


@numba.njit(cache=True, error_model="numpy", inline="always")
def ray_hit(px, py, angle, ray_cos, ray_sin, ray_a, ray_b, ray_c, seg, s):
    """``Semiline(p, angle).interception(seg[s])`` and the distance to it: ``(found, dist)``.

    ``(ray_a, ray_b, ray_c)`` is ``Line.from(p, angle)`` and ``ray_cos, ray_sin`` the
    direction it was built from. A point found on the line counts only if
    ``|(atan2 - angle) % 2π| <= π/2``: Java's test for "ahead", which for an angle beyond ±π
    depends on which side of a multiple of 2π the difference rounds to, and which turns away
    hits just across the ±π cut. A point more than 120° away from the ray's direction fails
    that test whatever the rounding, so it is turned away without the ``atan2``.
    """
    found, hx, hy = line_segment_point(ray_a, ray_b, ray_c, seg, s)
    if not found:
        return False, 0.0
    vx = hx - px
    vy = hy - py
    if vx * ray_cos + vy * ray_sin < -0.5 * magnitude(vx, vy):
        return False, 0.0
    if abs(java_rem(java_atan2(vy, vx) - angle, _TWO_PI)) > _HALF_PI:
        return False, 0.0
    return True, magnitude(vx, vy)


@numba.njit(cache=True, error_model="numpy", inline="always")
def box_gap(px, py, seg, s):
    """How far ``(px, py)`` lies outside the bounding box of ``seg[s]`` along x or y,
    whichever is more (0 inside): a lower bound of its distance to any point of the
    segment."""
    return max(seg[s, XMIN] - px, px - seg[s, XMAX], seg[s, YMIN] - py, py - seg[s, YMAX], 0.0)


@numba.njit(cache=True, error_model="numpy", inline="always")
def _unit_contains(v):
    return v >= 0.0 and v <= 1.0


@numba.njit(cache=True, error_model="numpy", inline="always")
def path_crosses(seg, s, qx1, qy1, qx2, qy2):
    """``seg[s].intersect(Segment(q1, q2))`` (``Segment.intersect``, with its parallel case)."""
    v1x = seg[s, X2] - seg[s, X1]
    v1y = seg[s, Y2] - seg[s, Y1]
    v2x = qx2 - qx1
    v2y = qy2 - qy1
    if magnitude(v1x, v1y) == 0.0 or magnitude(v2x, v2y) == 0.0:
        return False
    det = v1y * v2x - v1x * v2y
    if det == 0.0:
        to_q2 = java_atan2(qy2 - seg[s, Y1], qx2 - seg[s, X1])
        if abs(to_q2) != abs(java_atan2(v1y, v1x)):
            return False
        if (v1x > 0.0) == (qx2 > seg[s, X2]):
            return _unit_contains((qx2 - seg[s, X1]) / v1x)
        return _unit_contains((seg[s, X2] - qx1) / v2x)
    dx = qx1 - seg[s, X1]
    dy = qy1 - seg[s, Y1]
    return _unit_contains((dy * v2x - dx * v2y) / det) and _unit_contains(
        (dy * v1x - dx * v1y) / det
    )


@numba.njit(cache=True, error_model="numpy")
def segment_table(points):
    """The per-segment values the kernel reuses every step.

    Args:
        points: ``(n, 4)`` rows ``x1, y1, x2, y2`` in metres (JGEA coordinates).

    Returns:
        ``(n, 14)`` rows: the points, ``Line.from(s)``, the bounding box (``Math.min/max`` of
        the coordinates), ``cos, sin`` of the normal's direction ``s.direction() + π/2``,
        exactly as ``Point.distance(Segment)`` computes them, and 1.0 if both points are the
        same (a segment of no length, whose distances can come out NaN), else 0.0.
    """
    n = points.shape[0]
    out = np.empty((n, N_COLUMNS))
    for s in range(n):
        x1, y1, x2, y2 = points[s, 0], points[s, 1], points[s, 2], points[s, 3]
        out[s, X1] = x1
        out[s, Y1] = y1
        out[s, X2] = x2
        out[s, Y2] = y2
        a, b, c = line_from(x1, y1, x2, y2)
        out[s, LA] = a
        out[s, LB] = b
        out[s, LC] = c
        out[s, XMIN] = java_min(x1, x2)
        out[s, XMAX] = java_max(x1, x2)
        out[s, YMIN] = java_min(y1, y2)
        out[s, YMAX] = java_max(y1, y2)
        normal = java_atan2(y2 - y1, x2 - x1) + _HALF_PI
        out[s, NCOS] = math.cos(normal)
        out[s, NSIN] = math.sin(normal)
        out[s, POINT] = 1.0 if x1 == x2 and y1 == y2 else 0.0
    return out
