"""Deterministic minimal repair of a bad grid string: the teacher's last-resort fallback.

Each step fixes one kind of problem and records a human-readable note, so a teacher can tell
the language model exactly what was changed. The steps, in order:

1. strip surrounding whitespace and quotes, lowercase, split rows on ``|`` or line breaks
   (dropping empty rows) and delete whitespace inside rows;
2. map every character other than ``s t w e`` to ``e``;
3. pad short rows with ``e`` and cut long rows on the right to 15 cells; add rows of ``e`` at the
   bottom or cut extra rows from the bottom, to 15 rows;
4. keep the first ``s`` and the first ``t`` in reading order and turn the others into ``e``; add a
   missing one on the empty cell farthest from the other (preferring cells reachable from it);
5. if ``t`` is still unreachable from ``s``, clear the fewest walls that connect them (a 0-1 BFS).
"""

from __future__ import annotations

import re

from currigen.domains.navigation.arena._arena import Arena, parse_grid
from currigen.domains.navigation.arena._grid import (
    CELL_CHARS,
    EMPTY,
    SEPARATOR,
    SIZE,
    START,
    TARGET,
    WALL,
    Cell,
    fewest_walls_path,
    reachable,
)

_ROW_SPLIT = re.compile(r"\||\r\n|\r|\n")
_INNER_SPACE = re.compile(r"\s+")


def minimal_repair(text: str, *, name: str = "") -> tuple[Arena, list[str]]:
    """Turn any string into a valid arena with as few, and as predictable, changes as possible.

    Args:
        text: A grid string, possibly malformed. Non-strings are converted with ``str``.
        name: Name of the repaired arena.

    Returns:
        The arena and the list of changes made, in order; the list is empty when ``text`` was
        already a valid grid in canonical form.
    """
    changes: list[str] = []
    if not isinstance(text, str):
        changes.append(f"converted the {type(text).__name__} value to a string")
        text = str(text)
    rows = _normalise(text, changes)
    rows = _map_unknown(rows, changes)
    rows = _fix_shape(rows, changes)
    cells = [list(row) for row in rows]
    _fix_markers(cells, changes)
    _connect(cells, changes)
    return parse_grid(SEPARATOR.join("".join(row) for row in cells), name=name), changes


def _normalise(text: str, changes: list[str]) -> list[str]:
    stripped = text.strip().strip("\"'`").strip()
    if stripped != text:
        changes.append("removed surrounding whitespace and quotes")
    lowered = stripped.lower()
    if lowered != stripped:
        changes.append("converted the grid to lowercase")
    pieces = _ROW_SPLIT.split(lowered)
    if "\n" in lowered or "\r" in lowered:
        changes.append("used line breaks as row separators ('|' is the separator)")
    rows = [_INNER_SPACE.sub("", piece) for piece in pieces]
    if any(row != piece for row, piece in zip(rows, pieces, strict=True)):
        changes.append("removed whitespace inside rows")
    kept = [row for row in rows if row]
    if len(kept) != len(rows) and lowered:
        changes.append(f"dropped {len(rows) - len(kept)} empty row(s)")
    return kept


def _map_unknown(rows: list[str], changes: list[str]) -> list[str]:
    out = []
    for r, row in enumerate(rows):
        bad = sorted({ch for ch in row if ch not in CELL_CHARS})
        if bad:
            changes.append(f"row {r}: replaced unknown character(s) {''.join(bad)!r} with 'e'")
        out.append("".join(ch if ch in CELL_CHARS else EMPTY for ch in row))
    return out


def _fix_shape(rows: list[str], changes: list[str]) -> list[str]:
    out = []
    for r, row in enumerate(rows[:SIZE]):
        if len(row) < SIZE:
            changes.append(f"row {r}: padded from {len(row)} to {SIZE} cells with 'e'")
        elif len(row) > SIZE:
            changes.append(f"row {r}: cut from {len(row)} to {SIZE} cells (dropped the right end)")
        out.append(row[:SIZE].ljust(SIZE, EMPTY))
    if len(rows) > SIZE:
        changes.append(f"cut {len(rows) - SIZE} extra row(s) from the bottom")
    elif len(rows) < SIZE:
        changes.append(f"added {SIZE - len(rows)} empty row(s) at the bottom")
    return out + [EMPTY * SIZE] * (SIZE - len(out))


def _fix_markers(cells: list[list[str]], changes: list[str]) -> None:
    for marker in (START, TARGET):
        found = [(r, c) for r in range(SIZE) for c in range(SIZE) if cells[r][c] == marker]
        for r, c in found[1:]:
            cells[r][c] = EMPTY
        if len(found) > 1:
            r, c = found[0]
            changes.append(
                f"kept the first {marker!r} at (row {r}, col {c}) and turned "
                f"{len(found) - 1} other(s) into 'e'"
            )
    for marker, other in ((START, TARGET), (TARGET, START)):
        if not any(marker in row for row in cells):
            r, c = _place(cells, other)
            cells[r][c] = marker
            changes.append(f"added the missing {marker!r} at (row {r}, col {c})")


def _place(cells: list[list[str]], other: str) -> Cell:
    """Cell for a missing marker: far from ``other``, reachable from it if possible."""
    rows = ["".join(row) for row in cells]
    anchor = next(((r, row.index(other)) for r, row in enumerate(rows) if other in row), None)
    candidates = [(r, c) for r in range(SIZE) for c in range(SIZE) if cells[r][c] == EMPTY]
    if not candidates:
        # An all-wall grid: take a wall cell; _connect will open a path.
        candidates = [(r, c) for r in range(SIZE) for c in range(SIZE) if cells[r][c] == WALL]
    if anchor is None:
        # Neither marker exists yet: the first one goes as near the bottom-left corner as possible.
        return min(candidates, key=lambda cell: (SIZE - 1 - cell[0] + cell[1], cell))
    in_reach = reachable(rows, anchor)
    pool = [cell for cell in candidates if cell in in_reach] or candidates
    # Farthest (Manhattan) from the other marker; ties go to the first cell in reading order.
    return max(
        pool,
        key=lambda cell: (abs(cell[0] - anchor[0]) + abs(cell[1] - anchor[1]), -cell[0], -cell[1]),
    )


def _connect(cells: list[list[str]], changes: list[str]) -> None:
    rows = ["".join(row) for row in cells]
    start = next((r, row.index(START)) for r, row in enumerate(rows) if START in row)
    target = next((r, row.index(TARGET)) for r, row in enumerate(rows) if TARGET in row)
    walls = fewest_walls_path(rows, start, target)
    for r, c in walls:
        cells[r][c] = EMPTY
    if walls:
        where = ", ".join(f"(row {r}, col {c})" for r, c in walls)
        changes.append(f"removed {len(walls)} wall(s) at {where} so that t is reachable from s")
