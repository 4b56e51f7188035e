"""A mutable 15 x 15 drawing surface for arena generators, and the placement helpers they share.

Generators draw walls on a :class:`Canvas`, place the start and the target, and call
:meth:`Canvas.finish`, which makes the arena solvable by construction (clearing the fewest wall
cells on a path from ``s`` to ``t`` when a motif happened to seal the target off), applies one
of the eight symmetries of the square, and validates the result with :func:`parse_grid`.
"""

from __future__ import annotations

from collections import deque

import numpy as np

from currigen.domains.navigation.arena._arena import Arena, parse_grid
from currigen.domains.navigation.arena._grid import (
    EMPTY,
    SEPARATOR,
    SIZE,
    START,
    TARGET,
    WALL,
    Cell,
    fewest_walls_path,
)

_STEPS: tuple[Cell, ...] = ((-1, 0), (0, 1), (1, 0), (0, -1))


def lerp(lo: float, hi: float, t: float) -> float:
    """``lo`` at ``t = 0``, ``hi`` at ``t = 1``."""
    return lo + (hi - lo) * t


def lerp_int(rng: np.random.Generator, lo: float, hi: float, t: float, jitter: int = 1) -> int:
    """``round(lerp(lo, hi, t))`` plus a uniform integer in ``[-jitter, jitter]``."""
    return int(round(lerp(lo, hi, t))) + int(rng.integers(-jitter, jitter + 1))


def clamp(value: int, lo: int, hi: int) -> int:
    return max(lo, min(hi, value))


class Canvas:
    """A grid of cells under construction; row 0 is the top row."""

    def __init__(self) -> None:
        self.cells = [[EMPTY] * SIZE for _ in range(SIZE)]

    @staticmethod
    def inside(r: int, c: int) -> bool:
        return 0 <= r < SIZE and 0 <= c < SIZE

    def wall(self, r: int, c: int) -> None:
        """Make ``(r, c)`` a wall (ignored outside the grid or on ``s``/``t``)."""
        if self.inside(r, c) and self.cells[r][c] == EMPTY:
            self.cells[r][c] = WALL

    def clear(self, r: int, c: int) -> None:
        if self.inside(r, c) and self.cells[r][c] == WALL:
            self.cells[r][c] = EMPTY

    def hline(self, r: int, c0: int, c1: int) -> None:
        """Walls on row ``r`` from column ``c0`` to ``c1``, both included."""
        for c in range(min(c0, c1), max(c0, c1) + 1):
            self.wall(r, c)

    def vline(self, c: int, r0: int, r1: int) -> None:
        """Walls on column ``c`` from row ``r0`` to ``r1``, both included."""
        for r in range(min(r0, r1), max(r0, r1) + 1):
            self.wall(r, c)

    def is_free(self, r: int, c: int) -> bool:
        return self.inside(r, c) and self.cells[r][c] == EMPTY

    def free_cells(self, region: set[Cell] | None = None) -> list[Cell]:
        """Empty cells in reading order, optionally only those in ``region``."""
        return [
            (r, c)
            for r in range(SIZE)
            for c in range(SIZE)
            if self.cells[r][c] == EMPTY and (region is None or (r, c) in region)
        ]

    def rows(self) -> list[str]:
        return ["".join(row) for row in self.cells]

    def distances(self, origin: Cell) -> dict[Cell, int]:
        """4-connected path length from ``origin`` to every reachable non-wall cell."""
        dist = {origin: 0}
        queue = deque([origin])
        while queue:
            r, c = queue.popleft()
            for dr, dc in _STEPS:
                nr, nc = r + dr, c + dc
                if (nr, nc) not in dist and self.inside(nr, nc) and self.cells[nr][nc] != WALL:
                    dist[(nr, nc)] = dist[(r, c)] + 1
                    queue.append((nr, nc))
        return dist

    # start and target ---------------------------------------------------------------------
    def place_pair(
        self,
        rng: np.random.Generator,
        difficulty: float,
        *,
        starts: set[Cell] | None = None,
        targets: set[Cell] | None = None,
        min_separation: int = 4,
    ) -> tuple[Cell, Cell]:
        """Put ``s`` and ``t`` on empty cells and return them.

        The start is drawn from ``starts`` (any empty cell when that region is empty or None);
        the target from the empty cells of ``targets`` that are at least ``min_separation``
        cells away (Manhattan). Harder draws take the target among the cells farthest from the
        start by path length: ``difficulty`` 0 samples all eligible cells, 1 only the farthest
        tenth. A target cut off from the start is allowed: :meth:`finish` opens a path.
        """
        start_pool = self.free_cells(starts) or self.free_cells()
        for _ in range(20):
            start = start_pool[int(rng.integers(len(start_pool)))]
            pool = [
                cell
                for cell in (self.free_cells(targets) or self.free_cells())
                if abs(cell[0] - start[0]) + abs(cell[1] - start[1]) >= min_separation
            ]
            if pool:
                break
        else:  # a region too small for the separation: take the farthest free cell instead
            pool = sorted(
                (c for c in self.free_cells() if c != start),
                key=lambda c: -(abs(c[0] - start[0]) + abs(c[1] - start[1])),
            )[:1]
        dist = self.distances(start)
        far = SIZE * SIZE  # unreachable cells count as farthest: a path is opened later
        pool.sort(key=lambda cell: (dist.get(cell, far), cell))
        first = int(min(len(pool) - 1, np.floor(lerp(0.0, 0.9, difficulty) * len(pool))))
        target = pool[int(rng.integers(first, len(pool)))]
        self.cells[start[0]][start[1]] = START
        self.cells[target[0]][target[1]] = TARGET
        return start, target

    # result ---------------------------------------------------------------------------------
    def finish(self, rng: np.random.Generator, *, name: str, symmetric: bool = True) -> Arena:
        """Make the target reachable, apply a random symmetry, validate, return the arena."""
        rows = self.rows()
        start = next((r, row.index(START)) for r, row in enumerate(rows) if START in row)
        target = next((r, row.index(TARGET)) for r, row in enumerate(rows) if TARGET in row)
        for r, c in fewest_walls_path(rows, start, target):
            self.cells[r][c] = EMPTY
        grid = np.array(self.cells)
        if symmetric:
            grid = transform(grid, int(rng.integers(8)))
        return parse_grid(SEPARATOR.join("".join(row) for row in grid), name=name)


def transform(grid: np.ndarray, k: int) -> np.ndarray:
    """One of the 8 symmetries of the square: ``k % 4`` quarter turns, then a mirror if k >= 4."""
    out = np.rot90(grid, k % 4)
    return np.fliplr(out) if k >= 4 else out
