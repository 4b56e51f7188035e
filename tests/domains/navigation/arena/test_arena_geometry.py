"""Hand-worked wall geometry (design §2, JGEA ``Arena.fromGrid``), with l = 1/15 m."""

import numpy as np
from arena_grids import L, cx, cy, make_grid

from currigen.domains.navigation.arena import parse_grid


def walls_of(walls, **kwargs) -> np.ndarray:
    return parse_grid(make_grid(walls, **kwargs)).walls


def test_frame_is_the_first_four_segments_bottom_right_top_left():
    segments = parse_grid(make_grid()).segments
    expected = [[0, 0, 1, 0], [1, 0, 1, 1], [0, 1, 1, 1], [0, 0, 0, 1]]
    np.testing.assert_array_equal(segments, expected)
    assert segments.dtype == np.float64


def test_start_and_target_are_cell_centres_with_row_zero_at_the_top():
    arena = parse_grid(make_grid(start=(0, 0), target=(14, 14)))
    np.testing.assert_allclose(arena.start, [0.5 / 15, 1 - 0.5 / 15])
    np.testing.assert_allclose(arena.target, [14.5 / 15, 0.5 / 15])


def test_isolated_wall_cell_becomes_horizontal_segment_of_one_cell():
    np.testing.assert_allclose(walls_of([(7, 4)]), [[4 * L, cy(7), 5 * L, cy(7)]])


def test_isolated_wall_cell_in_the_left_column_already_reaches_the_frame_exactly():
    ((x1, y1, x2, y2),) = walls_of([(3, 0)])
    assert x1 == 0.0
    assert np.isclose(x2, L) and y1 == y2 == cy(3)


def test_isolated_wall_cell_in_the_right_column_ends_exactly_on_the_frame():
    ((x1, _, x2, _),) = walls_of([(3, 14)])
    assert np.isclose(x1, 14 * L) and x2 == 1.0


def test_isolated_wall_cell_in_the_top_row_stays_at_its_centre_height():
    np.testing.assert_allclose(walls_of([(0, 5)]), [[5 * L, cy(0), 6 * L, cy(0)]])


def test_horizontal_run_goes_from_first_to_last_cell_centre():
    cells = [(5, c) for c in range(3, 8)]
    np.testing.assert_allclose(walls_of(cells), [[cx(3), cy(5), cx(7), cy(5)]])


def test_vertical_run_goes_bottom_to_top_between_end_cell_centres():
    cells = [(r, 9) for r in range(2, 7)]
    np.testing.assert_allclose(walls_of(cells), [[cx(9), cy(6), cx(9), cy(2)]])


def test_two_cell_run_is_a_half_length_segment_between_the_two_centres():
    np.testing.assert_allclose(walls_of([(4, 4), (4, 5)]), [[cx(4), cy(4), cx(5), cy(4)]])


def test_horizontal_run_touching_the_left_border_extends_half_a_cell_to_the_frame():
    cells = [(5, c) for c in range(0, 4)]
    ((x1, y1, x2, y2),) = walls_of(cells)
    assert x1 == 0.0
    np.testing.assert_allclose([y1, x2, y2], [cy(5), cx(3), cy(5)])


def test_horizontal_run_touching_the_right_border_extends_half_a_cell_to_the_frame():
    cells = [(5, c) for c in range(10, 15)]
    ((x1, _, x2, _),) = walls_of(cells)
    assert np.isclose(x1, cx(10)) and x2 == 1.0


def test_vertical_run_spanning_all_rows_meets_the_bottom_and_top_frame():
    cells = [(r, 4) for r in range(15)]
    walls = walls_of(cells, start=(0, 0), target=(14, 0))
    np.testing.assert_array_equal(walls[:, [1, 3]], [[0.0, 1.0]])
    np.testing.assert_allclose(walls[:, [0, 2]], [[cx(4), cx(4)]])


def test_horizontal_run_along_the_top_row_is_not_extended_vertically():
    cells = [(0, c) for c in range(3, 7)]
    np.testing.assert_allclose(walls_of(cells), [[cx(3), cy(0), cx(6), cy(0)]])


def test_vertical_run_along_the_left_column_is_not_extended_horizontally():
    cells = [(r, 0) for r in range(4, 8)]
    np.testing.assert_allclose(walls_of(cells), [[cx(0), cy(7), cx(0), cy(4)]])


def test_full_wall_row_is_one_segment_from_frame_to_frame_with_no_vertical_pieces():
    cells = [(7, c) for c in range(15)]
    walls = walls_of(cells, start=(0, 0), target=(3, 9))
    np.testing.assert_allclose(walls, [[0.0, cy(7), 1.0, cy(7)]])


def test_cells_of_a_run_add_no_single_cell_segments():
    assert len(walls_of([(6, c) for c in range(2, 12)])) == 1


def test_l_shape_gives_one_horizontal_and_one_vertical_segment_sharing_the_corner():
    cells = [(5, 3), (5, 4), (5, 5), (6, 3), (7, 3)]
    np.testing.assert_allclose(
        walls_of(cells),
        [[cx(3), cy(5), cx(5), cy(5)], [cx(3), cy(7), cx(3), cy(5)]],
    )


def test_t_shape_gives_the_bar_and_the_stem_both_through_the_junction_cell():
    cells = [(4, c) for c in range(2, 7)] + [(5, 4), (6, 4)]
    np.testing.assert_allclose(
        walls_of(cells),
        [[cx(2), cy(4), cx(6), cy(4)], [cx(4), cy(6), cx(4), cy(4)]],
    )


def test_plus_shape_gives_two_segments_crossing_at_the_centre_cell():
    cells = {(7, c) for c in range(5, 10)} | {(r, 7) for r in range(5, 10)}
    np.testing.assert_allclose(
        walls_of(sorted(cells)),
        [[cx(7), cy(9), cx(7), cy(5)], [cx(5), cy(7), cx(9), cy(7)]],
    )


def test_two_by_two_block_becomes_the_square_through_its_four_centres():
    walls = walls_of([(3, 3), (3, 4), (4, 3), (4, 4)])
    np.testing.assert_allclose(
        walls,
        [
            [cx(3), cy(3), cx(4), cy(3)],  # top row
            [cx(3), cy(4), cx(3), cy(3)],  # left column
            [cx(4), cy(4), cx(4), cy(3)],  # right column
            [cx(3), cy(4), cx(4), cy(4)],  # bottom row
        ],
    )


def test_diagonal_neighbours_stay_two_separate_single_cell_segments():
    np.testing.assert_allclose(
        walls_of([(3, 3), (4, 4)]),
        [[3 * L, cy(3), 4 * L, cy(3)], [4 * L, cy(4), 5 * L, cy(4)]],
    )


def test_segments_are_axis_aligned_with_the_lower_point_first():
    arena = parse_grid(make_grid([(r, 6) for r in range(3, 9)] + [(10, c) for c in range(1, 9)]))
    x1, y1, x2, y2 = arena.segments.T
    assert np.all((x1 == x2) | (y1 == y2))
    assert np.all((x1 <= x2) & (y1 <= y2))
