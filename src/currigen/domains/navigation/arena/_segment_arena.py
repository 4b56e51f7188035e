""":class:`SegmentArena`, an arena of walls at any angle, and :func:`parse_segments`.

The text is written in the jgea frame (metres, y downward, as the authors' code and the grid's
rows read); :attr:`SegmentArena.segments`, ``start`` and ``target`` are the paper frame (y
upward, ``y_paper = height - y``), the arrays today's kernel packs, exactly as for a grid
:class:`~currigen.domains.navigation.arena.Arena`.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np

from currigen.domains.navigation.arena._draw import draw_pose
from currigen.domains.navigation.arena._grid import ArenaError, GridProblem
from currigen.domains.navigation.arena._kernel_geometry import (
    JGEA_CELL_SIZE,
    ArenaGeometry,
    check_cell_size,
    jgea_frame,
    paper_frame,
)
from currigen.domains.navigation.arena._reach import ROBOT_RADIUS, clearance, solvable
from currigen.domains.navigation.arena._segment_text import (
    SegmentSpec,
    is_segment_text,
    parse_segment_text,
)


@dataclass(frozen=True, eq=False, repr=False)
class SegmentArena:
    """A validated arena of straight walls at any angle, with its pose drawn as JGEA draws it.

    Build one with :func:`parse_segments` (or read an arena file). Arrays are read-only. Two
    arenas are equal, and hash alike, when their names and canonical texts are equal.

    Attributes:
        name: Short label used in files, plots and prompts; may be empty.
        text: Canonical one-line text (``extent W H; start X Y; ...``), jgea frame.
        spec: The numbers of the text: extent, ranges and walls, jgea frame.
        segments: ``(4 + n, 4)`` paper frame: the frame (bottom, right, top, left), then the
            walls in the order written.
        start: ``(2,)`` the drawn start, paper frame.
        target: ``(2,)`` the drawn target, paper frame.
    """

    name: str
    text: str
    spec: SegmentSpec = field(repr=False)
    segments: np.ndarray = field(repr=False)
    start: np.ndarray = field(repr=False)
    target: np.ndarray = field(repr=False)
    _jgea: ArenaGeometry = field(repr=False)

    @property
    def extent(self) -> tuple[float, float]:
        """``(width, height)`` in metres."""
        return self.spec.extent

    @property
    def walls(self) -> np.ndarray:
        """``(n, 4)`` the walls without the frame, paper frame (a read-only view)."""
        return self.segments[4:]

    @property
    def has_ranges(self) -> bool:
        """Whether the start, the heading or the target is a range rather than a point."""
        pairs = (*self.spec.start, self.spec.heading, *self.spec.target)
        return any(lo != hi for lo, hi in pairs)

    def paper_geometry(self) -> ArenaGeometry:
        """The geometry in the paper frame (y upward), as today's kernel packs it."""
        return ArenaGeometry(
            segments=self.segments,
            start=self.start,
            heading=0.0 - self._jgea.heading,
            target=self.target,
            extent=self.extent,
            y_down=False,
        )

    def jgea_geometry(self, cell_size: float = JGEA_CELL_SIZE) -> ArenaGeometry:
        """The geometry in the jgea frame (metres, y downward), the text's own numbers.

        Args:
            cell_size: Checked but unused: an arena of segments has no cells (it is accepted so
                that grid and segment arenas are called alike).
        """
        check_cell_size(cell_size)
        return self._jgea

    def with_name(self, name: str) -> SegmentArena:
        """The same arena under another name."""
        return _build(self.spec, name)

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, SegmentArena):
            return NotImplemented
        return (self.name, self.text) == (other.name, other.text)

    def __hash__(self) -> int:
        return hash((self.name, self.text))

    def __repr__(self) -> str:
        return f"SegmentArena(name={self.name!r}, text={self.text!r})"

    def __str__(self) -> str:
        return (f"{self.name}\n" if self.name else "") + self.text

    def __reduce__(self) -> tuple:
        # Rebuilt from text in worker processes; the text was checked when it was first read.
        return (_from_pickle, (self.text, self.name))


def _from_pickle(text: str, name: str) -> SegmentArena:
    spec, problems = parse_segment_text(text)
    if spec is None or problems:
        raise ArenaError(problems, name=name)
    return _build(spec, name)


def parse_segments(text: str, *, name: str = "") -> SegmentArena:
    """Validate an arena-of-segments text and build its :class:`SegmentArena`.

    Checks, beyond the syntax: the extent and every range and wall end lie inside the arena;
    the drawn start and target are farther than the robot radius (0.02 m) from every wall and
    the frame, and differ; and the target is reachable (``_reach.py`` says what that means).

    Raises:
        ArenaError: Listing every problem found.
    """
    if not is_segment_text(text):
        problem = GridProblem("syntax", "an arena of segments starts with 'extent WIDTH HEIGHT'")
        raise ArenaError([problem], name=name)
    spec, problems = parse_segment_text(text)
    if spec is None or problems:
        raise ArenaError(problems, name=name)
    arena = _build(spec, name)
    problems = geometry_problems(arena.text)
    if problems:
        raise ArenaError(list(problems), name=name)
    return arena


def _build(spec: SegmentSpec, name: str) -> SegmentArena:
    width, height = spec.extent
    (sx, sy, heading, tx, ty) = draw_pose(*spec.start, spec.heading, *spec.target)
    walls = np.array(spec.walls, dtype=np.float64).reshape(-1, 4)
    jgea = ArenaGeometry(
        segments=np.concatenate([jgea_frame(width, height), walls]),
        start=[sx, sy],
        heading=heading,
        target=[tx, ty],
        extent=spec.extent,
        y_down=True,
    )
    flipped = walls.copy()
    flipped[:, [1, 3]] = height - walls[:, [1, 3]]
    return SegmentArena(
        name=name,
        text=spec.text(),
        spec=spec,
        segments=_read_only(np.concatenate([paper_frame(width, height), flipped])),
        start=_read_only(np.array([sx, height - sy])),
        target=_read_only(np.array([tx, height - ty])),
        _jgea=jgea,
    )


def _read_only(array: np.ndarray) -> np.ndarray:
    array.flags.writeable = False
    return array


@lru_cache(maxsize=1024)
def geometry_problems(text: str) -> tuple[GridProblem, ...]:
    """The geometric problems of a canonical text whose numbers are valid (cached by text:
    every stage of a run reads its arenas again)."""
    spec, _ = parse_segment_text(text)
    assert spec is not None
    geometry = _build(spec, "").jgea_geometry()
    problems = []
    # The start needs room for the disc, or the robot can never move; the target only needs to
    # be off the walls (the robot reaches it when its centre comes close).
    for what, point, keep in (
        ("start", geometry.start, ROBOT_RADIUS),
        ("target", geometry.target, 0.0),
    ):
        distances = clearance_each(point, geometry.segments)
        k = int(np.argmin(distances))
        if distances[k] <= keep:
            where = (
                f"within the robot's radius {ROBOT_RADIUS} m; move it farther than "
                f"{ROBOT_RADIUS} m from every wall"
                if keep
                else "on it; move it off the wall"
            )
            problems.append(
                GridProblem(
                    "on_wall",
                    f"the {what} at ({_at(point)}) is {distances[k]:.3f} m from "
                    f"{_segment_label(k)}, {where}",
                )
            )
    if not problems and np.array_equal(geometry.start, geometry.target):
        problems.append(
            GridProblem("same_place", "the start and the target are the same point; move one")
        )
    if not problems and not solvable(
        geometry.segments, geometry.extent, geometry.start, geometry.target
    ):
        problems.append(
            GridProblem(
                "unreachable",
                f"the target at ({_at(geometry.target)}) is not reachable from the start at "
                f"({_at(geometry.start)}): no path keeps the robot's disc clear of the walls; "
                "open a gap at least 0.06 m wide (the robot is 0.04 m across) or remove a wall",
            )
        )
    return tuple(problems)


def clearance_each(point: np.ndarray, segments: np.ndarray) -> np.ndarray:
    """``(n,)`` distance from ``point`` to each segment."""
    return np.array([clearance(np.asarray(point)[None, :], seg[None, :])[0] for seg in segments])


def _segment_label(k: int) -> str:
    return "the frame" if k < 4 else f"wall {k - 3}"


def _at(point: np.ndarray) -> str:
    return f"{float(point[0]):.4g}, {float(point[1]):.4g}"
