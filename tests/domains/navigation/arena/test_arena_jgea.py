"""The authors' arenas and JGEA's geometry, checked against what their code computes.

``tests/data/oracle/arenas.json`` is ``shared/oracle/arenas.json``: the arenas of the authors'
``arenas.txt`` as their unmodified Java code builds and simulates them.
"""

import json
from collections import Counter
from pathlib import Path

import numpy as np
import pytest

from currigen.domains.navigation.arena import (
    JGEA_CELL_SIZE,
    jgea_grid_geometry,
    load_builtin,
    parse_grid,
)
from currigen.domains.navigation.arena._draw import java_random_doubles

ORACLE = json.loads((Path(__file__).parents[3] / "data/oracle/arenas.json").read_text())
BY_NAME = {a["name"]: a for a in ORACLE["arenas"]}

# The four 13 x 13 grids of arenas.txt (JGEA's fromString syntax: a space is empty). The
# oracle's "definition" collapses their spaces, so they are written out here from the authors'
# file; the test below checks that they give exactly the oracle's walls.
GRIDS = {
    "asymuNW2SE": "             | s           |             |             |             |      "
    "       |             |   w         |   w         |   w     w   |   wwwwwww   |          "
    "   |         t   ",
    "corridorNW2SE": "s            |             |             |wwww     wwww|   w w w w   |   w "
    "w w w   |   w w w w   |   w w w w   |   www w w   |   w   w w   |wwww   wwwwww|         "
    "    |           t ",
    "emptyBorderSW2NE": "            t|             |             |             |             |"
    "             |             |             |             |             |             |     "
    "        |s            ",
    "twoBarriersSE2NW": "             |             |   t         |     w       |     w       |  "
    "   w  w    |     w  w    |     w  w    |     w       |     w     s |             |      "
    "       |             ",
}

SETS = {
    "jgea-train": "trainProgressive",
    "jgea-test": "testProgressive",
    "jgea-test-alt": "testArenas",
}


def _segments(pairs) -> list[tuple[float, ...]]:
    return [(p[0], p[1], q[0], q[1]) for p, q in pairs]


def test_java_random_matches_the_first_draws_of_random_0():
    assert java_random_doubles(0, 10) == ORACLE["random_0_first10"]


@pytest.mark.parametrize(("builtin", "listed"), SETS.items())
def test_each_authors_set_is_their_list_in_order_under_their_names(builtin, listed):
    assert [a.name for a in load_builtin(builtin)] == ORACLE["lists"][listed]


@pytest.mark.parametrize("builtin", SETS)
def test_every_authors_arena_has_their_walls_frame_extent_and_simulated_pose_to_the_bit(builtin):
    for arena in load_builtin(builtin):
        want = BY_NAME[arena.name]
        g = arena.jgea_geometry()
        assert g.extent == tuple(want["extent"]), arena.name
        assert g.walls.tolist() == [list(s) for s in _segments(want["walls"])], arena.name
        assert g.frame.tolist() == [list(s) for s in _segments(want["frame"])], arena.name
        assert g.start.tolist() == want["start"], arena.name
        assert g.target.tolist() == want["target"], arena.name
        assert g.heading == want["startHeading"], arena.name
        spec = arena.spec
        assert spec.start == (tuple(want["startXRange"]), tuple(want["startYRange"]))
        assert spec.target == (tuple(want["targetXRange"]), tuple(want["targetYRange"]))


def test_three_of_the_authors_test_arenas_have_slanted_walls():
    slanted = {
        a.name
        for name in ("jgea-test", "jgea-test-alt")
        for a in load_builtin(name)
        if any(x1 != x2 and y1 != y2 for x1, y1, x2, y2 in a.walls)
    }
    assert slanted == {"yMazeN2S", "easyMazeSW2NE", "hardNW2SW"}


def test_the_training_curriculum_repeats_mazeS2N_at_stages_3_and_6():
    arenas = load_builtin("jgea-train")
    assert arenas[2] == arenas[5] and arenas[2].name == "mazeS2N"


@pytest.mark.parametrize("name", GRIDS)
def test_jgea_fromgrid_rules_at_a_tenth_of_a_metre_give_the_oracles_walls_exactly(name):
    want = BY_NAME[name]
    g = jgea_grid_geometry(tuple(GRIDS[name].split("|")), JGEA_CELL_SIZE)
    # JGEA keeps the walls in a hash set: compare them as a multiset, every double exact.
    assert Counter(map(tuple, g.walls.tolist())) == Counter(_segments(want["walls"]))
    assert g.frame.tolist() == [list(s) for s in _segments(want["frame"])]
    assert g.extent == tuple(want["extent"]) == (1.3, 1.3)
    assert g.start.tolist() == want["start"] and g.target.tolist() == want["target"]


def _grid(walls, start=(14, 0), target=(14, 14)) -> str:
    cells = [["e"] * 15 for _ in range(15)]
    for r, c in walls:
        cells[r][c] = "w"
    cells[start[0]][start[1]] = "s"
    cells[target[0]][target[1]] = "t"
    return "|".join("".join(row) for row in cells)


def test_a_15_by_15_grid_is_1_5_metres_at_jgeas_default_cell_with_y_downward():
    arena = parse_grid(_grid([(7, c) for c in range(4, 9)], start=(12, 2), target=(1, 13)))
    g = arena.jgea_geometry()
    assert g.y_down and g.extent == (1.5, 1.5) and g.heading == 0.0
    assert g.start.tolist() == [(2 + 0.5) * 0.1, (12 + 0.5) * 0.1]
    assert g.walls.tolist() == [[0.45, (7 + 0.5) * 0.1, 0.8500000000000001, 0.75]]
    assert arena.jgea_geometry(0.2).extent == (3.0, 3.0)


def test_under_jgea_a_run_touching_any_border_is_extended_where_the_paper_rule_is_not():
    # A horizontal run along the top row, away from the side columns: JGEA's isBoundary holds
    # for its end cells (row 0), so both ends grow half a cell; the paper rule keeps them.
    arena = parse_grid(_grid([(0, c) for c in range(3, 7)]))
    ((x1, _, x2, _),) = arena.jgea_geometry().walls
    assert (x1, x2) == (3 * 0.1, 7 * 0.1)
    ((px1, _, px2, _),) = arena.walls
    assert np.isclose(px1, 3.5 / 15) and np.isclose(px2, 6.5 / 15)


def test_a_grids_paper_geometry_is_its_own_arrays():
    arena = load_builtin("expert")[3]
    g = arena.paper_geometry()
    assert g.segments is arena.segments and g.start is arena.start and g.target is arena.target
    assert not g.y_down and g.extent == (1.0, 1.0) and g.heading == 0.0


@pytest.mark.parametrize("bad", [0.0, -0.1, float("nan"), float("inf")])
def test_a_bad_cell_size_is_refused_with_what_it_must_be(bad):
    with pytest.raises(ValueError, match="positive number of metres"):
        load_builtin("expert")[0].jgea_geometry(bad)
