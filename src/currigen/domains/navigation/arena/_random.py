"""Random arenas: a few straight wall runs, then a start and a reachable, distant target."""

from __future__ import annotations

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
    reachable,
)

_MAX_ATTEMPTS = 200


def random_arena(
    rng: np.random.Generator,
    *,
    name: str = "",
    n_runs: tuple[int, int] = (1, 6),
    run_length: tuple[int, int] = (2, 8),
    min_separation: int = 4,
) -> Arena:
    """Draw a valid, solvable random arena.

    Wall runs of random number, length and orientation are placed anywhere (they may cross or
    touch the border). The start is a random empty cell and the target a random empty cell that
    is reachable from it and at least ``min_separation`` cells away (Manhattan). A draw that
    cannot meet these constraints is discarded and drawn again from the same generator, so the
    result depends only on the generator's state.

    Args:
        rng: Source of randomness; it is advanced.
        name: Name of the arena.
        n_runs: Inclusive range of the number of wall runs.
        run_length: Inclusive range of a run's length in cells.
        min_separation: Smallest Manhattan distance between start and target, in cells (1..28).

    Returns:
        The arena.
    """
    if not 1 <= min_separation <= 2 * (SIZE - 1):
        raise ValueError(f"min_separation must be in 1..{2 * (SIZE - 1)}, got {min_separation}")
    if not (0 <= n_runs[0] <= n_runs[1] and 1 <= run_length[0] <= run_length[1] <= SIZE):
        raise ValueError(
            f"need 0 <= n_runs[0] <= n_runs[1] and 1 <= run_length[0] <= run_length[1] <= {SIZE}"
            f", got n_runs={n_runs}, run_length={run_length}"
        )
    for attempt in range(_MAX_ATTEMPTS + 1):
        # The last attempt has no walls, so it always succeeds: the loop never falls through.
        runs = 0 if attempt == _MAX_ATTEMPTS else int(rng.integers(n_runs[0], n_runs[1] + 1))
        cells = [[EMPTY] * SIZE for _ in range(SIZE)]
        for _ in range(runs):
            _place_run(cells, rng, run_length)
        rows = ["".join(row) for row in cells]
        pair = _start_and_target(rows, rng, min_separation)
        if pair is None:
            continue
        (sr, sc), (tr, tc) = pair
        cells[sr][sc], cells[tr][tc] = START, TARGET
        return parse_grid(SEPARATOR.join("".join(row) for row in cells), name=name)
    raise AssertionError("unreachable: the wall-free attempt always succeeds")


def _place_run(
    cells: list[list[str]], rng: np.random.Generator, run_length: tuple[int, int]
) -> None:
    length = int(rng.integers(run_length[0], run_length[1] + 1))
    horizontal = bool(rng.random() < 0.5)
    along = int(rng.integers(0, SIZE - length + 1))
    across = int(rng.integers(0, SIZE))
    for k in range(along, along + length):
        r, c = (across, k) if horizontal else (k, across)
        cells[r][c] = WALL


def _start_and_target(
    rows: list[str], rng: np.random.Generator, min_separation: int
) -> tuple[Cell, Cell] | None:
    free = [(r, c) for r in range(SIZE) for c in range(SIZE) if rows[r][c] == EMPTY]
    if len(free) < 2:
        return None
    start = free[int(rng.integers(len(free)))]
    component = reachable(rows, start)
    far = [
        cell
        for cell in free
        if cell in component and abs(cell[0] - start[0]) + abs(cell[1] - start[1]) >= min_separation
    ]
    if not far:
        return None
    return start, far[int(rng.integers(len(far)))]
