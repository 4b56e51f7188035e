"""Small validity-preserving edits of an arena, for adaptive teachers."""

from __future__ import annotations

import numpy as np

from currigen.domains.navigation.arena._arena import Arena, parse_grid
from currigen.domains.navigation.arena._geometry import wall_runs
from currigen.domains.navigation.arena._grid import (
    EMPTY,
    SEPARATOR,
    SIZE,
    START,
    TARGET,
    WALL,
    Cell,
    find_problems,
)

EDITS = ("add_run", "remove_run", "move_run", "move_start", "move_target")
"""The kinds of edit :func:`mutate_arena` chooses from, uniformly."""

_MAX_TRIES = 100


def mutate_arena(arena: Arena, rng: np.random.Generator, *, name: str | None = None) -> Arena:
    """Apply one small random edit that keeps the arena valid and solvable.

    The edit is one of :data:`EDITS`: add a short wall run (2-5 cells), remove one wall run, shift
    one wall run by up to two cells, or move the start or the target to an empty cell at most
    three cells away (never next to the other one). Edits that would make the arena invalid or
    leave it unchanged are discarded and drawn again from the same generator.

    Args:
        arena: The arena to edit.
        rng: Source of randomness; it is advanced. The result depends only on its state.
        name: Name of the result; defaults to ``arena.name``.

    Returns:
        A new, different arena. In the (practically impossible) case that no valid edit is
        found after 100 draws, the arena is returned unchanged under the new name.
    """
    name = arena.name if name is None else name
    for _ in range(_MAX_TRIES):
        cells = [list(row) for row in arena.rows]
        edit = EDITS[int(rng.integers(len(EDITS)))]
        _APPLY[edit](cells, rng)
        rows = ["".join(row) for row in cells]
        if rows != arena.rows and not find_problems(rows):
            return parse_grid(SEPARATOR.join(rows), name=name)
    return arena.with_name(name)


def _add_run(cells: list[list[str]], rng: np.random.Generator) -> None:
    length = int(rng.integers(2, 6))
    horizontal = bool(rng.random() < 0.5)
    along = int(rng.integers(0, SIZE - length + 1))
    across = int(rng.integers(0, SIZE))
    for k in range(along, along + length):
        r, c = (across, k) if horizontal else (k, across)
        if cells[r][c] == EMPTY:
            cells[r][c] = WALL


def _run_cells(cells: list[list[str]], rng: np.random.Generator) -> list[Cell]:
    runs = wall_runs(["".join(row) for row in cells])
    if not runs:
        return []
    (r1, c1), (r2, c2) = runs[int(rng.integers(len(runs)))]
    return [(r, c) for r in range(r1, r2 + 1) for c in range(c1, c2 + 1)]


def _remove_run(cells: list[list[str]], rng: np.random.Generator) -> None:
    for r, c in _run_cells(cells, rng):
        cells[r][c] = EMPTY


def _move_run(cells: list[list[str]], rng: np.random.Generator) -> None:
    run = _run_cells(cells, rng)
    dr, dc = (int(v) for v in rng.integers(-2, 3, size=2))
    for r, c in run:
        cells[r][c] = EMPTY
    for r, c in run:
        nr, nc = r + dr, c + dc
        # Cells shifted off the grid are dropped; s and t are never overwritten.
        if 0 <= nr < SIZE and 0 <= nc < SIZE and cells[nr][nc] == EMPTY:
            cells[nr][nc] = WALL


def _move_marker(cells: list[list[str]], rng: np.random.Generator, marker: str) -> None:
    other = TARGET if marker == START else START
    (r0, c0), (ro, co) = _find(cells, marker), _find(cells, other)
    options = [
        (r, c)
        for r in range(SIZE)
        for c in range(SIZE)
        if cells[r][c] == EMPTY
        and 1 <= abs(r - r0) + abs(c - c0) <= 3
        and abs(r - ro) + abs(c - co) >= 2
    ]
    if not options:
        return
    r, c = options[int(rng.integers(len(options)))]
    cells[r0][c0], cells[r][c] = EMPTY, marker


def _find(cells: list[list[str]], marker: str) -> Cell:
    return next((r, row.index(marker)) for r, row in enumerate(cells) if marker in row)


_APPLY = {
    "add_run": _add_run,
    "remove_run": _remove_run,
    "move_run": _move_run,
    "move_start": lambda cells, rng: _move_marker(cells, rng, START),
    "move_target": lambda cells, rng: _move_marker(cells, rng, TARGET),
}
