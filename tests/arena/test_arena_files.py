"""Arena files: names, comments, every bad line reported, round trips, atomic saves."""

import pytest
from arena_grids import make_grid

from currigen.arena import (
    ArenaFileError,
    dump_arenas,
    load_arenas,
    parse_arena_text,
    parse_grid,
    save_arenas,
)

A = make_grid(start=(0, 0), target=(14, 14))
B = make_grid([(7, c) for c in range(2, 13)], start=(12, 7), target=(2, 7))


def test_comments_blank_lines_named_and_unnamed_grids_are_read_in_order():
    text = f"# a set\n\nfirst {A}   # trailing comment\n\t{B}\n   # indented comment\n"
    arenas = parse_arena_text(text)
    assert [a.name for a in arenas] == ["first", "arena_02"]
    assert [a.grid for a in arenas] == [A, B]


def test_unnamed_arenas_are_named_after_the_file_stem(tmp_path):
    path = tmp_path / "my_set.txt"
    path.write_text(f"{A}\n{B}\n")
    assert [a.name for a in load_arenas(path)] == ["my_set_01", "my_set_02"]


def test_every_bad_line_is_reported_with_its_line_number_and_grid_problems():
    text = f"good {A}\nbad eee|eee\n# fine\nalso_bad {A.replace('t', 'e')}\n"
    with pytest.raises(ArenaFileError) as info:
        parse_arena_text(text, source="set.txt")
    errors = info.value.errors
    assert [e.line for e in errors] == [2, 4]
    assert "row_count" in [p.code for p in errors[0].problems]
    assert [p.code for p in errors[1].problems] == ["target_count"]
    message = str(info.value)
    assert message.startswith("set.txt: 2 bad lines")
    assert "line 2: arena 'bad' is invalid" in message and "line 4:" in message


def test_a_name_without_a_grid_is_reported():
    with pytest.raises(ArenaFileError) as info:
        parse_arena_text("lonely   # nothing else\n")
    assert "has no grid" in info.value.errors[0].message


def test_duplicate_names_are_rejected_with_the_first_line():
    with pytest.raises(ArenaFileError) as info:
        parse_arena_text(f"x {A}\nx {B}\n")
    (error,) = info.value.errors
    assert error.line == 2 and "already used on line 1" in error.message


def test_arena_file_error_is_a_value_error():
    with pytest.raises(ValueError):
        parse_arena_text("x eee\n")


def test_dump_then_parse_round_trips_named_arenas():
    arenas = [parse_grid(A, name="a"), parse_grid(B, name="b")]
    text = dump_arenas(arenas, header="two arenas\nfor a test")
    assert text.startswith("# two arenas\n# for a test\n")
    assert parse_arena_text(text) == arenas


def test_unnamed_arena_is_dumped_as_a_bare_grid():
    assert dump_arenas([parse_grid(A)]) == A + "\n"


def test_save_arenas_writes_the_file_and_leaves_no_temporary_file(tmp_path):
    path = tmp_path / "out.txt"
    arenas = [parse_grid(B, name="bar")]
    save_arenas(arenas, path)
    save_arenas(arenas, path)  # overwriting is fine
    assert load_arenas(path) == arenas
    assert [p.name for p in tmp_path.iterdir()] == ["out.txt"]


def test_loading_a_missing_file_raises_file_not_found(tmp_path):
    with pytest.raises(FileNotFoundError):
        load_arenas(tmp_path / "missing.txt")
