"""Arena files: one arena per line, ``name text`` or just ``text``, the text a grid or segments.

Format::

    # whole-line comment
    barrier  eeeeeeeeeeeeeee|...|eeeeeeesseeeeee   # trailing comment
    eeeeeeeeeeeeeee|...                              # unnamed: gets an automatic name
    mazeS2N  extent 1 1; start 0.4:0.6 0.9:0.95; target 0.5 0.1; wall 0 0.35 0.7 0.35
    extent 1 1; start 0.2 0.8; target 0.8 0.2         # an unnamed arena of segments

A line whose first word contains ``|`` is a grid without a name, and one whose first word is
``extent`` an arena of segments without a name (``_segment_text.py``). Otherwise the first word
is the name and the rest of the line is the arena. ``#`` starts a comment anywhere on a line (it
is never part of an arena). Unnamed arenas are called ``<stem>_<k>``, where ``<stem>`` is the
file's stem (``arena`` for text without a file) and ``k`` the 1-based position of the arena in
the file, two digits wide (``expert_03``). A name may appear twice only for the same arena (a
curriculum may repeat one, as the authors' ``trainProgressive`` repeats ``mazeS2N``).

Only ``\n``, ``\r\n`` and ``\r`` end a line. ``str.splitlines`` also splits on form feeds,
U+0085, U+2028 and other separators, which would turn the end of a comment into a live arena
and shift every line number after it; those characters are blanks inside a line here. A
byte-order mark at the start of the text is dropped, and a name must be printable (an invisible
character in a name is reported, not kept).
"""

from __future__ import annotations

import os
import re
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path

from currigen._atomic import atomic_write_text
from currigen._input_errors import CaseSetError
from currigen.domains.navigation.arena._grid import SEPARATOR, ArenaError, GridProblem
from currigen.domains.navigation.arena._parse import AnyArena, parse_arena
from currigen.domains.navigation.arena._segment_text import KEYWORD

MAX_LISTED_LINES = 20
"""Bad lines shown in an error message; the rest are counted (``errors`` keeps them all)."""

MAX_NAME_CHARS = 100
"""Longest arena name: names are printed in tables, plot legends and prompts."""

_LINE_BREAK = re.compile(r"\r\n|\r|\n")
_BYTE_LINE_BREAK = re.compile(rb"\r\n|\r|\n")
_BOM = "\ufeff"


@dataclass(frozen=True)
class LineError:
    """A bad line of an arena file.

    Attributes:
        line: 1-based line number.
        message: What is wrong with the line as a whole.
        problems: The grid problems, when the line held a grid that failed validation.
    """

    line: int
    message: str
    problems: list[GridProblem] = field(default_factory=list)


class ArenaFileError(CaseSetError):
    """An arena file (or text) has bad lines; every bad line is reported, not just the first.

    Attributes:
        source: The file path or a ``<label>`` for text.
        errors: One :class:`LineError` per bad line, in file order.
    """

    def __init__(self, source: str, errors: list[LineError]) -> None:
        self.source = source
        self.errors = list(errors)
        n = len(self.errors)
        lines = [f"{source}: {n} bad line{'s' if n != 1 else ''}"]
        for err in self.errors[:MAX_LISTED_LINES]:
            lines.append(f"  line {err.line}: {err.message}")
            lines += [f"    - {p.message}" for p in err.problems]
        if n > MAX_LISTED_LINES:
            lines.append(f"  ... and {n - MAX_LISTED_LINES} more bad lines (not listed)")
        super().__init__("\n".join(lines))


def parse_arena_text(
    text: str, *, source: str = "<text>", stem: str | None = None
) -> list[AnyArena]:
    """Parse the text of an arena file.

    Args:
        text: File contents.
        source: Where the text came from, used in error messages.
        stem: Prefix of automatic names; defaults to the stem of ``source`` when it is a path,
            else ``"arena"``.

    Returns:
        The arenas in file order.

    Raises:
        ArenaFileError: If any line is bad (every bad line is listed with its line number).
    """
    if stem is None:
        stem = "arena" if source.startswith("<") else Path(source).stem
    arenas: list[AnyArena] = []
    errors: list[LineError] = []
    seen: dict[str, tuple[int, str]] = {}  # name -> (line, text of its arena)
    for number, raw in enumerate(_LINE_BREAK.split(text.removeprefix(_BOM)), start=1):
        content = raw.split("#", 1)[0].strip()
        if not content:
            continue
        first, *rest = content.split(None, 1)
        if SEPARATOR in first or first == KEYWORD:
            name, grid = "", content
        else:
            name, grid = first, "".join(rest)
        if not grid:
            errors.append(
                LineError(
                    number,
                    f"{_short(first)!r} has no arena; write 'name ARENA' or 'ARENA', the arena "
                    "a grid or 'extent W H; ...'",
                )
            )
            continue
        if (bad := _invisible(name) or _too_long(name)) is not None:
            errors.append(LineError(number, bad))
            continue
        name = name or f"{stem}_{len(arenas) + len(errors) + 1:02d}"
        try:
            arena = parse_arena(grid, name=name)
        except ArenaError as exc:
            errors.append(LineError(number, f"arena {_short(name)!r} is invalid", exc.problems))
            continue
        if name in seen and seen[name][1] != arena.text:
            errors.append(
                LineError(
                    number,
                    f"name {_short(name)!r} is already used on line {seen[name][0]} for another "
                    "arena; rename it (a name may repeat only for the same arena)",
                )
            )
            continue
        seen.setdefault(name, (number, arena.text))
        arenas.append(arena)
    if errors:
        raise ArenaFileError(source, errors)
    return arenas


def _short(text: str, limit: int = 40) -> str:
    return text if len(text) <= limit else text[:limit] + "..."


def _too_long(name: str) -> str | None:
    if len(name) <= MAX_NAME_CHARS:
        return None
    return (
        f"the name {_short(name)!r} has {len(name):,} characters; shorten it to at most "
        f"{MAX_NAME_CHARS} (names are printed in tables, plots and prompts)"
    )


def _invisible(name: str) -> str | None:
    """Why ``name`` is unusable (it holds a control or invisible character), or None."""
    for i, ch in enumerate(name):
        if not ch.isprintable():
            return (
                f"the name {_short(name)!r} holds the invisible character U+{ord(ch):04X} at "
                f"position {i + 1}; delete it (names are printed in plots and prompts)"
            )
    return None


def load_arenas(path: str | os.PathLike[str]) -> list[AnyArena]:
    """Read an arena file (UTF-8).

    Args:
        path: File path.

    Returns:
        The arenas in file order; unnamed ones are named after the file's stem.

    Raises:
        FileNotFoundError: If the file does not exist.
        ArenaFileError: If any line is bad, or the file is not UTF-8 text (the first line with a
            byte that is not UTF-8 is named).
    """
    path = Path(path)
    data = path.read_bytes()
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = len(_BYTE_LINE_BREAK.findall(data, 0, exc.start)) + 1
        message = (
            f"byte 0x{data[exc.start]:02x} is not UTF-8 text; save the file as UTF-8 "
            "(arena files hold only names, grids, numbers and # comments)"
        )
        raise ArenaFileError(str(path), [LineError(line, message)]) from None
    return parse_arena_text(text, source=str(path))


def dump_arenas(arenas: Iterable[AnyArena], *, header: str | None = None) -> str:
    """Format arenas as arena-file text, one ``name text`` line each.

    Args:
        arenas: Arenas to write; an unnamed arena is written as a bare grid.
        header: Optional text written first as ``#`` comment lines.

    Returns:
        The file text, ending with a newline.
    """
    lines = [f"# {line}".rstrip() for line in header.splitlines()] if header else []
    for arena in arenas:
        lines.append(f"{arena.name} {arena.text}" if arena.name else arena.text)
    return "\n".join(lines) + "\n"


def save_arenas(
    arenas: Iterable[AnyArena], path: str | os.PathLike[str], *, header: str | None = None
) -> None:
    """Write arenas to a file atomically (a temporary file in the same folder, then a rename).

    Args:
        arenas: Arenas to write.
        path: Destination; its folder must exist.
        header: Optional comment text for the top of the file.
    """
    atomic_write_text(Path(path), dump_arenas(arenas, header=header))
