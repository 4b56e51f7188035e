"""The one-line text of an arena of segments: parsing it, and writing it back canonically.

Syntax (``docs/arenas.md``, "Arenas of segments")::

    extent W H; start X Y; heading A; target X Y; wall X1 Y1 X2 Y2; wall ...

Clauses are separated by ``;``. The text starts with ``extent`` (that is how it is told from a
grid); the other clauses may come in any order. ``extent``, ``start`` and ``target`` appear once,
``heading`` at most once (default 0), ``wall`` any number of times; a trailing ``;`` is allowed.
Coordinates are metres in the jgea frame: x to the right, y **downward**, the origin at the
top-left corner, as in JGEA and as a grid reads. A start or target coordinate, or the heading,
may be a range ``LO:HI``; the pose is then drawn by JGEA's rule (``_draw.py``). This module
checks the syntax and the numbers only; ``_segment_arena.py`` checks the geometry.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

from currigen.domains.navigation.arena._grid import GridProblem

KEYWORD = "extent"
"""The word every arena-of-segments text starts with (a grid never can: ``x`` is no cell)."""

MAX_WALLS = 2000
MAX_EXTENT = 20.0
"""Longest side in metres; beyond it the reachability raster would be too coarse to mean much."""

_STARTS = re.compile(rf"\s*{KEYWORD}(\s|$)")
_ARITY = {"extent": 2, "start": 2, "heading": 1, "target": 2, "wall": 4}
_RANGES_ALLOWED = frozenset({"start", "heading", "target"})

Range = tuple[float, float]


def is_segment_text(text: object) -> bool:
    """Whether ``text`` is meant as an arena of segments (it starts with ``extent``)."""
    return isinstance(text, str) and _STARTS.match(text) is not None


@dataclass(frozen=True)
class SegmentSpec:
    """The numbers of an arena-of-segments text, in the jgea frame (metres, y downward).

    Attributes:
        extent: ``(width, height)``.
        start: ``((x_lo, x_hi), (y_lo, y_hi))``.
        heading: ``(lo, hi)`` in radians.
        target: ``((x_lo, x_hi), (y_lo, y_hi))``.
        walls: ``((x1, y1, x2, y2), ...)`` in the order written.
    """

    extent: tuple[float, float]
    start: tuple[Range, Range]
    heading: Range
    target: tuple[Range, Range]
    walls: tuple[tuple[float, float, float, float], ...]

    def text(self) -> str:
        """The canonical text: extent, start, heading (when not 0), target, then the walls."""
        parts = [
            f"{KEYWORD} {_num(self.extent[0])} {_num(self.extent[1])}",
            f"start {_range(self.start[0])} {_range(self.start[1])}",
        ]
        if self.heading != (0.0, 0.0):
            parts.append(f"heading {_range(self.heading)}")
        parts.append(f"target {_range(self.target[0])} {_range(self.target[1])}")
        parts += ["wall " + " ".join(_num(v) for v in wall) for wall in self.walls]
        return "; ".join(parts)


def _num(value: float) -> str:
    # Integers without a trailing ".0"; anything else as repr, the shortest text that reads back
    # as the same double, so a file round-trips bit for bit.
    if value == int(value) and abs(value) < 1e15:
        return str(int(value))
    return repr(value)


def _range(pair: Range) -> str:
    lo, hi = pair
    return _num(lo) if lo == hi else f"{_num(lo)}:{_num(hi)}"


def parse_segment_text(text: str) -> tuple[SegmentSpec | None, list[GridProblem]]:
    """Read the clauses of an arena-of-segments text.

    Returns:
        The spec and no problems, or ``None`` and every problem found (each names the clause,
        the value and the fix).
    """
    problems: list[GridProblem] = []
    found: dict[str, list[tuple]] = {key: [] for key in _ARITY}
    for number, clause in enumerate(text.split(";"), start=1):
        words = clause.split()
        if not words:
            if clause.strip() or number < len(text.split(";")):
                problems.append(
                    _problem("syntax", f"clause {number} is empty; delete the extra ';'")
                )
            continue
        key, values = words[0], words[1:]
        if key not in _ARITY:
            problems.append(
                _problem(
                    "syntax",
                    f"clause {number} starts with {key[:20]!r}; a clause is one of "
                    f"{', '.join(_ARITY)} followed by its numbers",
                )
            )
            continue
        parsed = _values(key, values, number, problems)
        if parsed is not None:
            found[key].append(parsed)
    for key, lo, hi in (("extent", 1, 1), ("start", 1, 1), ("target", 1, 1), ("heading", 0, 1)):
        n = len(found[key])
        if not lo <= n <= hi:
            need = "exactly one" if lo == hi else "at most one"
            problems.append(_problem("count", f"{n} '{key}' clauses; write {need}"))
    if len(found["wall"]) > MAX_WALLS:
        problems.append(_problem("count", f"{len(found['wall'])} walls; keep at most {MAX_WALLS}"))
    if problems:
        return None, problems
    (extent,) = found["extent"]
    heading = found["heading"][0][0] if found["heading"] else (0.0, 0.0)
    spec = SegmentSpec(
        extent=(extent[0][0], extent[1][0]),
        start=found["start"][0],
        heading=heading,
        target=found["target"][0],
        walls=tuple(tuple(v[0] for v in wall) for wall in found["wall"]),
    )
    return spec, _number_problems(spec)


def _values(key: str, words: list[str], number: int, problems: list[GridProblem]):
    arity = _ARITY[key]
    where = f"clause {number} ({key})"
    if len(words) != arity:
        problems.append(
            _problem("syntax", f"{where} has {len(words)} values but needs {arity}: {_usage(key)}")
        )
        return None
    out = []
    for word in words:
        pair = _value(word, ranges=key in _RANGES_ALLOWED)
        if isinstance(pair, str):
            problems.append(_problem("number", f"{where}: {pair}; {_usage(key)}"))
            return None
        out.append(pair)
    return tuple(out)


def _value(word: str, *, ranges: bool) -> Range | str:
    """``(lo, hi)`` of one value, or why it is not a number or a range."""
    pieces = word.split(":")
    if len(pieces) > 2 or (len(pieces) == 2 and not ranges):
        return f"{word[:30]!r} is not a number" + (" or a range LO:HI" if ranges else "")
    values = []
    for piece in pieces:
        try:
            value = float(piece)
        except ValueError:
            return f"{piece[:30]!r} is not a number"
        if not math.isfinite(value):
            return f"{piece[:30]!r} is not a finite number"
        values.append(value)
    lo, hi = values[0], values[-1]
    if lo > hi:
        return f"the range {word[:30]!r} runs backwards; write the smaller end first"
    return (lo, hi)


def _usage(key: str) -> str:
    return {
        "extent": "write 'extent WIDTH HEIGHT' in metres",
        "start": "write 'start X Y', each a number or a range LO:HI",
        "heading": "write 'heading A' in radians, a number or a range LO:HI",
        "target": "write 'target X Y', each a number or a range LO:HI",
        "wall": "write 'wall X1 Y1 X2 Y2' in metres",
    }[key]


def _number_problems(spec: SegmentSpec) -> list[GridProblem]:
    """Extent, ranges and wall ends that lie outside the arena, and walls of no length."""
    width, height = spec.extent
    problems = []
    for side, value in (("width", width), ("height", height)):
        if not 0.0 < value <= MAX_EXTENT:
            problems.append(
                _problem(
                    "extent",
                    f"the {side} {_num(value)} m is out of range; give a positive number of "
                    f"metres up to {_num(MAX_EXTENT)}",
                )
            )
    if problems:
        return problems
    for what, ((xlo, xhi), (ylo, yhi)) in (("start", spec.start), ("target", spec.target)):
        if xlo < 0.0 or xhi > width or ylo < 0.0 or yhi > height:
            problems.append(
                _problem(
                    "outside",
                    f"the {what} {_range((xlo, xhi))} {_range((ylo, yhi))} reaches outside the "
                    f"arena; keep 0 <= x <= {_num(width)} and 0 <= y <= {_num(height)}",
                )
            )
    for k, (x1, y1, x2, y2) in enumerate(spec.walls, start=1):
        text = f"wall {k} ({' '.join(_num(v) for v in (x1, y1, x2, y2))})"
        if min(x1, x2) < 0.0 or max(x1, x2) > width or min(y1, y2) < 0.0 or max(y1, y2) > height:
            problems.append(
                _problem(
                    "outside",
                    f"{text} reaches outside the arena; keep 0 <= x <= {_num(width)} and "
                    f"0 <= y <= {_num(height)}",
                )
            )
        elif x1 == x2 and y1 == y2:
            problems.append(
                _problem("zero_length", f"{text} has no length; give two different ends")
            )
    return problems


def _problem(code: str, message: str) -> GridProblem:
    return GridProblem(code, message)
