"""Packs arenas into flat segment arrays, and indexes them by bin for the kernels."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from currigen.domains.navigation.sim._batch_args import Geometry, Slanted


@dataclass(frozen=True)
class ArenaPack:
    """Flat geometry of several arenas.

    Attributes:
        hseg: ``(H, 3)`` horizontal segments ``(y, x_lo, x_hi)``.
        h_ptr: ``(A+1,)`` arena a owns ``hseg[h_ptr[a]:h_ptr[a+1]]``.
        vseg: ``(V, 3)`` vertical segments ``(x, y_lo, y_hi)``.
        v_ptr: ``(A+1,)`` offsets into ``vseg``.
        sseg: ``(S, 4)`` slanted segments ``(x1, y1, x2, y2)``: neither horizontal nor
            vertical, as the arena gives them.
        s_ptr: ``(A+1,)`` offsets into ``sseg``.
        starts, targets: ``(A, 2)`` in metres.
    """

    hseg: np.ndarray
    h_ptr: np.ndarray
    vseg: np.ndarray
    v_ptr: np.ndarray
    sseg: np.ndarray
    s_ptr: np.ndarray
    starts: np.ndarray
    targets: np.ndarray

    def walls(self, a: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Arena ``a``'s horizontal, vertical and slanted rows."""
        return (
            self.hseg[self.h_ptr[a] : self.h_ptr[a + 1]],
            self.vseg[self.v_ptr[a] : self.v_ptr[a + 1]],
            self.sseg[self.s_ptr[a] : self.s_ptr[a + 1]],
        )


def split_segments(segments: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Splits ``(n, 4)`` segments ``x1, y1, x2, y2`` into horizontal rows ``(y, x_lo, x_hi)``,
    vertical rows ``(x, y_lo, y_hi)`` and the slanted rest, unchanged, each in its given order.

    Axis-aligned walls get rows of their own because their ray and disc tests are a few
    multiplications (and a segment index culls them by side); a wall at any other angle takes
    the general tests (``_kernels._cast_slanted``, ``_near_slanted``).
    """
    seg = np.asarray(segments, dtype=np.float64).reshape(-1, 4)
    horizontal = seg[:, 1] == seg[:, 3]
    vertical = (seg[:, 0] == seg[:, 2]) & ~horizontal
    h = seg[horizontal]
    v = seg[vertical]
    hrows = np.column_stack([h[:, 1], np.minimum(h[:, 0], h[:, 2]), np.maximum(h[:, 0], h[:, 2])])
    vrows = np.column_stack([v[:, 0], np.minimum(v[:, 1], v[:, 3]), np.maximum(v[:, 1], v[:, 3])])
    return hrows.reshape(-1, 3), vrows.reshape(-1, 3), seg[~(horizontal | vertical)]


def _concatenated(parts: list[np.ndarray], width: int) -> tuple[np.ndarray, np.ndarray]:
    """The rows of ``parts`` one after the other, and the offsets of each part."""
    rows = np.concatenate(parts).reshape(-1, width) if parts else np.zeros((0, width))
    ptr = np.zeros(len(parts) + 1, dtype=np.int64)
    np.cumsum([len(part) for part in parts], out=ptr[1:])
    return np.ascontiguousarray(rows), ptr


def pack_arenas(arenas: Sequence) -> ArenaPack:
    """Packs objects with ``segments``, ``start`` and ``target`` (e.g. ``Arena``, or
    ``SegmentArena``, whose walls may lie at any angle)."""
    split = [split_segments(arena.segments) for arena in arenas]
    hseg, h_ptr = _concatenated([h for h, _, _ in split], 3)
    vseg, v_ptr = _concatenated([v for _, v, _ in split], 3)
    sseg, s_ptr = _concatenated([s for _, _, s in split], 4)
    return ArenaPack(
        hseg=hseg,
        h_ptr=h_ptr,
        vseg=vseg,
        v_ptr=v_ptr,
        sseg=sseg,
        s_ptr=s_ptr,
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
    can hit from somewhere in the robot's bin (an axis-aligned one only on the side the ray
    points to), and test the disc only against those within its radius of the bin. Every
    other segment is out of reach, so the nearest hit, and with it every result, is exactly
    the same as against all segments (the minimum does not depend on the order, and a segment
    out of reach never hits). A position outside the arena's bounding box uses the last bin,
    which lists every segment.

    Attributes:
        bins: Bins per side; arena ``a`` has ``bins * bins + 1`` bins (the last: everything).
        box: ``(A, 4)`` per arena: lowest x and y, and bins per metre along x and y.
        ray_h, ray_v: Horizontal ``(y, x_lo, x_hi)`` and vertical ``(x, y_lo, y_hi)`` rows.
            For arena ``a``, bin ``b`` and side ``s`` (0: the ray goes up, or right; 1: down,
            or left), the rows are ``ray_h[ray_h_ptr[i]:ray_h_ptr[i + 1]]`` with
            ``i = (a * (bins * bins + 1) + b) * 2 + s``, likewise for ``ray_v``.
        hit_h, hit_v: The rows within the disc's reach of bin ``b``: ``hit_h[hit_h_ptr[i]:
            hit_h_ptr[i + 1]]`` with ``i = a * (bins * bins + 1) + b``.
        ray_s, hit_s: Slanted rows ``(x1, y1, x2, y2)`` within the rays' and the disc's reach
            of bin ``b``, at ``i = a * (bins * bins + 1) + b`` of ``ray_s_ptr``,
            ``hit_s_ptr`` (empty lists when no arena has one).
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
    ray_s: np.ndarray
    ray_s_ptr: np.ndarray
    hit_s: np.ndarray
    hit_s_ptr: np.ndarray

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

    def slanted(self) -> Slanted | None:
        """The batch kernel's :class:`Slanted` walls, or None when every wall is axis-aligned
        (the kernel then runs a build without the slanted tests)."""
        if len(self.hit_s) == 0:  # the last bin of an arena lists all its slanted rows
            return None
        return Slanted(self.ray_s, self.ray_s_ptr, self.hit_s, self.hit_s_ptr)


def _bin_rects(walls: tuple, start: np.ndarray, target: np.ndarray, bins: int):
    """An arena's box row ``(lowest x, lowest y, bins per metre along x, along y)`` and its
    bins as rectangles ``(x0, x1, y0, y1)`` (four ``(bins * bins, 1)`` arrays, widened by
    the slack), over the box of its walls, start and target."""
    h, v, s = walls
    xs = np.concatenate([v[:, 0], h[:, 1], h[:, 2], s[:, 0], s[:, 2], start[:1], target[:1]])
    ys = np.concatenate([h[:, 0], v[:, 1], v[:, 2], s[:, 1], s[:, 3], start[1:], target[1:]])
    lo_x, lo_y = float(xs.min()), float(ys.min())
    width = max(float(xs.max()) - lo_x, 1e-9)
    height = max(float(ys.max()) - lo_y, 1e-9)
    cell_w, cell_h = width / bins, height / bins
    by, bx = np.divmod(np.arange(bins * bins), bins)
    x0 = lo_x + bx * cell_w - _SLACK
    x1 = lo_x + (bx + 1) * cell_w + _SLACK
    y0 = lo_y + by * cell_h - _SLACK
    y1 = lo_y + (by + 1) * cell_h + _SLACK
    box = (lo_x, lo_y, bins / width, bins / height)
    return box, (x0[:, None], x1[:, None], y0[:, None], y1[:, None])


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


def _slanted_gaps(rows: np.ndarray, rects: tuple[np.ndarray, ...]) -> np.ndarray:
    """``(B, S)`` lower bounds on the distance from each of ``S`` slanted rows to each of
    ``B`` rectangles: the larger of the gap to the segment's bounding box and the distance to
    its line (the segment lies in both, so neither is farther than the segment)."""
    x0, x1, y0, y1 = rects
    ax, ay, bx, by = rows[:, 0], rows[:, 1], rows[:, 2], rows[:, 3]
    gx = np.maximum(0.0, np.maximum(x0 - np.maximum(ax, bx), np.minimum(ax, bx) - x1))
    gy = np.maximum(0.0, np.maximum(y0 - np.maximum(ay, by), np.minimum(ay, by) - y1))
    # Signed distances of the four corners from the line; 0 if they lie on both sides.
    nx, ny = ay - by, bx - ax
    length = np.hypot(nx, ny)
    corners = [((cx - ax) * nx + (cy - ay) * ny) / length for cx in (x0, x1) for cy in (y0, y1)]
    lowest = np.minimum(np.minimum(corners[0], corners[1]), np.minimum(corners[2], corners[3]))
    highest = np.maximum(np.maximum(corners[0], corners[1]), np.maximum(corners[2], corners[3]))
    line = np.where((lowest <= 0.0) & (highest >= 0.0), 0.0, np.minimum(abs(lowest), abs(highest)))
    return np.maximum(np.hypot(gx, gy), line)


def _masks(walls: tuple, rects: tuple, ray_reach: float, disc_reach: float) -> dict:
    """Which rows each bin lists, by list name (see :class:`SegmentIndex`)."""
    h, v, s = walls
    x0, x1, y0, y1 = rects
    gap_h = _rect_gaps(h, True, rects)
    gap_v = _rect_gaps(v, False, rects)
    gap_s = _slanted_gaps(s, rects)
    near_h = gap_h <= ray_reach + _SLACK
    near_v = gap_v <= ray_reach + _SLACK
    # The last bin lists every row, for a position outside the box.
    every_h, every_v, every_s = (np.ones((1, len(rows)), dtype=bool) for rows in walls)
    # A ray going up (dy > 0) can only hit rows at or above the robot, so at or above the
    # bottom of its bin (side 0); going down, rows at or below its top (side 1). Likewise
    # right and left for the vertical rows. Lists are stored bin by bin, side 0 then 1.
    up = np.concatenate([near_h & (h[:, 0] >= y0), every_h])
    down = np.concatenate([near_h & (h[:, 0] <= y1), every_h])
    right = np.concatenate([near_v & (v[:, 0] >= x0), every_v])
    left = np.concatenate([near_v & (v[:, 0] <= x1), every_v])
    return {
        "ray_h": np.stack([up, down], axis=1).reshape(-1, len(h)),
        "ray_v": np.stack([right, left], axis=1).reshape(-1, len(v)),
        "hit_h": np.concatenate([gap_h <= disc_reach + _SLACK, every_h]),
        "hit_v": np.concatenate([gap_v <= disc_reach + _SLACK, every_v]),
        "ray_s": np.concatenate([gap_s <= ray_reach + _SLACK, every_s]),
        "hit_s": np.concatenate([gap_s <= disc_reach + _SLACK, every_s]),
    }


def index_segments(
    pack: ArenaPack, *, ray_reach: float, disc_reach: float, bins: int = BINS
) -> SegmentIndex:
    """Builds the :class:`SegmentIndex` of ``pack`` for rays up to ``ray_reach`` metres long
    and a disc of radius ``disc_reach``."""
    n_arenas = len(pack.starts)
    box = np.empty((n_arenas, 4))
    names = ("ray_h", "ray_v", "hit_h", "hit_v", "ray_s", "hit_s")
    parts: dict[str, tuple[list, list]] = {name: ([], []) for name in names}
    for a in range(n_arenas):
        walls = pack.walls(a)
        box[a], rects = _bin_rects(walls, pack.starts[a], pack.targets[a], bins)
        for name, mask in _masks(walls, rects, ray_reach, disc_reach).items():
            _, which = np.nonzero(mask)  # row-major: list by list, rows in their given order
            parts[name][0].append(walls["hvs".index(name[-1])][which])
            parts[name][1].append(mask.sum(axis=1))
    lists = {}
    for name, (rows, lengths) in parts.items():
        width = 4 if name.endswith("_s") else 3
        flat = np.concatenate(rows).reshape(-1, width) if rows else np.zeros((0, width))
        counts = np.concatenate(lengths) if lengths else np.zeros(0, dtype=np.int64)
        ptr = np.concatenate([[0], np.cumsum(counts)]).astype(np.int64)
        lists[name] = (np.ascontiguousarray(flat), ptr)
    return SegmentIndex(
        bins,
        box,
        *lists["ray_h"],
        *lists["ray_v"],
        *lists["hit_h"],
        *lists["hit_v"],
        *lists["ray_s"],
        *lists["hit_s"],
    )
