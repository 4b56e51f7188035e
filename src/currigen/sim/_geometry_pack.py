"""Packs arenas into flat axis-aligned segment arrays, and indexes them by bin for the kernels."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class ArenaPack:
    """Flat geometry of several arenas.

    Attributes:
        hseg: ``(H, 3)`` horizontal segments ``(y, x_lo, x_hi)``.
        h_ptr: ``(A+1,)`` arena a owns ``hseg[h_ptr[a]:h_ptr[a+1]]``.
        vseg: ``(V, 3)`` vertical segments ``(x, y_lo, y_hi)``.
        v_ptr: ``(A+1,)`` offsets into ``vseg``.
        starts, targets: ``(A, 2)`` in metres.
    """

    hseg: np.ndarray
    h_ptr: np.ndarray
    vseg: np.ndarray
    v_ptr: np.ndarray
    starts: np.ndarray
    targets: np.ndarray


def split_segments(segments: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Splits ``(n, 4)`` axis-aligned segments into horizontal and vertical rows.

    Raises:
        ValueError: A segment is neither horizontal nor vertical.
    """
    seg = np.asarray(segments, dtype=np.float64).reshape(-1, 4)
    horizontal = seg[:, 1] == seg[:, 3]
    vertical = (seg[:, 0] == seg[:, 2]) & ~horizontal
    if not (horizontal | vertical).all():
        bad = seg[~(horizontal | vertical)][0]
        raise ValueError(
            f"segment {bad.tolist()} is not axis-aligned; the kernels need walls "
            "parallel to the frame"
        )
    h = seg[horizontal]
    v = seg[vertical]
    hrows = np.column_stack([h[:, 1], np.minimum(h[:, 0], h[:, 2]), np.maximum(h[:, 0], h[:, 2])])
    vrows = np.column_stack([v[:, 0], np.minimum(v[:, 1], v[:, 3]), np.maximum(v[:, 1], v[:, 3])])
    return hrows.reshape(-1, 3), vrows.reshape(-1, 3)


def pack_arenas(arenas: Sequence) -> ArenaPack:
    """Packs objects with ``segments``, ``start`` and ``target`` (e.g. ``Arena``)."""
    hs, vs = [], []
    h_ptr = [0]
    v_ptr = [0]
    for arena in arenas:
        h, v = split_segments(arena.segments)
        hs.append(h)
        vs.append(v)
        h_ptr.append(h_ptr[-1] + len(h))
        v_ptr.append(v_ptr[-1] + len(v))
    return ArenaPack(
        hseg=np.ascontiguousarray(np.concatenate(hs) if hs else np.zeros((0, 3))),
        h_ptr=np.array(h_ptr, dtype=np.int64),
        vseg=np.ascontiguousarray(np.concatenate(vs) if vs else np.zeros((0, 3))),
        v_ptr=np.array(v_ptr, dtype=np.int64),
        starts=np.array([a.start for a in arenas], dtype=np.float64).reshape(-1, 2),
        targets=np.array([a.target for a in arenas], dtype=np.float64).reshape(-1, 2),
    )


#: Bins per side of the grid over which the kernels look up the segments near the robot.
BINS = 8

# Slack added to every reach and side test when the lists are built, so that no rounding in
# the kernel's bin lookup (a position a hair outside its bin) can leave out a segment it
# could hit. Far larger than any rounding error, far smaller than a cell.
_SLACK = 1e-6


@dataclass(frozen=True)
class SegmentIndex:
    """For each arena and each bin of a grid laid over it, the segments that matter there.

    The kernels cast rays only against the segments that a ray shorter than the sensor range
    can hit from somewhere in the robot's bin, on the side the ray points to, and test the
    disc only against those within its radius of the bin. Every other segment is out of
    reach, so the nearest hit, and with it every result, is exactly the same as against all
    segments (the minimum does not depend on the order, and a segment out of reach never
    hits). A position outside the arena's bounding box uses the last bin, which lists every
    segment.

    Attributes:
        bins: Bins per side; arena ``a`` has ``bins * bins + 1`` bins (the last: everything).
        box: ``(A, 4)`` per arena: lowest x and y, and bins per metre along x and y.
        ray_h, ray_v: Horizontal ``(y, x_lo, x_hi)`` and vertical ``(x, y_lo, y_hi)`` rows.
            For arena ``a``, bin ``b`` and side ``s`` (0: the ray goes up, or right; 1: down,
            or left), the rows are ``ray_h[ray_h_ptr[i]:ray_h_ptr[i + 1]]`` with
            ``i = (a * (bins * bins + 1) + b) * 2 + s``, likewise for ``ray_v``.
        hit_h, hit_v: The rows within the disc's reach of bin ``b``: ``hit_h[hit_h_ptr[i]:
            hit_h_ptr[i + 1]]`` with ``i = a * (bins * bins + 1) + b``.
        ray_reach, disc_reach: The sensor range and disc radius the lists were built for.
    """

    bins: int
    box: np.ndarray
    ray_h: np.ndarray
    ray_h_ptr: np.ndarray
    ray_v: np.ndarray
    ray_v_ptr: np.ndarray
    hit_h: np.ndarray
    hit_h_ptr: np.ndarray
    hit_v: np.ndarray
    hit_v_ptr: np.ndarray
    ray_reach: float
    disc_reach: float

    def kernel_arrays(self) -> tuple:
        """The arguments the batch kernel takes for the geometry, in its order."""
        return (self.bins, self.box, self.ray_h, self.ray_h_ptr, self.ray_v, self.ray_v_ptr,
                self.hit_h, self.hit_h_ptr, self.hit_v, self.hit_v_ptr)  # fmt: skip


def _rect_gap(rows: np.ndarray, horizontal: bool, rect: tuple[float, float, float, float]):
    """Euclidean distance from each axis-aligned row to the rectangle ``(x0, x1, y0, y1)``."""
    x0, x1, y0, y1 = rect
    fixed, lo, hi = rows[:, 0], rows[:, 1], rows[:, 2]
    if horizontal:  # y = fixed, x in [lo, hi]
        gx = np.maximum.reduce([np.zeros(len(rows)), x0 - hi, lo - x1])
        gy = np.maximum.reduce([np.zeros(len(rows)), y0 - fixed, fixed - y1])
    else:  # x = fixed, y in [lo, hi]
        gy = np.maximum.reduce([np.zeros(len(rows)), y0 - hi, lo - y1])
        gx = np.maximum.reduce([np.zeros(len(rows)), x0 - fixed, fixed - x1])
    return np.hypot(gx, gy)


def index_segments(
    pack: ArenaPack, *, ray_reach: float, disc_reach: float, bins: int = BINS
) -> SegmentIndex:
    """Builds the :class:`SegmentIndex` of ``pack`` for rays up to ``ray_reach`` metres long
    and a disc of radius ``disc_reach``."""
    n_arenas = len(pack.starts)
    box = np.empty((n_arenas, 4))
    ray_h, ray_v, hit_h, hit_v = [], [], [], []
    ray_h_ptr, ray_v_ptr, hit_h_ptr, hit_v_ptr = [0], [0], [0], [0]

    def add(out: list, ptr: list, rows: np.ndarray) -> None:
        out.append(rows)
        ptr.append(ptr[-1] + len(rows))

    for a in range(n_arenas):
        h = pack.hseg[pack.h_ptr[a] : pack.h_ptr[a + 1]]
        v = pack.vseg[pack.v_ptr[a] : pack.v_ptr[a + 1]]
        xs = np.concatenate([v[:, 0], h[:, 1], h[:, 2], pack.starts[a, :1], pack.targets[a, :1]])
        ys = np.concatenate([h[:, 0], v[:, 1], v[:, 2], pack.starts[a, 1:], pack.targets[a, 1:]])
        lo_x, lo_y = float(xs.min()), float(ys.min())
        width = max(float(xs.max()) - lo_x, 1e-9)
        height = max(float(ys.max()) - lo_y, 1e-9)
        box[a] = (lo_x, lo_y, bins / width, bins / height)
        for b in range(bins * bins):
            by, bx = divmod(b, bins)
            cell_w, cell_h = width / bins, height / bins
            rect = (lo_x + bx * cell_w - _SLACK, lo_x + (bx + 1) * cell_w + _SLACK,
                    lo_y + by * cell_h - _SLACK, lo_y + (by + 1) * cell_h + _SLACK)  # fmt: skip
            near_h = _rect_gap(h, True, rect) <= ray_reach + _SLACK
            near_v = _rect_gap(v, False, rect) <= ray_reach + _SLACK
            # A ray going up (dy > 0) can only hit rows at or above the robot, so at or above
            # the bottom of its bin; likewise for the other three sides.
            add(ray_h, ray_h_ptr, h[near_h & (h[:, 0] >= rect[2])])
            add(ray_h, ray_h_ptr, h[near_h & (h[:, 0] <= rect[3])])
            add(ray_v, ray_v_ptr, v[near_v & (v[:, 0] >= rect[0])])
            add(ray_v, ray_v_ptr, v[near_v & (v[:, 0] <= rect[1])])
            add(hit_h, hit_h_ptr, h[_rect_gap(h, True, rect) <= disc_reach + _SLACK])
            add(hit_v, hit_v_ptr, v[_rect_gap(v, False, rect) <= disc_reach + _SLACK])
        # The last bin, for a position outside the box: every segment, on both sides.
        for _ in range(2):
            add(ray_h, ray_h_ptr, h)
            add(ray_v, ray_v_ptr, v)
        add(hit_h, hit_h_ptr, h)
        add(hit_v, hit_v_ptr, v)

    def rows(parts: list) -> np.ndarray:
        return np.ascontiguousarray(
            np.concatenate(parts).reshape(-1, 3) if parts else np.zeros((0, 3))
        )

    def ptr(values: list) -> np.ndarray:
        return np.array(values, dtype=np.int64)

    return SegmentIndex(
        bins=bins, box=box, ray_h=rows(ray_h), ray_h_ptr=ptr(ray_h_ptr), ray_v=rows(ray_v),
        ray_v_ptr=ptr(ray_v_ptr), hit_h=rows(hit_h), hit_h_ptr=ptr(hit_h_ptr),
        hit_v=rows(hit_v), hit_v_ptr=ptr(hit_v_ptr), ray_reach=float(ray_reach),
        disc_reach=float(disc_reach),
    )  # fmt: skip
