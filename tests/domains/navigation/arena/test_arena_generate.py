"""Random arenas and mutations: always valid, deterministic given the generator."""

import numpy as np
import pytest

from currigen.domains.navigation.arena import (
    Arena,
    load_builtin,
    mutate_arena,
    parse_grid,
    random_arena,
)


def manhattan(arena: Arena) -> int:
    (sr, sc), (tr, tc) = arena.start_cell, arena.target_cell
    return abs(sr - tr) + abs(sc - tc)


def test_random_arenas_are_valid_and_keep_start_and_target_apart():
    rng = np.random.default_rng(1)
    arenas = [random_arena(rng, name=f"r{i}") for i in range(300)]
    for arena in arenas:
        assert parse_grid(arena.grid, name=arena.name) == arena
        assert manhattan(arena) >= 4
    walls = [int(a.wall_mask.sum()) for a in arenas]
    assert min(walls) >= 2 and max(walls) > 20
    assert len({a.grid for a in arenas}) == len(arenas)


def test_random_arena_depends_only_on_the_generator_state():
    first = [random_arena(np.random.default_rng(7)) for _ in range(2)]
    assert first[0] == first[1]
    assert random_arena(np.random.default_rng(8)) != first[0]


def test_random_arena_honours_a_larger_min_separation():
    rng = np.random.default_rng(3)
    assert all(manhattan(random_arena(rng, min_separation=15)) >= 15 for _ in range(50))


def test_random_arena_without_walls_is_possible():
    arena = random_arena(np.random.default_rng(0), n_runs=(0, 0))
    assert not arena.wall_mask.any()


@pytest.mark.parametrize(
    "kwargs", [{"min_separation": 0}, {"min_separation": 29}, {"run_length": (0, 3)}]
)
def test_random_arena_rejects_impossible_settings(kwargs):
    with pytest.raises(ValueError):
        random_arena(np.random.default_rng(0), **kwargs)


def test_mutations_keep_the_arena_valid_and_change_it_every_time():
    rng = np.random.default_rng(5)
    arena = load_builtin("expert")[3]
    seen = {arena.grid}
    for _ in range(200):
        child = mutate_arena(arena, rng)
        assert child.grid != arena.grid
        assert parse_grid(child.grid) is not None
        seen.add(child.grid)
        arena = child
    assert len(seen) > 150


def test_mutation_is_small():
    rng = np.random.default_rng(11)
    parent = load_builtin("classic")[0]  # one 11-cell barrier
    for _ in range(100):
        child = mutate_arena(parent, rng)
        changed = sum(a != b for a, b in zip(parent.grid, child.grid, strict=True))
        # At worst the barrier is shifted: 11 cells cleared and 11 cells filled.
        assert 1 <= changed <= 22


def test_mutation_depends_only_on_the_generator_state():
    parent = load_builtin("expert")[5]
    runs = [[mutate_arena(parent, np.random.default_rng(2)) for _ in range(3)] for _ in range(2)]
    assert runs[0] == runs[1]


def test_mutation_keeps_the_name_unless_given_one():
    parent = load_builtin("expert")[1]
    rng = np.random.default_rng(0)
    assert mutate_arena(parent, rng).name == parent.name
    assert mutate_arena(parent, rng, name="child").name == "child"


def test_mutation_moves_markers_and_walls_over_many_draws():
    rng = np.random.default_rng(4)
    parent = load_builtin("expert")[2]
    children = [mutate_arena(parent, rng) for _ in range(200)]
    assert any(c.start_cell != parent.start_cell for c in children)
    assert any(c.target_cell != parent.target_cell for c in children)
    assert any(c.wall_mask.sum() > parent.wall_mask.sum() for c in children)
    assert any(c.wall_mask.sum() < parent.wall_mask.sum() for c in children)
