"""Fuzz: grids and arena files.

Invariant: every text either parses into arenas that the independent validator accepts (with
the same canonical grid), or raises ArenaError / ArenaFileError; never another exception, never
an invalid arena accepted, never a valid one rejected, and the error message stays short.
"""

from __future__ import annotations

import re

import pytest
from hypothesis import given
from hypothesis import strategies as st
from oracles import canonical_grid
from strategies import HOSTILE_CHARS, any_grid_text, damaged_grids, well_formed_grids

from currigen.domains.navigation.arena import (
    ArenaError,
    ArenaFileError,
    load_arenas,
    minimal_repair,
    parse_grid,
)
from reliability import checked, fuzz_settings

QUICK = 200


@pytest.fixture(scope="module")
def scratch(tmp_path_factory):
    """One folder for every example's file (a fresh folder per example is slow)."""
    return tmp_path_factory.mktemp("files")


@fuzz_settings(QUICK)
@given(any_grid_text)
def test_a_grid_is_accepted_exactly_when_the_independent_validator_accepts_it(text):
    with checked("fuzz.grids"):
        expected = canonical_grid(text)
        try:
            arena = parse_grid(text, name="g")
        except ArenaError as exc:
            assert expected is None, "a valid grid was rejected"
            assert exc.problems
            assert len(str(exc).splitlines()) <= 40, "the message must stay a few lines"
        else:
            assert expected is not None, "an invalid grid was accepted"
            assert arena.grid == expected


@fuzz_settings(QUICK)
@given(any_grid_text)
def test_minimal_repair_turns_any_text_into_an_arena_the_validator_accepts(text):
    with checked("fuzz.repair"):
        arena, changes = minimal_repair(text, name="r")
        assert canonical_grid(arena.grid) == arena.grid
        assert (changes == []) <= (canonical_grid(text) == text)


# Arena files --------------------------------------------------------------------------------
_NAMES = st.sampled_from(["barrier", "u_trap", "maze", "x", "dup", "dup"])
_BREAKS = st.sampled_from(["\n", "\r\n", "\r"])
_HIDING = st.sampled_from(["\u2028", "\u2029", "\x85", "\x0c", "\x0b", "\x1c", "\x1d", "\x1e"])


@st.composite
def arena_lines(draw) -> tuple[str, str | None, str | None]:
    """One line of an arena file, with the name and grid it should yield (None: no arena)."""
    kind = draw(st.sampled_from(["named", "named", "bare", "comment", "blank", "junk", "hidden"]))
    grid = draw(st.one_of(well_formed_grids, damaged_grids())).replace("\n", "|")
    grid = grid.replace("\r", " ")
    if kind == "named":
        name = draw(_NAMES)
        tail = draw(st.sampled_from(["", "   # note", "\t#x|y"]))
        return f"{name} {grid}{tail}", name, grid
    if kind == "bare":
        return f"{grid}", "", grid
    if kind == "comment":
        return "#" + draw(st.text(max_size=30)).replace("\n", " ").replace("\r", " "), None, None
    if kind == "blank":
        return draw(st.sampled_from(["", "   ", "\t", "\u2028", "\x0c"])), None, None
    if kind == "hidden":
        # Text after a Unicode separator in a comment is still the comment.
        return f"# see {draw(_HIDING)}x {grid}", None, None
    junk = draw(st.text(alphabet=HOSTILE_CHARS + "abc", min_size=1, max_size=30))
    return junk.replace("\n", " ").replace("\r", " "), "?", junk


def _expected(lines: list[tuple[str, str | None, str | None]], stem: str):
    """The arenas an arena file of these lines holds, and its bad line numbers (1-based)."""
    arenas, bad, seen = [], [], {}
    for number, (raw, _, _) in enumerate(lines, start=1):
        content = raw.split("#", 1)[0].strip()
        if not content:
            continue
        first, *rest = content.split(None, 1)
        name, grid = ("", content) if "|" in first else (first, "".join(rest))
        auto = f"{stem}_{len(arenas) + len(bad) + 1:02d}"
        if not grid or not name.isprintable():
            bad.append(number)
            continue
        name = name or auto
        canonical = canonical_grid(grid)
        # A name may repeat only for the same arena (the authors' curriculum has one twice).
        if canonical is None or seen.setdefault(name, canonical) != canonical:
            bad.append(number)
        else:
            arenas.append((name, canonical))
    return arenas, bad


@fuzz_settings(QUICK // 2)
@given(
    st.lists(arena_lines(), max_size=12),
    _BREAKS,
    st.booleans(),
    st.sampled_from([None, b"\xff", b"\xc3(", b"\xe9"]),
)
def test_an_arena_file_yields_exactly_its_valid_lines_or_names_every_bad_one(
    scratch, lines, line_break, bom, bad_bytes
):
    with checked("fuzz.arena_files"):
        path = scratch / "set.txt"
        data = line_break.join(raw for raw, _, _ in lines).encode("utf-8")
        if bom:
            data = b"\xef\xbb\xbf" + data
        if bad_bytes is not None:
            data += line_break.encode() + b"# " + bad_bytes
        path.write_bytes(data)
        if not bom and lines and lines[0][0].startswith("\ufeff"):
            # A first line that starts with U+FEFF starts the file with the UTF-8 byte-order
            # mark, which the reader drops (a second one, after a real mark, stays).
            lines = [(lines[0][0][1:], *lines[0][1:]), *lines[1:]]
        expected, bad = _expected(lines, "set")
        try:
            arenas = load_arenas(path)
        except ArenaFileError as exc:
            assert exc.source == str(path)
            if bad_bytes is not None:
                (error,) = exc.errors
                assert error.line == max(len(lines), 1) + 1 and "UTF-8" in error.message
                return
            assert [e.line for e in exc.errors] == bad
            message = str(exc)
            listed = [int(n) for n in re.findall(r"^  line (\d+):", message, flags=re.M)]
            assert listed == bad[:20]
        else:
            assert bad_bytes is None and not bad, "a bad line was accepted"
            assert [(a.name, a.grid) for a in arenas] == expected
