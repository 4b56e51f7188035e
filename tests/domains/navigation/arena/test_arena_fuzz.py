"""Property tests: no input string makes the parsers fail in an unexpected way."""

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from currigen.domains.navigation.arena import (
    ArenaError,
    ArenaFileError,
    minimal_repair,
    parse_arena_text,
    parse_grid,
)

# Mostly grid-like noise, so the deeper checks (counts, reachability) are reached often.
NEAR_GRID_CHARS = "stwe" * 8 + "|" * 3 + "STWE x#.\n\t\r"
near_grid_text = st.text(alphabet=NEAR_GRID_CHARS, max_size=300)
grid_shaped = st.lists(
    st.text(alphabet="eeeeeewwwst", min_size=13, max_size=16), min_size=13, max_size=16
).map("|".join)
any_text = st.one_of(st.text(max_size=300), near_grid_text, grid_shaped)

FUZZ = settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])


@FUZZ
@given(any_text)
def test_parse_grid_returns_an_arena_or_raises_arena_error_for_any_text(text):
    try:
        arena = parse_grid(text)
    except ArenaError as exc:
        assert exc.problems and all(p.message in str(exc) for p in exc.problems)
    else:
        assert parse_grid(arena.grid) == arena


@FUZZ
@given(any_text)
def test_minimal_repair_turns_any_text_into_a_valid_arena(text):
    arena, changes = minimal_repair(text, name="r")
    assert parse_grid(arena.grid, name="r") == arena
    assert all(isinstance(c, str) and c for c in changes)


@FUZZ
@given(grid_shaped)
def test_repair_changes_nothing_exactly_when_the_grid_is_already_valid(text):
    arena, changes = minimal_repair(text)
    try:
        valid = parse_grid(text)
    except ArenaError:
        assert changes
    else:
        assert arena == valid and changes == []


@settings(max_examples=150, deadline=None)
@given(st.lists(st.one_of(any_text, st.just("# c"), grid_shaped.map(lambda g: f"n {g}"))))
def test_arena_file_parser_returns_arenas_or_raises_arena_file_error(lines):
    try:
        parse_arena_text("\n".join(lines))
    except ArenaFileError as exc:
        assert exc.errors and all(e.line >= 1 for e in exc.errors)
