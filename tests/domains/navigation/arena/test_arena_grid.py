"""Validation of grid strings: every problem is collected, named and given a fix."""

import numpy as np
import pytest
from arena_grids import make_grid

from currigen.domains.navigation.arena import ArenaError, parse_grid

OPEN = make_grid()


def problems_of(text: str) -> list:
    with pytest.raises(ArenaError) as info:
        parse_grid(text)
    return info.value.problems


def codes_of(text: str) -> list[str]:
    return [p.code for p in problems_of(text)]


def test_valid_grid_parses_with_start_and_target_cells():
    arena = parse_grid(make_grid(start=(2, 3), target=(11, 12)), name="a")
    assert (arena.name, arena.start_cell, arena.target_cell) == ("a", (2, 3), (11, 12))


def test_whitespace_around_the_text_and_around_rows_is_ignored_and_canonicalised():
    messy = "\n  " + " | ".join(OPEN.split("|")) + "  \t\n"
    assert parse_grid(messy).grid == OPEN


def test_arena_error_is_a_value_error_with_a_problem_list():
    with pytest.raises(ValueError) as info:
        parse_grid("nonsense")
    assert isinstance(info.value, ArenaError)
    assert info.value.problems


def test_empty_text_is_reported_as_one_empty_grid_problem():
    assert codes_of("   ") == ["empty"]


def test_wrong_row_count_says_how_many_rows_to_add():
    grid = make_grid(start=(0, 0), target=(0, 14))
    (problem,) = problems_of("|".join(grid.split("|")[:13]))
    assert problem.code == "row_count"
    assert "13 rows" in problem.message and "add 2 rows" in problem.message


def test_trailing_separator_gets_a_hint_to_remove_it():
    problems = problems_of(OPEN + "|")
    assert problems[0].code == "row_count"
    assert "trailing '|'" in problems[0].message


def test_each_wrong_row_length_is_reported_with_its_row_index():
    rows = OPEN.split("|")
    rows[3] = rows[3][:-2]
    rows[9] = rows[9] + "e"
    problems = problems_of("|".join(rows))
    assert [(p.code, p.row) for p in problems] == [("row_length", 3), ("row_length", 9)]
    assert "add 2 characters" in problems[0].message
    assert "remove 1 character" in problems[1].message


def test_unknown_characters_are_reported_with_row_col_and_the_character():
    rows = OPEN.split("|")
    rows[4] = "ee#" + rows[4][3:]
    (problem,) = problems_of("|".join(rows))
    assert (problem.code, problem.row, problem.col) == ("unknown_char", 4, 2)
    assert "'#'" in problem.message and "'w'" in problem.message


def test_uppercase_cells_are_rejected_with_a_lowercase_hint():
    problems = problems_of(OPEN.replace("s", "S"))
    assert [p.code for p in problems] == ["unknown_char", "start_count"]
    assert "lowercase" in problems[0].message and "'s'" in problems[0].message


def test_missing_start_and_target_are_both_reported():
    assert codes_of(OPEN.replace("s", "e").replace("t", "e")) == ["start_count", "target_count"]


def test_two_starts_are_reported_with_both_positions():
    rows = OPEN.split("|")
    rows[0] = "s" + rows[0][1:]
    (problem,) = problems_of("|".join(rows))
    assert problem.code == "start_count"
    assert "(row 0, col 0)" in problem.message and "(row 14, col 0)" in problem.message


def test_unreachable_target_names_the_fewest_walls_to_remove():
    box = [(r, c) for r in range(5, 10) for c in range(5, 10) if r in (5, 9) or c in (5, 9)]
    (problem,) = problems_of(make_grid(box, start=(7, 7), target=(0, 0)))
    assert problem.code == "unreachable"
    assert "(row 7, col 7)" in problem.message and "(row 0, col 0)" in problem.message
    # One box wall next to the start suffices; the fixed search order picks the left one.
    assert "1 cell: turn (row 7, col 5) into 'e'" in problem.message


def test_a_diagonal_gap_does_not_connect_start_and_target():
    walls = [(13, 0), (13, 1), (14, 1)]
    grid = make_grid(walls, start=(14, 0), target=(0, 0))
    assert codes_of(grid) == ["unreachable"]
    assert parse_grid(make_grid(walls[:2] + [(12, 1)], start=(14, 0), target=(0, 0)))


def test_all_problems_are_collected_in_one_error_whose_message_lists_them():
    text = "eeWeeeeeeeeeeee|eee|" + "|".join(["e" * 15] * 14)
    with pytest.raises(ArenaError) as info:
        parse_grid(text, name="broken")
    codes = [p.code for p in info.value.problems]
    assert codes == ["row_count", "row_length", "unknown_char", "start_count", "target_count"]
    message = str(info.value)
    assert message.startswith("arena 'broken' is invalid (5 problems)")
    assert all(p.message in message for p in info.value.problems)


def test_non_string_input_raises_arena_error_not_type_error():
    with pytest.raises(ArenaError) as info:
        parse_grid(None)  # type: ignore[arg-type]
    assert info.value.problems[0].code == "type"


def test_reachability_is_not_checked_when_the_shape_is_wrong():
    rows = make_grid([(r, 7) for r in range(15)], start=(0, 0), target=(0, 14)).split("|")
    assert "unreachable" not in codes_of("|".join(rows[:14]))
    assert np.all(["unreachable" in codes_of("|".join(rows))])


def test_unknown_characters_of_one_row_are_one_problem_that_counts_them():
    rows = OPEN.split("|")
    rows[3] = "." * 12 + "xee"
    problems = [p for p in problems_of("|".join(rows)) if p.code == "unknown_char"]
    assert len(problems) == 1
    assert problems[0].message.startswith("row 3: 13 unknown characters")
    assert "'.' at cols 0-11" in problems[0].message and "'x' at col 12" in problems[0].message


def test_thousands_of_bad_rows_are_listed_up_to_one_grid_and_then_counted():
    problems = problems_of("|".join(["e" * 14] * 10_000))
    lengths = [p for p in problems if p.code == "row_length"]
    assert len(lengths) == 16
    assert lengths[-1].message.startswith("9985 more rows have the wrong length")


def test_a_grid_full_of_starts_lists_a_few_positions_and_counts_the_rest():
    (problem, _) = problems_of("|".join(["s" * 15] * 15))
    assert problem.code == "start_count" and "and 219 more" in problem.message
