"""Minimal repair: predictable fixes, each one reported."""

from arena_grids import make_grid

from currigen.domains.navigation.arena import load_builtin, minimal_repair, parse_grid

OPEN = make_grid(start=(0, 0), target=(14, 14))


def test_a_valid_canonical_grid_needs_no_changes():
    for arena in load_builtin("expert"):
        repaired, changes = minimal_repair(arena.grid, name=arena.name)
        assert repaired == arena and changes == []


def test_newline_separated_uppercase_quoted_grid_is_normalised():
    text = '"' + "\n".join(row.upper() for row in OPEN.split("|")) + '"\n'
    repaired, changes = minimal_repair(text)
    assert repaired.grid == OPEN
    assert any("lowercase" in c for c in changes)
    assert any("line breaks" in c for c in changes)
    assert any("quotes" in c for c in changes)


def test_spaces_inside_rows_and_empty_rows_are_removed():
    rows = [" ".join(row) for row in OPEN.split("|")]
    repaired, changes = minimal_repair("|".join(rows[:7]) + "||" + "|".join(rows[7:]))
    assert repaired.grid == OPEN
    assert "removed whitespace inside rows" in changes
    assert "dropped 1 empty row(s)" in changes


def test_unknown_characters_become_empty_cells():
    rows = OPEN.split("|")
    rows[3] = "##..#" + rows[3][5:]
    repaired, changes = minimal_repair("|".join(rows))
    assert repaired.grid == OPEN
    assert changes == ["row 3: replaced unknown character(s) '#.' with 'e'"]


def test_short_rows_are_padded_long_rows_cut_and_rows_added():
    rows = OPEN.split("|")
    rows[0] = "s"  # padded with e
    rows[1] = rows[1] + "www"  # cut on the right
    repaired, changes = minimal_repair("|".join(rows[:14]))  # the target row is missing
    assert repaired.rows[0] == "s" + "e" * 14
    assert repaired.rows[1] == "e" * 15
    assert changes[:3] == [
        "row 0: padded from 1 to 15 cells with 'e'",
        "row 1: cut from 18 to 15 cells (dropped the right end)",
        "added 1 empty row(s) at the bottom",
    ]


def test_extra_starts_and_targets_are_dropped_keeping_the_first_in_reading_order():
    rows = OPEN.split("|")
    rows[5] = "eeesseeeeeetee" + "t"
    repaired, changes = minimal_repair("|".join(rows))
    assert repaired.start_cell == (0, 0) and repaired.target_cell == (5, 11)
    assert sum(row.count("s") + row.count("t") for row in repaired.rows) == 2
    assert len([c for c in changes if c.startswith("kept the first")]) == 2


def test_a_missing_target_is_placed_on_the_farthest_reachable_empty_cell():
    repaired, changes = minimal_repair(OPEN.replace("t", "e"))
    assert repaired.target_cell == (14, 14)
    assert changes == ["added the missing 't' at (row 14, col 14)"]


def test_a_missing_target_prefers_a_cell_reachable_from_the_start():
    # The start is in a closed room on the left; the far corner is outside it.
    walls = [(r, 4) for r in range(15)]
    grid = make_grid(walls, start=(7, 0), target=(0, 0)).replace("t", "e")
    repaired, changes = minimal_repair(grid)
    assert repaired.target_cell[1] < 4
    assert not any("removed" in c for c in changes)


def test_missing_start_and_target_go_to_opposite_corners():
    repaired, _ = minimal_repair("e" * 15)
    assert repaired.start_cell == (14, 0) and repaired.target_cell == (0, 14)


def test_an_unreachable_target_is_connected_by_clearing_the_fewest_walls():
    # The start is enclosed by a wall ring two cells thick: two walls must go.
    ring = [
        (r, c) for r in range(3, 12) for c in range(3, 12) if max(abs(r - 7), abs(c - 7)) in (3, 4)
    ]
    grid = make_grid(ring, start=(7, 7), target=(0, 0))
    repaired, changes = minimal_repair(grid)
    removed = int(repaired.wall_mask.sum())
    assert len(ring) - removed == 2
    assert len(changes) == 1 and changes[0].startswith("removed 2 wall(s) at")


def test_an_all_wall_grid_is_repaired_into_a_solvable_arena():
    repaired, changes = minimal_repair("|".join(["w" * 15] * 15))
    assert repaired.start_cell == (14, 0) and repaired.target_cell == (0, 14)
    assert parse_grid(repaired.grid) == repaired
    assert any("removed" in c for c in changes)


def test_non_string_input_is_converted_and_reported():
    repaired, changes = minimal_repair(None)  # type: ignore[arg-type]
    assert changes[0] == "converted the NoneType value to a string"
    assert parse_grid(repaired.grid) == repaired


def test_repair_is_deterministic_and_keeps_the_name():
    text = "sWw|eEt|www"
    first, second = minimal_repair(text, name="n"), minimal_repair(text, name="n")
    assert first == second and first[0].name == "n"
