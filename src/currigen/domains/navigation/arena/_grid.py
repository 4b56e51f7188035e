"""The 15 x 15 text grid: validation problems, flood fill and the fewest-walls path.

This module knows only about characters and cells. Geometry (metres, segments) lives in
``_geometry.py``; the :class:`~currigen.domains.navigation.arena.Arena` value lives in
``_arena.py``.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass

from currigen._input_errors import CaseInputError

SIZE = 15
"""Rows and columns of every arena grid."""

MAX_LISTED = SIZE
"""Problems of one kind listed one by one; the rest are counted (a pasted megabyte of text
must give a readable answer, not a line per cell)."""

START, TARGET, WALL, EMPTY = "s", "t", "w", "e"
CELL_CHARS = frozenset("stwe")
SEPARATOR = "|"

Cell = tuple[int, int]
"""A grid cell as ``(row, col)``; row 0 is the top row."""

# Neighbour order is fixed so that every search in this package is deterministic.
_STEPS: tuple[Cell, ...] = ((-1, 0), (0, 1), (1, 0), (0, -1))

# Characters that people and language models commonly write instead of ours, with the fix.
_HINTS: dict[str, str] = {
    ".": "use 'e' for an empty cell",
    "0": "use 'e' for an empty cell",
    "_": "use 'e' for an empty cell",
    "-": "use 'e' for an empty cell",
    " ": "use 'e' for an empty cell; rows must not contain spaces",
    "#": "use 'w' for a wall",
    "1": "use 'w' for a wall",
    "x": "use 'w' for a wall",
    "\n": "join rows with '|', not with line breaks",
}


@dataclass(frozen=True)
class GridProblem:
    """One thing wrong with a grid string.

    Attributes:
        code: Machine-readable kind: ``"type"``, ``"empty"``, ``"row_count"``, ``"row_length"``,
            ``"unknown_char"``, ``"start_count"``, ``"target_count"`` or ``"unreachable"``.
        message: Human-readable description that names the position and the fix.
        row: Row index the problem is at (0 = top), or ``None`` when it concerns the whole grid.
        col: Column index, or ``None``.
    """

    code: str
    message: str
    row: int | None = None
    col: int | None = None

    def __str__(self) -> str:
        return self.message


class ArenaError(CaseInputError):
    """A grid string is not a valid arena.

    Attributes:
        problems: Every problem found, in a stable order (shape, characters, counts, path).
        name: Name of the arena that was being parsed, possibly empty.
    """

    def __init__(self, problems: list[GridProblem], *, name: str = "") -> None:
        self.problems = list(problems)
        self.name = name
        what = f"arena {name!r}" if name else "arena grid"
        n = len(self.problems)
        lines = [f"{what} is invalid ({n} problem{'s' if n != 1 else ''}):"]
        lines += [f"  - {p.message}" for p in self.problems]
        super().__init__("\n".join(lines))


def split_rows(text: str) -> list[str]:
    """Split a grid string into rows, ignoring whitespace around the whole text and each row."""
    return [row.strip() for row in text.strip().split(SEPARATOR)]


def find_problems(rows: list[str]) -> list[GridProblem]:
    """Return every problem of a grid given as rows, or an empty list if it is a valid arena.

    Args:
        rows: Row strings, as returned by :func:`split_rows`.

    Returns:
        Problems in a stable order: row count, row lengths, unknown characters, start and target
        counts, and finally reachability (checked only when the shape and counts are right).
    """
    if rows == [""]:
        return [
            GridProblem(
                "empty",
                f"the grid is empty; write {SIZE} rows of {SIZE} characters from 's t w e' "
                f"joined by '|'",
            )
        ]
    problems: list[GridProblem] = []
    if len(rows) != SIZE:
        fix = "add" if len(rows) < SIZE else "remove"
        hint = "; remove the trailing '|'" if len(rows) == SIZE + 1 and rows[-1] == "" else ""
        problems.append(
            GridProblem(
                "row_count",
                f"the grid has {_n(len(rows), 'row')} but needs exactly {SIZE}: "
                f"{fix} {_n(abs(SIZE - len(rows)), 'row')}{hint}",
            )
        )
    wrong_length = [
        GridProblem(
            "row_length",
            f"row {r} has {_n(len(row), 'character')} but needs exactly {SIZE}: "
            f"{'add' if len(row) < SIZE else 'remove'} {_n(abs(SIZE - len(row)), 'character')}",
            row=r,
        )
        for r, row in enumerate(rows)
        if len(row) != SIZE
    ]
    problems += _capped(wrong_length, "rows have the wrong length")
    unknown = [p for r, row in enumerate(rows) if (p := _unknown_in_row(r, row)) is not None]
    problems += _capped(unknown, "rows hold unknown characters")
    starts = _positions(rows, START)
    targets = _positions(rows, TARGET)
    for code, char, label, found in (
        ("start_count", START, "start", starts),
        ("target_count", TARGET, "target", targets),
    ):
        if len(found) != 1:
            problems.append(GridProblem(code, _count_message(char, label, found)))
    shape_ok = len(rows) == SIZE and all(len(row) == SIZE for row in rows)
    if shape_ok and len(starts) == 1 and len(targets) == 1:
        start, target = starts[0], targets[0]
        if target not in reachable(rows, start):
            problems.append(_unreachable_problem(rows, start, target))
    return problems


def reachable(rows: list[str], start: Cell) -> set[Cell]:
    """Cells reachable from ``start`` by 4-connected steps through non-wall cells.

    Args:
        rows: Row strings; rows may have different lengths (missing cells are outside).
        start: ``(row, col)`` to flood from.

    Returns:
        The set of reachable cells, ``start`` included.
    """
    seen = {start}
    queue = deque([start])
    while queue:
        r, c = queue.popleft()
        for dr, dc in _STEPS:
            nr, nc = r + dr, c + dc
            if (nr, nc) in seen or not _inside(rows, nr, nc) or rows[nr][nc] == WALL:
                continue
            seen.add((nr, nc))
            queue.append((nr, nc))
    return seen


def fewest_walls_path(rows: list[str], start: Cell, goal: Cell) -> list[Cell]:
    """Wall cells to clear so that ``goal`` becomes reachable from ``start``, as few as possible.

    A 0-1 breadth-first search: stepping into a wall cell costs 1, any other cell costs 0. Ties
    are broken by the fixed neighbour order (up, right, down, left), so the answer is
    deterministic.

    Args:
        rows: A rectangular grid (all rows the same length).
        start: ``(row, col)`` of the start.
        goal: ``(row, col)`` of the goal.

    Returns:
        The wall cells on one cheapest path, from the start side to the goal side; empty when
        the goal is already reachable.
    """
    inf = len(rows) * len(rows[0]) + 1
    cost = {start: 0}
    parent: dict[Cell, Cell] = {}
    queue = deque([start])
    done: set[Cell] = set()
    while queue:
        cell = queue.popleft()
        if cell in done:
            continue
        done.add(cell)
        if cell == goal:
            break
        r, c = cell
        for dr, dc in _STEPS:
            nxt = (r + dr, c + dc)
            if not _inside(rows, *nxt):
                continue
            step = 1 if rows[nxt[0]][nxt[1]] == WALL else 0
            if cost[cell] + step < cost.get(nxt, inf):
                cost[nxt] = cost[cell] + step
                parent[nxt] = cell
                # 0-cost moves go to the front so cells pop in order of cost.
                (queue.appendleft if step == 0 else queue.append)(nxt)
    path = [goal]
    while path[-1] != start:
        path.append(parent[path[-1]])
    return [cell for cell in reversed(path) if rows[cell[0]][cell[1]] == WALL]


def _inside(rows: list[str], r: int, c: int) -> bool:
    return 0 <= r < len(rows) and 0 <= c < len(rows[r])


def _positions(rows: list[str], char: str) -> list[Cell]:
    return [(r, c) for r, row in enumerate(rows) for c, ch in enumerate(row) if ch == char]


def _hint(ch: str) -> str:
    if ch in _HINTS:
        return _HINTS[ch]
    if ch.lower() in CELL_CHARS:
        return f"cells are lowercase: use {ch.lower()!r}"
    return "use only 's' (start), 't' (target), 'w' (wall) or 'e' (empty)"


def _n(count: int, word: str) -> str:
    return f"{count} {word}{'' if count == 1 else 's'}"


def _fmt(cells: list[Cell], limit: int = 6) -> str:
    shown = ", ".join(f"(row {r}, col {c})" for r, c in cells[:limit])
    return shown + (f" and {len(cells) - limit} more" if len(cells) > limit else "")


def _capped(problems: list[GridProblem], what: str) -> list[GridProblem]:
    """The first :data:`MAX_LISTED` problems, then one that counts the others."""
    if len(problems) <= MAX_LISTED:
        return problems
    rest = len(problems) - MAX_LISTED
    more = GridProblem(problems[0].code, f"{rest} more {what} (not listed one by one)")
    return [*problems[:MAX_LISTED], more]


def _unknown_in_row(r: int, row: str) -> GridProblem | None:
    """One problem for all unknown characters of a row, grouped by character."""
    cols: dict[str, list[int]] = {}
    for c, ch in enumerate(row):
        if ch not in CELL_CHARS:
            cols.setdefault(ch, []).append(c)
    if not cols:
        return None
    first = min(cs[0] for cs in cols.values())
    n = sum(len(cs) for cs in cols.values())
    if n == 1:
        ((ch, _),) = cols.items()
        message = f"row {r}, col {first}: unknown character {ch!r}; {_hint(ch)}"
        return GridProblem("unknown_char", message, row=r, col=first)
    chars = list(cols)[:5]
    where = "; ".join(f"{ch!r} at {_col_ranges(cols[ch])}" for ch in chars)
    if len(cols) > len(chars):
        where += f"; and {len(cols) - len(chars)} other characters"
    hints = "; ".join(dict.fromkeys(_hint(ch) for ch in chars))
    message = f"row {r}: {n} unknown characters ({where}); {hints}"
    return GridProblem("unknown_char", message, row=r, col=first)


def _col_ranges(cols: list[int], limit: int = 4) -> str:
    """``[0, 1, 2, 5]`` -> ``"cols 0-2, 5"`` (ascending input)."""
    runs: list[list[int]] = []
    for c in cols:
        if runs and c == runs[-1][1] + 1:
            runs[-1][1] = c
        else:
            runs.append([c, c])
    text = ", ".join(f"{a}-{b}" if b > a else f"{a}" for a, b in runs[:limit])
    more = f" and {len(runs) - limit} more runs" if len(runs) > limit else ""
    return f"col{'s' if len(cols) > 1 else ''} {text}{more}"


def _count_message(char: str, label: str, found: list[Cell]) -> str:
    if not found:
        return f"no {label} cell: put exactly one {char!r} on an empty cell"
    return (
        f"{len(found)} {label} cells at {_fmt(found)}: keep exactly one {char!r} "
        f"and turn the others into 'e'"
    )


def _unreachable_problem(rows: list[str], start: Cell, target: Cell) -> GridProblem:
    walls = fewest_walls_path(rows, start, target)
    return GridProblem(
        "unreachable",
        f"the target t at (row {target[0]}, col {target[1]}) is not reachable from the start s "
        f"at (row {start[0]}, col {start[1]}) by a 4-connected path through non-wall cells; "
        f"the fewest walls to remove are {_n(len(walls), 'cell')}: turn {_fmt(walls)} into 'e'",
        row=target[0],
        col=target[1],
    )
