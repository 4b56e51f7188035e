"""Any arena seen as 15 x 15 cells: where the start, the target and the walls fall.

A grid is its own cells. An arena of segments is cut into 15 x 15 cells over its extent: a cell
holds a wall when a wall passes through it (sampled every tenth of a cell along the wall), and
the start and the target are in the cells that hold them. Comparing arenas of either kind, as
the teachers' diversity measure does, then works alike.
"""

from __future__ import annotations

import numpy as np

from currigen.domains.navigation.arena._arena import Arena
from currigen.domains.navigation.arena._grid import SIZE, Cell


def coarse_cells(arena) -> tuple[Cell, Cell, np.ndarray]:
    """``(start_cell, target_cell, wall_mask)`` of a grid or an arena of segments.

    Returns:
        The ``(row, col)`` cells of the start and the target (row 0 at the top) and a
        ``(15, 15)`` bool array, True where a wall lies.
    """
    if isinstance(arena, Arena):
        return arena.start_cell, arena.target_cell, arena.wall_mask
    geometry = arena.jgea_geometry()
    width, height = geometry.extent
    mask = np.zeros((SIZE, SIZE), dtype=bool)
    for x1, y1, x2, y2 in geometry.walls:
        steps = max(2, int(np.ceil(10 * SIZE * max(abs(x2 - x1) / width, abs(y2 - y1) / height))))
        t = np.linspace(0.0, 1.0, steps + 1)
        rows = _index(y1 + t * (y2 - y1), height)
        cols = _index(x1 + t * (x2 - x1), width)
        mask[rows, cols] = True
    return _cell(geometry.start, width, height), _cell(geometry.target, width, height), mask


def _index(values: np.ndarray, side: float) -> np.ndarray:
    return np.clip((values / side * SIZE).astype(int), 0, SIZE - 1)


def _cell(point: np.ndarray, width: float, height: float) -> Cell:
    row = int(_index(np.array([point[1]]), height)[0])
    col = int(_index(np.array([point[0]]), width)[0])
    return row, col
