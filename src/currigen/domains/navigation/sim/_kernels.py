"""Sensor and motion primitives of the numba kernels (design §3, §5b; docs/architecture.md).

Why numba: a paper-sized run is 216 M robot steps, each casting 5 rays against the walls and
testing one collision. These functions are inlined into the batch kernel
(:mod:`currigen.domains.navigation.sim._episodes`) and also serve the Gymnasium environment.

Most walls are axis-aligned, which makes ray casting and the collision test a few
multiplications per segment. Segments are split per arena into horizontal rows
``(y, x_lo, x_hi)``, vertical rows ``(x, y_lo, y_hi)`` and slanted rows ``(x1, y1, x2, y2)``,
which take the general tests (:func:`_cast_slanted`, :func:`_near_slanted`) with the
reference's expressions. The batch kernel passes these functions only the rows near the robot
(:class:`~currigen.domains.navigation.sim._geometry_pack.SegmentIndex`, looked up by
:func:`_bin_of`).
"""

from __future__ import annotations

import math

import numba
import numpy as np

#: Ray directions relative to the heading, in radians.
RAY_ANGLES = np.array([-math.pi / 2, -math.pi / 4, 0.0, math.pi / 4, math.pi / 2])
# Rays are the heading direction rotated by each offset (one sin/cos per step, not per ray).
RAY_COS = np.array([math.cos(a) for a in RAY_ANGLES])
RAY_SIN = np.array([math.sin(a) for a in RAY_ANGLES])

N_READINGS = 7
HISTORY = 5  # o(k-4) .. o(k)


@numba.njit(cache=True, error_model="numpy", inline="always")
def _cast(px, py, dx, dy, hseg, h0, h1, vseg, v0, v1, cap):
    """Distance along the unit ray (dx, dy) from (px, py) to the nearest segment, capped.

    Branch-free: every segment's hit distance is computed and kept by a select, because
    whether a wall is ahead of the ray is a coin flip the branch predictor keeps losing.
    The row index is unsigned, so numba leaves out its negative-index wraparound on every
    access (1.02x per robot-step, ``docs/reproduction/bench/README.md``).
    """
    best = cap
    if dy != 0.0:
        for s in range(np.uint64(h0), np.uint64(h1)):
            t = (hseg[s, 0] - py) / dy
            x = px + t * dx
            hit = (t >= 0.0) & (t < best) & (hseg[s, 1] <= x) & (x <= hseg[s, 2])
            best = t if hit else best
    if dx != 0.0:
        for s in range(np.uint64(v0), np.uint64(v1)):
            t = (vseg[s, 0] - px) / dx
            y = py + t * dy
            hit = (t >= 0.0) & (t < best) & (vseg[s, 1] <= y) & (y <= vseg[s, 2])
            best = t if hit else best
    return best


@numba.njit(cache=True, error_model="numpy", inline="always")
def _bin_of(x, y, box, a, bins):
    """The bin of ``(x, y)`` in arena ``a``'s grid, or ``bins * bins`` outside its box."""
    fx = (x - box[a, 0]) * box[a, 2]
    fy = (y - box[a, 1]) * box[a, 3]
    if fx >= 0.0 and fy >= 0.0 and fx <= bins and fy <= bins:  # False for NaN too
        return min(int(fy), bins - 1) * bins + min(int(fx), bins - 1)
    return bins * bins


@numba.njit(cache=True, error_model="numpy", inline="always")
def _cast_near(px, py, dx, dy, side0, ray_h, ray_h_ptr, ray_v, ray_v_ptr, cap):
    """:func:`_cast` against the rows a :class:`SegmentIndex` lists for the ray's direction.

    ``side0`` is ``(a * (bins * bins + 1) + bin) * 2`` for arena ``a`` and the robot's bin.
    """
    ih = side0 + (0 if dy > 0.0 else 1)
    iv = side0 + (0 if dx > 0.0 else 1)
    h0, h1 = ray_h_ptr[ih], ray_h_ptr[ih + 1]
    return _cast(px, py, dx, dy, ray_h, h0, h1, ray_v, ray_v_ptr[iv], ray_v_ptr[iv + 1], cap)


@numba.njit(cache=True, error_model="numpy", inline="always")
def _near_segment(along, across, c, lo, hi, radius):
    """True if a point is within ``radius`` of the axis-aligned segment ``lo..hi`` at ``c``.

    ``along`` is the point's coordinate along the segment, ``across`` the other one: for a
    horizontal row ``(y, x_lo, x_hi)`` that is ``(px, py)``, for a vertical row ``(px, py)``
    swapped. Beside a segment the distance is the plain coordinate gap (no squaring), so a robot
    that drives square onto a wall stops exactly where the spec's ``distance <= r`` says.
    """
    gap = across - c
    if not abs(gap) <= radius:  # not "> radius": a NaN gap must not count as near
        return False
    if lo <= along <= hi:
        return True
    beyond = lo - along if along < lo else along - hi
    return math.sqrt(beyond * beyond + gap * gap) <= radius


@numba.njit(cache=True, error_model="numpy", inline="always")
def _collides(px, py, hseg, h0, h1, vseg, v0, v1, radius):
    """True if the point is within ``radius`` of any segment (distance <= r).

    The loops end on their condition, not by returning from inside: inlined into the batch
    kernel, a version that returned early made numba keep a reference count on ``vseg``, an
    atomic call pair every robot-step (``docs/reproduction/bench/README.md``).
    """
    hit = False
    s = h0
    while not hit and s < h1:
        hit = _near_segment(px, py, hseg[s, 0], hseg[s, 1], hseg[s, 2], radius)
        s += 1
    s = v0
    while not hit and s < v1:
        hit = _near_segment(py, px, vseg[s, 0], vseg[s, 1], vseg[s, 2], radius)
        s += 1
    return hit


@numba.njit(cache=True, error_model="numpy", inline="always")
def _cast_slanted(px, py, dx, dy, seg, s0, s1, best):
    """``best`` lowered to the distance along the unit ray to rows ``s0..s1`` of ``seg``.

    The rows are segments at any angle ``x1, y1, x2, y2``. The expressions are those of the
    reference's general case (``_reference.ray_segment_distance``), operand for operand, so
    the distance is the same double: with ``s = (x2 - x1, y2 - y1)``, ``w = (x1, y1) - p``
    and ``den = d x s``, the hit is at ``t = (w x s) / den`` if ``t >= 0`` and
    ``u = (w x d) / den`` lies in [0, 1]. A ray parallel to the segment (``den == 0``) never
    hits it; its quotients are NaN or infinite, which the NumPy error model allows.
    Branch-free, as :func:`_cast`.
    """
    for s in range(np.uint64(s0), np.uint64(s1)):
        x1 = seg[s, 0]
        y1 = seg[s, 1]
        sx = seg[s, 2] - x1
        sy = seg[s, 3] - y1
        den = dx * sy - dy * sx
        wx = x1 - px
        wy = y1 - py
        t = (wx * sy - wy * sx) / den
        u = (wx * dy - wy * dx) / den
        hit = (den != 0.0) & (t >= 0.0) & (t < best) & (u >= 0.0) & (u <= 1.0)
        best = t if hit else best
    return best


@numba.njit(cache=True, error_model="numpy", inline="always")
def _near_slanted(px, py, seg, s0, s1, radius):
    """True if the point is within ``radius`` of any of rows ``s0..s1`` of ``seg``.

    The distance is the reference's (``_reference.point_segment_distance``): project onto the
    segment, clamp the parameter to [0, 1] as Python's ``min(1, max(0, t))`` does, and take
    the square root of the squared gap. The loop ends on its condition, as ``_collides``'s do.
    """
    hit = False
    s = s0
    while not hit and s < s1:
        x1 = seg[s, 0]
        y1 = seg[s, 1]
        sx = seg[s, 2] - x1
        sy = seg[s, 3] - y1
        length2 = sx * sx + sy * sy
        t = 0.0 if length2 == 0.0 else ((px - x1) * sx + (py - y1) * sy) / length2
        t = t if t > 0.0 else 0.0
        t = t if t < 1.0 else 1.0
        ex = px - (x1 + t * sx)
        ey = py - (y1 + t * sy)
        hit = math.sqrt(ex * ex + ey * ey) <= radius
        s += 1
    return hit


@numba.njit(cache=True, error_model="numpy", inline="always")
def _wrap(a):
    return a - 2.0 * math.pi * math.floor((a + math.pi) / (2.0 * math.pi))


@numba.njit(cache=True, error_model="numpy", inline="always")
def _cast_all(px, py, dx, dy, walls, cap):
    """:func:`_cast`, then :func:`_cast_slanted`, against all of one arena's ``walls``
    (its horizontal, vertical and slanted rows, as ``ArenaPack.walls`` gives them)."""
    hseg, vseg, sseg = walls
    d = _cast(px, py, dx, dy, hseg, 0, hseg.shape[0], vseg, 0, vseg.shape[0], cap)
    return _cast_slanted(px, py, dx, dy, sseg, 0, sseg.shape[0], d)


@numba.njit(cache=True, error_model="numpy")
def _observe(x, y, th, tx, ty, walls, cap, out):
    """Writes the 7 normalized readings of one pose into ``out`` (7,)."""
    c = math.cos(th)
    s = math.sin(th)
    for k in range(5):
        dx = c * RAY_COS[k] - s * RAY_SIN[k]
        dy = s * RAY_COS[k] + c * RAY_SIN[k]
        d = _cast_all(x, y, dx, dy, walls, cap)
        out[k] = d / (cap / 2.0) - 1.0
    ddx = tx - x
    ddy = ty - y
    dist = math.sqrt(ddx * ddx + ddy * ddy)
    out[5] = min(dist, cap) / (cap / 2.0) - 1.0
    out[6] = _wrap(math.atan2(ddy, ddx) - th) / math.pi


@numba.njit(cache=True, error_model="numpy", inline="always")
def wheel_speeds(out, v_max):
    """Tree output ``a'`` -> ``(left, right)`` wheel speeds in metres per step."""
    if not math.isfinite(out):
        out = 0.0  # a NaN or infinite tree output drives straight
    return steering_speeds(math.tanh(out), v_max)


@numba.njit(cache=True, error_model="numpy", inline="always")
def steering_speeds(h, v_max):
    """Steering ``h = tanh(a')`` in [-1, 1] -> ``(left, right)`` wheel speeds."""
    return v_max * (1.0 + 2.0 * min(0.0, h)), v_max * (1.0 - 2.0 * max(0.0, h))


@numba.njit(cache=True, error_model="numpy")
def drive(x, y, th, left, right, walls, radius):
    """Moves along the heading unless blocked by one of one arena's ``walls`` (see
    :func:`_cast_all`), then turns.

    Returns:
        ``(x, y, heading, blocked)`` after the step.
    """
    s = (left + right) / 2.0
    nx = x + s * math.cos(th)
    ny = y + s * math.sin(th)
    hseg, vseg, sseg = walls
    blocked = _collides(nx, ny, hseg, 0, hseg.shape[0], vseg, 0, vseg.shape[0], radius)
    blocked = blocked or _near_slanted(nx, ny, sseg, 0, sseg.shape[0], radius)
    if blocked:
        nx = x
        ny = y
    return nx, ny, th + (right - left) / (2.0 * radius), blocked


@numba.njit(cache=True, error_model="numpy")
def observe(x, y, th, tx, ty, walls, cap):
    """The 7 normalized readings of one pose, ``(7,)``, against one arena's ``walls``."""
    out = np.empty(N_READINGS)
    _observe(x, y, th, tx, ty, walls, cap, out)
    return out
