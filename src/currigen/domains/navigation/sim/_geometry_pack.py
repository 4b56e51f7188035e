"""Packs arenas into flat axis-aligned segment arrays, and indexes them by bin for the kernels."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from currigen.domains.navigation.sim._batch_args import Geometry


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

    def geometry(self, pack: ArenaPack) -> Geometry:
        """The batch kernel's :class:`Geometry` of ``pack``, whose index this is."""
        return Geometry(
            bins=self.bins,
            box=self.box,
            ray_h=self.ray_h,
            ray_h_ptr=self.ray_h_ptr,
            ray_v=self.ray_v,
            ray_v_ptr=self.ray_v_ptr,
            hit_h=self.hit_h,
            hit_h_ptr=self.hit_h_ptr,
            hit_v=self.hit_v,
            hit_v_ptr=self.hit_v_ptr,
            starts=pack.starts,
            targets=pack.targets,
        )


def _rect_gaps(rows: np.ndarray, horizontal: bool, rects: tuple[np.ndarray, ...]) -> np.ndarray:
    """``(B, S)`` Euclidean distances from each of ``S`` axis-aligned rows to each of ``B``
    rectangles ``(x0, x1, y0, y1)`` (four ``(B, 1)`` arrays)."""
    x0, x1, y0, y1 = rects
    fixed, lo, hi = rows[:, 0], rows[:, 1], rows[:, 2]
    if horizontal:  # y = fixed, x in [lo, hi]
        gx = np.maximum(0.0, np.maximum(x0 - hi, lo - x1))
        gy = np.maximum(0.0, np.maximum(y0 - fixed, fixed - y1))
    else:  # x = fixed, y in [lo, hi]
        gy = np.maximum(0.0, np.maximum(y0 - hi, lo - y1))
        gx = np.maximum(0.0, np.maximum(x0 - fixed, fixed - x1))
    return np.hypot(gx, gy)


def _listed(rows: np.ndarray, masks: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The rows each mask row keeps, one list after the other, and the length of each list."""
    _, which = np.nonzero(masks)  # row-major: list by list, rows in their original order
    return rows[which], masks.sum(axis=1)


def index_segments(
    pack: ArenaPack, *, ray_reach: float, disc_reach: float, bins: int = BINS
) -> SegmentIndex:
    """Builds the :class:`SegmentIndex` of ``pack`` for rays up to ``ray_reach`` metres long
    and a disc of radius ``disc_reach``."""
    n_arenas = len(pack.starts)
    box = np.empty((n_arenas, 4))
    lists: dict[str, tuple[list, list]] = {
        k: ([], []) for k in ("ray_h", "ray_v", "hit_h", "hit_v")
    }
    by, bx = np.divmod(np.arange(bins * bins), bins)
    for a in range(n_arenas):
        h = pack.hseg[pack.h_ptr[a] : pack.h_ptr[a + 1]]
        v = pack.vseg[pack.v_ptr[a] : pack.v_ptr[a + 1]]
        xs = np.concatenate([v[:, 0], h[:, 1], h[:, 2], pack.starts[a, :1], pack.targets[a, :1]])
        ys = np.concatenate([h[:, 0], v[:, 1], v[:, 2], pack.starts[a, 1:], pack.targets[a, 1:]])
        lo_x, lo_y = float(xs.min()), float(ys.min())
        width = max(float(xs.max()) - lo_x, 1e-9)
        height = max(float(ys.max()) - lo_y, 1e-9)
        box[a] = (lo_x, lo_y, bins / width, bins / height)
        cell_w, cell_h = width / bins, height / bins
        rects = tuple(
            r[:, None]
            for r in (
                lo_x + bx * cell_w - _SLACK,
                lo_x + (bx + 1) * cell_w + _SLACK,
                lo_y + by * cell_h - _SLACK,
                lo_y + (by + 1) * cell_h + _SLACK,
            )
        )
        x0, x1, y0, y1 = rects
        gap_h = _rect_gaps(h, True, rects)
        gap_v = _rect_gaps(v, False, rects)
        near_h = gap_h <= ray_reach + _SLACK
        near_v = gap_v <= ray_reach + _SLACK
        every_h = np.ones((1, len(h)), dtype=bool)  # the last bin, for a position outside the box
        every_v = np.ones((1, len(v)), dtype=bool)
        # A ray going up (dy > 0) can only hit rows at or above the robot, so at or above the
        # bottom of its bin (side 0); going down, rows at or below its top (side 1). Likewise
        # right and left for the vertical rows. Lists are stored bin by bin, side 0 then 1.
        up = np.concatenate([near_h & (h[:, 0] >= y0), every_h])
        down = np.concatenate([near_h & (h[:, 0] <= y1), every_h])
        right = np.concatenate([near_v & (v[:, 0] >= x0), every_v])
        left = np.concatenate([near_v & (v[:, 0] <= x1), every_v])
        masks = {
            "ray_h": np.stack([up, down], axis=1).reshape(-1, len(h)),
            "ray_v": np.stack([right, left], axis=1).reshape(-1, len(v)),
            "hit_h": np.concatenate([gap_h <= disc_reach + _SLACK, every_h]),
            "hit_v": np.concatenate([gap_v <= disc_reach + _SLACK, every_v]),
        }
        for key, mask in masks.items():
            rows, counts = _listed(h if key.endswith("_h") else v, mask)
            lists[key][0].append(rows)
            lists[key][1].append(counts)

    def packed(key: str) -> tuple[np.ndarray, np.ndarray]:
        parts, counts = lists[key]
        rows = np.concatenate(parts).reshape(-1, 3) if parts else np.zeros((0, 3))
        lengths = np.concatenate(counts) if counts else np.zeros(0, dtype=np.int64)
        ptr = np.concatenate([[0], np.cumsum(lengths)]).astype(np.int64)
        return np.ascontiguousarray(rows), ptr

    (ray_h, ray_h_ptr), (ray_v, ray_v_ptr) = packed("ray_h"), packed("ray_v")
    (hit_h, hit_h_ptr), (hit_v, hit_v_ptr) = packed("hit_h"), packed("hit_v")
    return SegmentIndex(
        bins=bins,
        box=box,
        ray_h=ray_h,
        ray_h_ptr=ray_h_ptr,
        ray_v=ray_v,
        ray_v_ptr=ray_v_ptr,
        hit_h=hit_h,
        hit_h_ptr=hit_h_ptr,
        hit_v=hit_v,
        hit_v_ptr=hit_v_ptr,
    )
