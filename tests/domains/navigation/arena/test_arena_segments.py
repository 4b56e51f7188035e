"""Arenas of segments: the one-line text, its checks, both frames, files that mix formats."""

import pickle

import numpy as np
import pytest

from currigen.domains.navigation.arena import (
    ArenaError,
    ArenaFileError,
    SegmentArena,
    dump_arenas,
    parse_arena,
    parse_arena_text,
    parse_grid,
    parse_segments,
)

BOX = "extent 1 1; start 0.2 0.8; target 0.8 0.2"


def problems(text: str) -> list[tuple[str, str]]:
    with pytest.raises(ArenaError) as info:
        parse_segments(text)
    return [(p.code, p.message) for p in info.value.problems]


def codes(text: str) -> list[str]:
    return [code for code, _ in problems(text)]


def test_after_the_extent_clauses_come_in_any_order_and_are_written_back_canonically():
    arena = parse_segments("extent 1.0 1 ;wall 0.5 0 0.5 0.6 ;target 0.8 0.2;start 0.2 0.8;")
    assert arena.text == "extent 1 1; start 0.2 0.8; target 0.8 0.2; wall 0.5 0 0.5 0.6"
    assert parse_segments(arena.text).text == arena.text


def test_numbers_round_trip_bit_for_bit_through_the_canonical_text():
    odd = 0.35000000000000003
    arena = parse_segments(
        f"extent 1.3 1.3; start 0.05 0.05; target 1.15 1.25; wall 0 {odd} {odd} {odd}"
    )
    again = parse_segments(arena.text)
    assert again.jgea_geometry().walls.tolist() == [[0.0, odd, odd, odd]]


def test_the_text_is_the_jgea_frame_and_segments_are_the_paper_frame_with_y_flipped():
    arena = parse_segments("extent 1.2 0.8; start 0.1 0.2; target 1.0 0.6; wall 0.3 0.1 0.9 0.5")
    jgea = arena.jgea_geometry()
    assert jgea.y_down and jgea.extent == (1.2, 0.8)
    np.testing.assert_array_equal(jgea.start, [0.1, 0.2])
    np.testing.assert_array_equal(jgea.walls, [[0.3, 0.1, 0.9, 0.5]])
    paper = arena.paper_geometry()
    assert not paper.y_down
    np.testing.assert_allclose(arena.start, [0.1, 0.6])
    np.testing.assert_allclose(arena.target, [1.0, 0.2])
    np.testing.assert_allclose(arena.walls, [[0.3, 0.7, 0.9, 0.3]])
    assert paper.segments is arena.segments


def test_the_frame_comes_first_in_each_frames_own_order():
    arena = parse_segments("extent 2 1; start 0.5 0.5; target 1.5 0.5")
    np.testing.assert_array_equal(
        arena.segments[:4], [[0, 0, 2, 0], [2, 0, 2, 1], [0, 1, 2, 1], [0, 0, 0, 1]]
    )
    # JGEA's Arena.boundaries(): y = 0, x = 0, x = W, y = H.
    np.testing.assert_array_equal(
        arena.jgea_geometry().frame, [[0, 0, 2, 0], [0, 0, 0, 1], [2, 1, 2, 0], [2, 1, 0, 1]]
    )


def test_a_range_is_drawn_by_jgeas_rule_the_same_every_time():
    text = "extent 1 1; start 0.45:0.55 0.8:0.85; target 0.5 0.15; wall 0.4 0.3 0.6 0.3"
    arena = parse_segments(text)
    # shared/oracle/arenas.json, smallBarrierS2N: the pose the authors' code simulates.
    assert arena.jgea_geometry().start.tolist() == [0.483321839947665, 0.8192594592370359]
    assert arena.has_ranges
    assert (
        parse_segments(text).jgea_geometry().start.tolist() == arena.jgea_geometry().start.tolist()
    )


def test_a_heading_is_read_in_the_jgea_frame_and_turned_over_for_the_paper_frame():
    arena = parse_segments(BOX + "; heading 0.5")
    assert arena.jgea_geometry().heading == 0.5
    assert arena.paper_geometry().heading == -0.5
    assert "heading 0.5" in arena.text
    assert "heading" not in parse_segments(BOX).text


def test_cell_size_is_checked_but_does_not_change_an_arena_of_segments():
    arena = parse_segments(BOX)
    assert arena.jgea_geometry(0.25) is arena.jgea_geometry()
    with pytest.raises(ValueError, match="cell_size must be a positive number"):
        arena.jgea_geometry(0.0)


def test_a_text_must_start_with_its_extent_to_be_an_arena_of_segments():
    assert codes("start 0.2 0.8; extent 1 1; target 0.8 0.2") == ["syntax"]


def test_parse_arena_reads_either_format():
    assert isinstance(parse_arena(BOX, name="b"), SegmentArena)
    grid = "|".join(["e" * 15] * 13 + ["s" + "e" * 14, "t" + "e" * 14])
    assert parse_arena(grid) == parse_grid(grid)


def test_equal_texts_and_names_make_equal_arenas_that_pickle_back_unchanged():
    a = parse_segments(BOX + "; wall 0.5 0 0.5 0.5", name="a")
    b = parse_segments("extent 1 1; start 0.2 0.8; target 0.8 0.2; wall 0.5 0 0.5 0.5", name="a")
    assert a == b and hash(a) == hash(b) and a != b.with_name("c")
    back = pickle.loads(pickle.dumps(a))
    assert back == a and not back.segments.flags.writeable
    np.testing.assert_array_equal(back.segments, a.segments)


def test_syntax_problems_are_all_reported_with_their_fix():
    found = problems("extent 1; start 0.2 zero; place 1 2; target 0.1:0.05 0.3")
    messages = " | ".join(message for _, message in found)
    assert "clause 1 (extent) has 1 values but needs 2" in messages
    assert "'zero' is not a number" in messages
    assert "starts with 'place'" in messages
    assert "runs backwards" in messages


@pytest.mark.parametrize(
    ("text", "code"),
    [
        ("extent 1 1; start 0.2 0.8", "count"),
        (BOX + "; start 0.3 0.3", "count"),
        (BOX + "; heading 0; heading 1", "count"),
        ("extent 1 1; start 0.2 0.8; target 0.8 0.2; wall 0.1 0.1 0.1 0.1", "zero_length"),
        ("extent 1 1; start 0.2 0.8; target 0.8 0.2; wall 0.1 0.1 1.1 0.1", "outside"),
        ("extent 1 1; start 0.2 1.2; target 0.8 0.2", "outside"),
        ("extent 1 1; start 0:1.5 0.8; target 0.8 0.2", "outside"),
        ("extent 0 1; start 0 0.8; target 0 0.2", "extent"),
        ("extent 50 1; start 0.2 0.8; target 0.8 0.2", "extent"),
        ("extent 1 1; start nan 0.8; target 0.8 0.2", "number"),
        ("extent 1 1; start 0.2 0.8; target 0.8 inf", "number"),
        ("extent 1 1; start 0.2 0.8; target 0.8 0.2; wall 0.1:0.2 0 0.3 0.3", "number"),
        ("extent 1 1;; start 0.2 0.8; target 0.8 0.2", "syntax"),
    ],
)
def test_each_bad_number_or_clause_has_its_own_problem_code(text, code):
    assert code in codes(text)


def test_a_start_within_the_robot_radius_of_a_wall_is_on_the_wall():
    ((code, message),) = problems("extent 1 1; start 0.2 0.8; target 0.8 0.2; wall 0 0.81 1 0.81")
    assert code == "on_wall"
    assert "start at (0.2, 0.8) is 0.010 m from wall 1" in message


def test_a_target_may_sit_closer_to_a_wall_than_the_radius_but_not_on_it():
    near = parse_segments("extent 1 1; start 0.2 0.8; target 0.8 0.2; wall 0.5 0.21 1 0.21")
    assert near.target.tolist() == [0.8, 0.8]
    assert codes("extent 1 1; start 0.2 0.8; target 0.8 0.2; wall 0.5 0.2 1 0.2") == ["on_wall"]
    assert codes("extent 1 1; start 0.2 0.8; target 0.2 0.8") == ["same_place"]


def test_a_target_in_a_closed_box_is_unreachable():
    box = "; wall 0.6 0.1 0.9 0.1; wall 0.9 0.1 0.9 0.3; wall 0.9 0.3 0.6 0.3; wall 0.6 0.3 0.6 0.1"
    ((code, message),) = problems(BOX + box)
    assert code == "unreachable" and "open a gap" in message


def test_a_slanted_wall_from_corner_to_corner_cuts_the_arena_in_two():
    assert codes(BOX + "; wall 0 0 1 1") == ["unreachable"]


@pytest.mark.parametrize(("gap", "ok"), [(0.03, False), (0.045, False), (0.06, True), (0.1, True)])
def test_a_gap_opens_only_when_the_robot_fits_through_with_the_margin(gap, ok):
    # A slanted barrier from the left frame to a point `gap` short of the right frame.
    x_end = 1.0 - gap
    text = f"{BOX}; wall 0 0.7 {x_end!r} 0.3"
    if ok:
        parse_segments(text)
    else:
        assert codes(text) == ["unreachable"]


def test_a_wall_crossed_by_the_straight_line_does_not_block_a_detour():
    parse_segments(BOX + "; wall 0.1 0.5 0.7 0.5; wall 0.3 0.3 0.9 0.6")


def test_every_builtin_grid_is_solvable_by_the_continuous_rule_too():
    from currigen.domains.navigation.arena import builtin_names, load_builtin, solvable

    for name in builtin_names():
        for arena in load_builtin(name):
            g = arena.paper_geometry()
            assert solvable(g.segments, g.extent, g.start, g.target), (name, arena.name)


def test_an_arena_file_mixes_grids_and_arenas_of_segments_named_or_not():
    grid = "|".join(["e" * 15] * 13 + ["s" + "e" * 14, "t" + "e" * 14])
    arenas = parse_arena_text(
        f"# header\nopen {grid}\nbox {BOX}  # comment\n{BOX}; wall 0.5 0 0.5 0.5\n{grid}\n",
        stem="mix",
    )
    assert [a.name for a in arenas] == ["open", "box", "mix_03", "mix_04"]
    assert [type(a).__name__ for a in arenas] == ["Arena", "SegmentArena", "SegmentArena", "Arena"]
    assert parse_arena_text(dump_arenas(arenas)) == arenas


def test_a_name_may_repeat_only_for_the_same_arena():
    same = parse_arena_text(f"a {BOX}\nb {BOX}; wall 0.5 0 0.5 0.5\na {BOX}\n")
    assert [a.name for a in same] == ["a", "b", "a"] and same[0] == same[2]
    with pytest.raises(ArenaFileError) as info:
        parse_arena_text(f"a {BOX}\na {BOX}; wall 0.5 0 0.5 0.5\n")
    (error,) = info.value.errors
    assert error.line == 2 and "already used on line 1 for another arena" in error.message


def test_bad_lines_of_segments_are_reported_with_their_line_numbers():
    with pytest.raises(ArenaFileError) as info:
        parse_arena_text(f"ok {BOX}\nbad extent 1 1; start 0.2 0.8\n")
    (error,) = info.value.errors
    assert error.line == 2 and error.problems[0].code == "count"
