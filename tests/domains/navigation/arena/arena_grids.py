"""Helpers for arena tests: build grid strings from wall cells, and expected coordinates."""

from __future__ import annotations

from collections.abc import Iterable

L = 1.0 / 15  # cell side in metres


def make_grid(
    walls: Iterable[tuple[int, int]] = (),
    *,
    start: tuple[int, int] = (14, 0),
    target: tuple[int, int] = (14, 14),
) -> str:
    """A 15 x 15 grid string with walls at the given ``(row, col)`` cells."""
    cells = [["e"] * 15 for _ in range(15)]
    for r, c in walls:
        cells[r][c] = "w"
    cells[start[0]][start[1]] = "s"
    cells[target[0]][target[1]] = "t"
    return "|".join("".join(row) for row in cells)


def cx(col: float) -> float:
    """x of a column's centre (fractional columns allowed), in metres."""
    return (col + 0.5) * L


def cy(row: float) -> float:
    """y of a row's centre, in metres (row 0 is at the top)."""
    return 1.0 - (row + 0.5) * L
