"""Arena files: names, comments, every bad line reported, round trips, atomic saves."""

import pytest
from arena_grids import make_grid

from currigen.domains.navigation.arena import (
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
    assert "has no arena" in info.value.errors[0].message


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


@pytest.mark.parametrize("separator", ["\u2028", "\u2029", "\x85", "\x0c", "\x0b", "\x1c", "\x1e"])
def test_unicode_line_separators_do_not_end_a_line_or_a_comment(separator):
    text = f"# a comment{separator}hidden {A}\nreal {B}\n"
    arenas = parse_arena_text(text)
    assert [a.name for a in arenas] == ["real"]


def test_line_numbers_count_only_real_line_breaks():
    text = f"# one\u2028still one\x0cstill one\r\nok {A}\r bad eee|eee\n"
    with pytest.raises(ArenaFileError) as info:
        parse_arena_text(text)
    assert [e.line for e in info.value.errors] == [3]


def test_a_byte_order_mark_does_not_become_part_of_the_first_name(tmp_path):
    path = tmp_path / "bom.txt"
    path.write_bytes(f"first {A}\n".encode("utf-8-sig"))
    assert [a.name for a in load_arenas(path)] == ["first"]


def test_an_invisible_character_in_a_name_is_reported_with_its_code_point():
    with pytest.raises(ArenaFileError) as info:
        parse_arena_text(f"x {A}\nba\u200bd {B}\n")
    (error,) = info.value.errors
    assert error.line == 2 and "U+200B" in error.message


def test_a_file_that_is_not_utf8_names_the_line_of_the_first_bad_byte(tmp_path):
    path = tmp_path / "latin1.txt"
    path.write_bytes(f"ok {A}\n# caf\xe9\n".encode("latin-1"))
    with pytest.raises(ArenaFileError) as info:
        load_arenas(path)
    (error,) = info.value.errors
    assert error.line == 2 and "0xe9" in error.message and "UTF-8" in error.message


def test_a_megabyte_line_gives_a_few_lines_of_error_not_one_per_cell():
    with pytest.raises(ArenaFileError) as info:
        parse_arena_text("big " + "x" * 1_000_000)
    message = str(info.value)
    assert len(message.splitlines()) < 10
    assert "1000000 unknown characters" in message


def test_many_bad_lines_are_counted_after_the_first_twenty():
    with pytest.raises(ArenaFileError) as info:
        parse_arena_text("\n".join(f"a{i} eee" for i in range(500)))
    message = str(info.value)
    assert len(info.value.errors) == 500
    assert "480 more bad lines" in message
    assert "line 20:" in message and "line 21:" not in message
