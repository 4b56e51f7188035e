"""The :class:`Arena` value and :func:`parse_grid`, the only way to build one from text."""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from functools import cached_property

import numpy as np

from currigen.domains.navigation.arena._geometry import arena_segments, cell_centre
from currigen.domains.navigation.arena._grid import (
    SEPARATOR,
    START,
    TARGET,
    WALL,
    ArenaError,
    Cell,
    GridProblem,
    find_problems,
    split_rows,
)
from currigen.domains.navigation.arena._kernel_geometry import (
    JGEA_CELL_SIZE,
    ArenaGeometry,
    jgea_grid_geometry,
)


def _frozen(array: np.ndarray) -> np.ndarray:
    out = np.array(array, dtype=np.float64)  # a private copy, so nobody else can write to it
    out.flags.writeable = False
    return out


@dataclass(frozen=True, eq=False, repr=False)
class Arena:
    """A validated 15 x 15 arena with its geometry in metres.

    Build one with :func:`parse_grid` (or the file and generator functions); the fields are
    consistent by construction. Arrays are read-only. Two arenas are equal, and hash alike, when
    their names and grids are equal.

    Attributes:
        name: Short label used in files, plots and prompts; may be empty.
        grid: Canonical grid string: 15 rows of 15 characters joined by ``|``.
        start_cell: ``(row, col)`` of the ``s`` cell, row 0 at the top.
        target_cell: ``(row, col)`` of the ``t`` cell.
        start: ``(2,)`` float64 start position ``(x, y)`` in metres (the cell centre).
        target: ``(2,)`` float64 target position in metres.
        segments: ``(n, 4)`` float64 ``x1, y1, x2, y2`` in metres; rows 0-3 are the frame
            (bottom, right, top, left), then one row per wall run.
    """

    name: str
    grid: str
    start_cell: Cell
    target_cell: Cell
    start: np.ndarray = field(repr=False)
    target: np.ndarray = field(repr=False)
    segments: np.ndarray = field(repr=False)

    def __post_init__(self) -> None:
        for attr in ("start", "target", "segments"):
            object.__setattr__(self, attr, _frozen(getattr(self, attr)))

    @property
    def rows(self) -> list[str]:
        """The 15 row strings, row 0 (top) first."""
        return self.grid.split(SEPARATOR)

    @cached_property
    def wall_mask(self) -> np.ndarray:
        """``(15, 15)`` read-only bool array, ``True`` where the cell is a wall; ``[row, col]``."""
        mask = np.array([[ch == WALL for ch in row] for row in self.rows], dtype=bool)
        mask.flags.writeable = False
        return mask

    @property
    def walls(self) -> np.ndarray:
        """``(n - 4, 4)`` wall segments without the frame (a read-only view)."""
        return self.segments[4:]

    @property
    def text(self) -> str:
        """The arena as one line of text (its grid): what arena files and run records hold."""
        return self.grid

    @property
    def extent(self) -> tuple[float, float]:
        """``(width, height)`` in metres in the paper frame: the unit square."""
        return (1.0, 1.0)

    def paper_geometry(self) -> ArenaGeometry:
        """The geometry today's (paper) kernel simulates: y upward, cell side 1/15 m.

        Its arrays are :attr:`segments`, :attr:`start` and :attr:`target` themselves; the
        heading is 0.
        """
        return ArenaGeometry(
            segments=self.segments,
            start=self.start,
            heading=0.0,
            target=self.target,
            extent=self.extent,
            y_down=False,
        )

    def jgea_geometry(self, cell_size: float = JGEA_CELL_SIZE) -> ArenaGeometry:
        """The geometry JGEA's ``fromString`` builds from this grid: metres, y downward.

        Args:
            cell_size: Cell side in metres (JGEA's default 0.1, so the arena is 1.5 m a side).

        Raises:
            ValueError: ``cell_size`` is not a positive number.
        """
        return jgea_grid_geometry(tuple(self.rows), cell_size)

    def with_name(self, name: str) -> Arena:
        """The same arena under another name."""
        return replace(self, name=name)

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Arena):
            return NotImplemented
        return (self.name, self.grid) == (other.name, other.grid)

    def __hash__(self) -> int:
        return hash((self.name, self.grid))

    def __repr__(self) -> str:
        return f"Arena(name={self.name!r}, grid={self.grid!r})"

    def __str__(self) -> str:
        header = f"{self.name}\n" if self.name else ""
        return header + "\n".join(self.rows)

    def __reduce__(self) -> tuple:
        # Rebuild from text when unpickled (e.g. in worker processes) so arrays stay read-only.
        return (_from_pickle, (self.grid, self.name))


def _from_pickle(grid: str, name: str) -> Arena:
    return parse_grid(grid, name=name)


def parse_grid(text: str, *, name: str = "") -> Arena:
    """Validate a grid string and build its :class:`Arena`.

    The grid is 15 rows of 15 characters joined by ``|``; whitespace around the whole text and
    around each row is ignored. Cells are lowercase ``s`` (start, exactly one), ``t`` (target,
    exactly one), ``w`` (wall) and ``e`` (empty), and ``t`` must be reachable from ``s`` by a
    4-connected path through non-wall cells.

    Args:
        text: The grid string.
        name: Name of the arena.

    Returns:
        The arena, with its grid in canonical form.

    Raises:
        ArenaError: Listing every problem found (never any other exception, for any string).
    """
    if not isinstance(text, str):
        problem = GridProblem("type", f"the grid must be a string, not {type(text).__name__}")
        raise ArenaError([problem], name=str(name))
    rows = split_rows(text)
    problems = find_problems(rows)
    if problems:
        raise ArenaError(problems, name=name)
    start_cell = _find(rows, START)
    target_cell = _find(rows, TARGET)
    return Arena(
        name=name,
        grid=SEPARATOR.join(rows),
        start_cell=start_cell,
        target_cell=target_cell,
        start=cell_centre(start_cell),
        target=cell_centre(target_cell),
        segments=arena_segments(rows),
    )


def _find(rows: list[str], char: str) -> Cell:
    return next((r, row.index(char)) for r, row in enumerate(rows) if char in row)
