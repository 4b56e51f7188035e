"""Whether the robot's disc can travel from the start to the target among any segments.

"Solvable" for continuous geometry (``docs/arenas.md``, "What solvable means"): a disc a little
larger than the robot can slide from the start until it is next to the target. The test lays a
raster of points ``h`` apart over the arena, ``h = max(5 mm, longest side / 400)``. A point is
free when every segment (frame included) is farther than ``r + h/2`` from it, with the robot
radius ``r = 0.02`` m. Free points are joined to their four neighbours by a flood fill
(``scipy.ndimage.label``). Two free neighbours are ``h`` apart, so the straight line between them
stays farther than ``r`` from every wall: a raster path is a real path for the robot, and the
test never calls an arena solvable that is not.

The start joins the raster through any free point within ``2 h`` whose straight line to it stays
farther than ``r`` from every wall. The target joins it through any free point within ``r + 2 h``
whose straight line to it crosses no wall: the disc's centre can come that close to the target
(0.03 m at 5 mm), on its side of every wall, so a target may sit closer to a wall than the
robot's radius (one of the authors' arenas has it 0.012 m from one). The price of the margin is
that a gap must be a little wider than the robot, about ``2 r + 2 h`` (0.05 m at 5 mm), to
count as open.
"""

from __future__ import annotations

import math

import numpy as np

ROBOT_RADIUS = 0.02
"""The robot's radius in metres (design §3), which the checks use whatever a run's setting."""

_FINEST = 0.005
_POINTS_PER_SIDE = 400


def raster_spacing(extent: tuple[float, float]) -> float:
    """The raster's spacing ``h`` in metres for an arena of this extent."""
    return max(_FINEST, max(extent) / _POINTS_PER_SIDE)


def clearance(points: np.ndarray, segments: np.ndarray) -> np.ndarray:
    """Distance from each point to the nearest segment.

    Args:
        points: ``(m, 2)`` positions in metres.
        segments: ``(n, 4)`` segments ``x1, y1, x2, y2``, ``n >= 1``.

    Returns:
        ``(m,)`` distances in metres.
    """
    points = np.asarray(points, dtype=np.float64).reshape(-1, 2)
    px, py = points[:, 0], points[:, 1]
    best = np.full(len(points), np.inf)
    for x1, y1, x2, y2 in np.asarray(segments, dtype=np.float64).reshape(-1, 4):
        dx, dy = x2 - x1, y2 - y1
        length2 = dx * dx + dy * dy
        t = 0.0 if length2 == 0.0 else np.clip(((px - x1) * dx + (py - y1) * dy) / length2, 0, 1)
        np.minimum(best, np.hypot(px - (x1 + t * dx), py - (y1 + t * dy)), out=best)
    return best


def path_clearance(a: np.ndarray, b: np.ndarray, segments: np.ndarray) -> float:
    """Distance from the straight path ``a -> b`` to the nearest segment (0 if it crosses one)."""
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    seg = np.asarray(segments, dtype=np.float64).reshape(-1, 4)
    p, q = seg[:, :2], seg[:, 2:]
    crosses = _crossing(a, b, p, q)
    if crosses.any():
        return 0.0
    ends = clearance(np.stack([a, b]), seg).min()
    others = clearance(np.concatenate([p, q]), np.array([[*a, *b]])).min()
    return float(min(ends, others))


def _crossing(a, b, p, q) -> np.ndarray:
    """Whether segment ``a b`` properly crosses each segment ``p q`` (touching counts as well:
    a touch is at distance 0, which the end-point distances also find)."""

    def orient(u, v, w):
        return (v[..., 0] - u[..., 0]) * (w[..., 1] - u[..., 1]) - (v[..., 1] - u[..., 1]) * (
            w[..., 0] - u[..., 0]
        )

    d1, d2 = orient(p, q, a), orient(p, q, b)
    d3, d4 = orient(a, b, p), orient(a, b, q)
    return (d1 * d2 < 0) & (d3 * d4 < 0)


def solvable(
    segments: np.ndarray,
    extent: tuple[float, float],
    start: np.ndarray,
    target: np.ndarray,
    *,
    radius: float = ROBOT_RADIUS,
) -> bool:
    """Whether the disc can travel from ``start`` to ``target`` (the rule of this module).

    Args:
        segments: ``(n, 4)`` all segments, frame included, in either frame.
        extent: ``(width, height)`` in metres.
        start, target: ``(2,)`` positions, each farther than ``radius`` from every segment.
        radius: Robot radius in metres.
    """
    from scipy import ndimage

    h = raster_spacing(extent)
    nx, ny = (max(1, math.ceil(side / h)) for side in extent)
    xs = (np.arange(nx) + 0.5) * h
    ys = (np.arange(ny) + 0.5) * h
    grid_x, grid_y = np.meshgrid(xs, ys)  # [j, i] = (xs[i], ys[j])
    points = np.column_stack([grid_x.ravel(), grid_y.ravel()])
    free = (clearance(points, segments) > radius + h / 2).reshape(ny, nx)
    labels, _ = ndimage.label(free)
    reach_start = _entry_labels(start, labels, xs, ys, segments, within=2 * h, keep=radius)
    reach_target = _entry_labels(target, labels, xs, ys, segments, within=radius + 2 * h, keep=0.0)
    return bool(reach_start & reach_target)


def _entry_labels(point, labels, xs, ys, segments, *, within: float, keep: float) -> set[int]:
    """Labels of the free raster points within ``within`` of ``point`` whose straight line to
    it stays farther than ``keep`` from every segment."""
    x, y = float(point[0]), float(point[1])
    h = xs[1] - xs[0] if len(xs) > 1 else 2 * xs[0]
    reach = math.ceil(within / h)
    i0, j0 = int(x // h), int(y // h)
    found = set()
    for j in range(max(0, j0 - reach), min(len(ys), j0 + reach + 1)):
        for i in range(max(0, i0 - reach), min(len(xs), i0 + reach + 1)):
            label = int(labels[j, i])
            if label == 0 or label in found or math.hypot(xs[i] - x, ys[j] - y) > within:
                continue
            if path_clearance(np.array([x, y]), np.array([xs[i], ys[j]]), segments) > keep:
                found.add(label)
    return found
