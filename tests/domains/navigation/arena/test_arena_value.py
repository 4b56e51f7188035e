"""The Arena value: read-only arrays, identity by (name, grid), pickling, views."""

import pickle
import subprocess
import sys

import numpy as np
import pytest
from arena_grids import make_grid

from currigen.domains.navigation.arena import Arena, parse_grid

GRID = make_grid([(7, c) for c in range(3, 12)] + [(2, 2)], start=(12, 7), target=(2, 7))


@pytest.fixture
def arena() -> Arena:
    return parse_grid(GRID, name="bar")


def test_arrays_are_read_only(arena):
    for array in (arena.start, arena.target, arena.segments, arena.wall_mask, arena.walls):
        assert not array.flags.writeable
        with pytest.raises(ValueError):
            array[0] = 0


def test_arena_is_frozen(arena):
    with pytest.raises(AttributeError):
        arena.name = "other"  # type: ignore[misc]


def test_equality_and_hash_depend_on_name_and_grid_only(arena):
    same = parse_grid(GRID, name="bar")
    assert same == arena and hash(same) == hash(arena)
    assert parse_grid(GRID, name="other") != arena
    assert len({arena, same, arena.with_name("x")}) == 2


def test_with_name_keeps_the_geometry(arena):
    renamed = arena.with_name("renamed")
    assert renamed.name == "renamed" and renamed.grid == arena.grid
    np.testing.assert_array_equal(renamed.segments, arena.segments)


def test_pickle_round_trip_gives_an_equal_arena_with_read_only_arrays(arena):
    back = pickle.loads(pickle.dumps(arena))
    assert back == arena
    np.testing.assert_array_equal(back.segments, arena.segments)
    assert not back.segments.flags.writeable


def test_rows_and_wall_mask_follow_the_grid_text(arena):
    assert arena.rows == GRID.split("|")
    assert arena.wall_mask.shape == (15, 15) and arena.wall_mask.dtype == bool
    assert arena.wall_mask[7, 3:12].all() and arena.wall_mask[2, 2]
    assert arena.wall_mask.sum() == 10


def test_walls_are_the_segments_after_the_frame(arena):
    np.testing.assert_array_equal(arena.walls, arena.segments[4:])
    assert arena.walls.shape == (2, 4)


def test_str_shows_the_name_and_one_row_per_line(arena):
    lines = str(arena).splitlines()
    assert lines[0] == "bar" and lines[1:] == arena.rows


def test_importing_the_arena_package_does_not_import_matplotlib():
    code = "import sys, currigen.domains.navigation.arena; print('matplotlib' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"
