"""Arenas of segments as the navigation domain's cases: text, repair, distance, test sets."""

from __future__ import annotations

import numpy as np
import pytest

from currigen.curriculum import CaseError
from currigen.domains.navigation import NavigationDomain
from currigen.domains.navigation.arena import SegmentArena, load_builtin

DOMAIN = NavigationDomain()
MAZE = load_builtin("jgea-train")[2]


def test_a_case_of_segments_reads_back_from_its_text():
    case = DOMAIN.parse_case(DOMAIN.case_text(MAZE), name="s2")
    assert isinstance(case, SegmentArena) and case == MAZE.with_name("s2")


def test_a_bad_arena_of_segments_is_not_repaired_into_some_grid():
    with pytest.raises(CaseError) as info:
        DOMAIN.repair_case("extent 1 1; start 0.2 0.8; target 0.8 zero", name="s0")
    assert info.value.problems[0].code == "number"


def test_a_grid_is_still_repaired_minimally():
    arena, changes = DOMAIN.repair_case("e" * 15, name="s0")
    assert arena.grid.count("|") == 14 and changes


def test_the_distance_between_cases_works_across_formats():
    grid = load_builtin("expert")[0]
    assert DOMAIN.case_distance(MAZE, MAZE) == 0.0
    d = DOMAIN.case_distance(grid, MAZE)
    assert 0.0 < d <= 1.0 and d == DOMAIN.case_distance(MAZE, grid)


def test_an_arena_of_segments_is_not_mutated():
    with pytest.raises(CaseError, match="only grids can be mutated"):
        DOMAIN.mutate_case(MAZE, np.random.default_rng(0), name="m")


@pytest.mark.parametrize(
    ("spec", "held"),
    [("builtin:test-wide", True), ("builtin:jgea-test", True), ("builtin:jgea-train", False)],
)
def test_the_domain_names_the_specs_no_teacher_may_serve(spec, held):
    assert (DOMAIN.held_out_reason(spec) is not None) == held
