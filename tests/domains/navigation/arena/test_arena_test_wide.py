"""``builtin:test-wide``: many families, solvable, outside every generator, reserved for tests."""

from collections import Counter

import numpy as np
import pytest
from wide_families import FAMILIES, file_text

from currigen.domains.navigation.arena import (
    TEST_SETS,
    SegmentArena,
    builtin_path,
    held_out_reason,
    load_builtin,
)

WIDE = load_builtin("test-wide")


def test_the_shipped_file_is_exactly_what_the_recipe_writes():
    assert builtin_path("test-wide").read_text(encoding="utf-8") == file_text()


def test_there_are_at_least_48_arenas_in_at_least_12_families_of_four():
    families = Counter(a.name.rsplit("_", 1)[0] for a in WIDE)
    assert len(WIDE) >= 48 and len(families) >= 12
    assert set(families) == set(FAMILIES) and set(families.values()) == {4}
    assert len({a.name for a in WIDE}) == len(WIDE) == len({a.text for a in WIDE})


def test_every_arena_is_a_valid_solvable_arena_of_segments_one_metre_square():
    # load_builtin already checked each (parse_segments refuses an unsolvable arena).
    assert all(isinstance(a, SegmentArena) and a.extent == (1.0, 1.0) for a in WIDE)
    assert all(not a.has_ranges and a.jgea_geometry().heading == 0.0 for a in WIDE)


def _on_lattice(values: np.ndarray) -> np.ndarray:
    # Grid walls run through cell centres and end on centres or on the frame: multiples of 1/30.
    return np.isclose(values * 30, np.round(values * 30), atol=1e-9)


def _a_grid_could_hold(arena) -> bool:
    walls = arena.jgea_geometry().walls
    axis = (walls[:, 0] == walls[:, 2]) | (walls[:, 1] == walls[:, 3])
    g = arena.jgea_geometry()
    pose = np.concatenate([g.start, g.target])
    centres = np.isclose(pose * 15 - 0.5, np.round(pose * 15 - 0.5), atol=1e-9)
    return bool(axis.all() and _on_lattice(walls).all() and centres.all())


def test_no_arena_can_be_written_as_a_grid_so_no_generator_or_grid_teacher_can_draw_it():
    assert not [a.name for a in WIDE if _a_grid_could_hold(a)]


def test_most_arenas_have_slanted_walls():
    slanted = [a for a in WIDE if any(x1 != x2 and y1 != y2 for x1, y1, x2, y2 in a.walls)]
    assert len(slanted) >= 2 * len(WIDE) // 3


def test_start_and_target_vary_across_the_set():
    assert len({tuple(a.start) for a in WIDE}) >= 20
    assert len({tuple(a.target) for a in WIDE}) >= 20


@pytest.mark.parametrize("spec", ["builtin:test-wide", str(builtin_path("test-wide"))])
def test_it_is_a_test_set_that_no_teacher_may_serve(spec):
    assert "test-wide" in TEST_SETS
    assert "builtin:test-wide is a test set" in held_out_reason(spec)
