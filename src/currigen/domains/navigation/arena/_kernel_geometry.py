"""An arena's geometry as a simulator kernel takes it, and JGEA's ``Arena.fromGrid`` for grids.

Two coordinate frames exist (``docs/arenas.md``, "Coordinates"):

* the **paper** frame of today's kernel: metres, x to the right, **y upward**, the origin at the
  bottom-left corner. A 15 x 15 grid is the unit square (cell side 1/15 m), as design §2 says.
* the **jgea** frame of the authors' code: metres, x to the right, **y downward**, the origin at
  the top-left corner; a grid row ``r`` lies at ``y = (r + 0.5) l`` for a cell side ``l`` (JGEA's
  default is 0.1 m, so a 15 x 15 grid is 1.5 m a side).

:class:`ArenaGeometry` holds one arena in one frame. ``Arena.paper_geometry()`` and
``Arena.jgea_geometry(cell_size)`` (and the same methods of ``SegmentArena``) build them.

:func:`jgea_grid_geometry` follows jsdynsym's ``Arena.fromGrid`` and ``NavigationArena.fromGrid``
(FrancescoRusin/jsdynsym @ 77962c1a): the same maximal runs as the paper geometry, but an end
cell of a run is extended half a cell along the run whenever it lies on *any* border of the grid
(the paper rule extends only along the run's own axis), and the points are computed as
``(k + 0.5 + o / 2) * l`` so that they equal JGEA's doubles bit for bit.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from currigen.domains.navigation.arena._geometry import wall_runs
from currigen.domains.navigation.arena._grid import START, TARGET, Cell

JGEA_CELL_SIZE = 0.1
"""JGEA's default cell side in metres (``ds.arena.fromString``'s ``l``)."""


def _frozen(values) -> np.ndarray:
    if isinstance(values, np.ndarray) and values.dtype == np.float64 and not values.flags.writeable:
        return values  # already a read-only array (an Arena's own): share it, do not copy
    out = np.array(values, dtype=np.float64)
    out.flags.writeable = False
    return out


@dataclass(frozen=True, eq=False)
class ArenaGeometry:
    """One arena's walls and pose in one coordinate frame, as a kernel takes them.

    Arrays are read-only float64.

    Attributes:
        segments: ``(n, 4)`` ``x1, y1, x2, y2`` in metres; rows 0-3 are the frame, the rest the
            walls. The paper frame orders the frame bottom, right, top, left; the jgea frame
            uses JGEA's ``Arena.boundaries()`` order (``y = 0``, ``x = 0``, ``x = W``,
            ``y = H``).
        start: ``(2,)`` start position in metres.
        heading: Start heading in radians, 0 along +x. In the jgea frame a positive heading
            turns toward +y, which is downward on the page; in the paper frame upward.
        target: ``(2,)`` target position in metres.
        extent: ``(width, height)`` in metres; the frame is the rectangle from the origin.
        y_down: True in the jgea frame, False in the paper frame.
    """

    segments: np.ndarray
    start: np.ndarray
    heading: float
    target: np.ndarray
    extent: tuple[float, float]
    y_down: bool

    def __post_init__(self) -> None:
        for attr in ("segments", "start", "target"):
            object.__setattr__(self, attr, _frozen(getattr(self, attr)))
        object.__setattr__(self, "extent", (float(self.extent[0]), float(self.extent[1])))
        object.__setattr__(self, "heading", float(self.heading))

    @property
    def frame(self) -> np.ndarray:
        """``(4, 4)`` the frame's segments."""
        return self.segments[:4]

    @property
    def walls(self) -> np.ndarray:
        """``(n - 4, 4)`` the wall segments, without the frame."""
        return self.segments[4:]


def paper_frame(width: float, height: float) -> np.ndarray:
    """``(4, 4)`` frame of a ``width x height`` arena in the paper frame: bottom, right, top,
    left (for the unit square this is ``_geometry.FRAME``)."""
    w, h = float(width), float(height)
    return np.array([[0.0, 0.0, w, 0.0], [w, 0.0, w, h], [0.0, h, w, h], [0.0, 0.0, 0.0, h]])


def jgea_frame(width: float, height: float) -> np.ndarray:
    """``(4, 4)`` frame in the jgea frame, in the order of JGEA's ``Arena.boundaries()``."""
    w, h = float(width), float(height)
    return np.array([[0.0, 0.0, w, 0.0], [0.0, 0.0, 0.0, h], [w, h, w, 0.0], [w, h, 0.0, h]])


def check_cell_size(cell_size: float) -> float:
    """``cell_size`` as a float, or a ``ValueError`` that says what a cell side must be."""
    value = float(cell_size)
    if not math.isfinite(value) or value <= 0.0:
        raise ValueError(
            f"cell_size must be a positive number of metres (JGEA's default is "
            f"{JGEA_CELL_SIZE}), not {cell_size!r}"
        )
    return value


def jgea_grid_geometry(rows: tuple[str, ...], cell_size: float = JGEA_CELL_SIZE) -> ArenaGeometry:
    """A grid's geometry as JGEA builds it with ``fromString`` at cell side ``cell_size``.

    Args:
        rows: The grid's rows, row 0 at the top, all the same length; ``w`` marks a wall and
            ``s``/``t`` the start and the target (exactly one each); any other character is
            empty (JGEA writes a space where our grids write ``e``).
        cell_size: Cell side in metres.

    Returns:
        The geometry in the jgea frame (y downward), heading 0. The walls come in the order
        of :func:`currigen.domains.navigation.arena._geometry.wall_runs`; JGEA keeps them in a
        hash set, whose order no result depends on.

    Raises:
        ValueError: A bad ``cell_size``, rows of different lengths, or not exactly one start
            and one target.
    """
    return _jgea_grid_geometry(tuple(rows), check_cell_size(cell_size))


@lru_cache(maxsize=4096)
def _jgea_grid_geometry(rows: tuple[str, ...], l: float) -> ArenaGeometry:
    n_cols = len(rows[0]) if rows else 0
    if not rows or any(len(row) != n_cols for row in rows):
        raise ValueError("a grid needs rows of equal length")
    starts = [(r, c) for r, row in enumerate(rows) for c, ch in enumerate(row) if ch == START]
    targets = [(r, c) for r, row in enumerate(rows) for c, ch in enumerate(row) if ch == TARGET]
    if len(starts) != 1 or len(targets) != 1:
        raise ValueError(
            f"a grid needs exactly one {START!r} and one {TARGET!r}, "
            f"not {len(starts)} and {len(targets)}"
        )
    n_rows = len(rows)

    def on_border(cell: Cell) -> bool:
        r, c = cell
        return c in (0, n_cols - 1) or r in (0, n_rows - 1)

    def point(cell: Cell, ox: int, oy: int) -> tuple[float, float]:
        # JGEA's k2p: (k + 0.5 + o / 2) * l, evaluated in the same order for the same doubles.
        r, c = cell
        return (c + 0.5 + ox / 2) * l, (r + 0.5 + oy / 2) * l

    walls = []
    for first, last in wall_runs(list(rows)):
        if first == last:
            a, b = point(first, -1, 0), point(first, 1, 0)
        elif first[0] == last[0]:  # horizontal: first is the left end
            a = point(first, -1 if on_border(first) else 0, 0)
            b = point(last, 1 if on_border(last) else 0, 0)
        else:  # vertical: first is the top end
            a = point(first, 0, -1 if on_border(first) else 0)
            b = point(last, 0, 1 if on_border(last) else 0)
        walls.append([a[0], a[1], b[0], b[1]])
    width, height = n_cols * l, n_rows * l
    (sr, sc), (tr, tc) = starts[0], targets[0]
    return ArenaGeometry(
        segments=np.concatenate([jgea_frame(width, height), np.reshape(walls, (-1, 4))]),
        start=[(sc + 0.5) * l, (sr + 0.5) * l],
        heading=0.0,
        target=[(tc + 0.5) * l, (tr + 0.5) * l],
        extent=(width, height),
        y_down=True,
    )
