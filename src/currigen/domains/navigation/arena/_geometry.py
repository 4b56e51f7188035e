"""From wall cells to wall segments, following JGEA's ``Arena.fromGrid`` (design §2).

Conventions (``docs/architecture.md``): the arena is the unit square in metres, x to the right,
y upward, grid row 0 at the top. The centre of cell ``(r, c)`` is ``((c + 0.5) l, 1 - (r + 0.5) l)``
with cell side ``l = 1/15``.

Rules, for the cells marked ``w``:

* every maximal horizontal run of two or more cells becomes one segment from the first cell's
  centre to the last cell's centre; likewise every maximal vertical run;
* an end of a run that lies on the border *along the run's own axis* (column 0 or 14 for a
  horizontal run, row 0 or 14 for a vertical one) is extended half a cell outward, so the wall
  meets the frame; a horizontal run along the top row is not moved or extended vertically;
* a cell with no wall among its four neighbours becomes a horizontal segment of length ``l``
  through its centre. It spans the whole cell width, so in column 0 or 14 it already touches the
  frame and gets no extension (as in JGEA);
* a single cell that belongs to a run is not drawn again (JGEA drops a run that is contained in a
  longer one). A cell where a horizontal and a vertical run cross (L, T, plus shapes) belongs to
  both, so both segments pass through its centre.
"""

from __future__ import annotations

import numpy as np

from currigen.domains.navigation.arena._grid import SIZE, WALL, Cell

CELL = 1.0 / SIZE
"""Cell side in metres."""

FRAME = np.array(
    [
        [0.0, 0.0, 1.0, 0.0],  # bottom
        [1.0, 0.0, 1.0, 1.0],  # right
        [0.0, 1.0, 1.0, 1.0],  # top
        [0.0, 0.0, 0.0, 1.0],  # left
    ]
)
"""``(4, 4)`` frame segments ``x1, y1, x2, y2``: bottom, right, top, left."""


def cell_centre(cell: Cell) -> np.ndarray:
    """Centre of a cell in metres.

    Args:
        cell: ``(row, col)``, row 0 at the top.

    Returns:
        ``(2,)`` float64 array ``(x, y)``.
    """
    r, c = cell
    return np.array([(c + 0.5) / SIZE, 1.0 - (r + 0.5) / SIZE])


def wall_runs(rows: list[str]) -> list[tuple[Cell, Cell]]:
    """The wall runs of a grid, each as its ``(first, last)`` cell.

    Args:
        rows: 15 rows of 15 characters.

    Returns:
        Runs sorted by their first cell in reading order, a horizontal run before a vertical one
        that starts at the same cell. An isolated cell is a run with ``first == last``.
    """
    wall = [[ch == WALL for ch in row] for row in rows]
    n_rows, n_cols = len(wall), len(wall[0])
    runs: list[tuple[int, int, int, Cell, Cell]] = []  # (row, col, kind, first, last) for sorting

    def is_wall(r: int, c: int) -> bool:
        return 0 <= r < n_rows and 0 <= c < n_cols and wall[r][c]

    for r in range(n_rows):
        for c in range(n_cols):
            if not wall[r][c]:
                continue
            # A run starts where the previous cell along its axis is not a wall.
            if not is_wall(r, c - 1) and is_wall(r, c + 1):
                end = c
                while is_wall(r, end + 1):
                    end += 1
                runs.append((r, c, 0, (r, c), (r, end)))
            if not is_wall(r - 1, c) and is_wall(r + 1, c):
                end = r
                while is_wall(end + 1, c):
                    end += 1
                runs.append((r, c, 1, (r, c), (end, c)))
            neighbours = (is_wall(r + dr, c + dc) for dr, dc in ((-1, 0), (1, 0), (0, -1), (0, 1)))
            if not any(neighbours):
                runs.append((r, c, 2, (r, c), (r, c)))
    runs.sort(key=lambda run: run[:3])
    return [(first, last) for *_, first, last in runs]


def wall_segments(rows: list[str]) -> np.ndarray:
    """Wall segments of a grid (frame not included).

    Args:
        rows: 15 rows of 15 characters.

    Returns:
        ``(n, 4)`` float64 array of ``x1, y1, x2, y2`` in metres, one row per run of
        :func:`wall_runs`, in the same order. Horizontal segments go left to right
        (``x1 < x2``), vertical ones bottom to top (``y1 < y2``).
    """
    segments = [_run_segment(first, last) for first, last in wall_runs(rows)]
    return np.array(segments, dtype=np.float64).reshape(-1, 4)


def arena_segments(rows: list[str]) -> np.ndarray:
    """Frame then walls: ``(4 + n, 4)`` float64 array of ``x1, y1, x2, y2`` in metres."""
    return np.concatenate([FRAME, wall_segments(rows)])


def _run_segment(first: Cell, last: Cell) -> list[float]:
    half = 0.5 * CELL
    (x1, y1), (x2, y2) = cell_centre(first), cell_centre(last)
    if first == last:
        # Clamp so a cell in column 0 or 14 ends exactly on the frame, not a rounding error past it.
        return [max(0.0, x1 - half), y1, min(1.0, x1 + half), y1]
    # Border extensions are written as exact 0.0 / 1.0 so walls meet the frame bit for bit.
    if first[0] == last[0]:  # horizontal, first is the left end
        if first[1] == 0:
            x1 = 0.0
        if last[1] == SIZE - 1:
            x2 = 1.0
        return [x1, y1, x2, y2]
    # Vertical: first is the top end; emit bottom to top.
    if first[0] == 0:
        y1 = 1.0
    if last[0] == SIZE - 1:
        y2 = 0.0
    return [x2, y2, x1, y1]
