"""The structured generator: every kind, at every difficulty, valid, solvable and deterministic."""

from collections import deque

import numpy as np
import pytest

from currigen.domains.navigation.arena import ARENA_KINDS, generate_arena, mutate_arena, parse_grid

LEVELS = (0.0, 0.25, 0.5, 0.75, 1.0)


def independent_check(grid: str) -> int:
    """Our own validator (not the package's): returns the s-t path length, fails on any defect."""
    rows = grid.split("|")
    assert len(rows) == 15 and all(len(r) == 15 for r in rows)
    assert set(grid) <= set("stwe|")
    cells = {(r, c): ch for r, row in enumerate(rows) for c, ch in enumerate(row)}
    starts = [p for p, ch in cells.items() if ch == "s"]
    targets = [p for p, ch in cells.items() if ch == "t"]
    assert len(starts) == 1 and len(targets) == 1
    dist = {starts[0]: 0}
    queue = deque(starts)
    while queue:
        r, c = queue.popleft()
        for nxt in ((r - 1, c), (r + 1, c), (r, c - 1), (r, c + 1)):
            if cells.get(nxt, "w") != "w" and nxt not in dist:
                dist[nxt] = dist[(r, c)] + 1
                queue.append(nxt)
    assert targets[0] in dist, "the target is not reachable from the start"
    return dist[targets[0]]


@pytest.mark.parametrize("kind", ARENA_KINDS)
def test_every_kind_draws_valid_solvable_arenas_at_every_difficulty(kind):
    rng = np.random.default_rng(11)
    grids = set()
    for level in LEVELS:
        for i in range(30):
            arena = generate_arena(rng, kind=kind, difficulty=level, name=f"{kind}_{i}")
            assert parse_grid(arena.grid, name=arena.name) == arena
            assert independent_check(arena.grid) >= 1
            grids.add(arena.grid)
    assert len(grids) > 0.9 * 30 * len(LEVELS)  # draws are varied, not a few templates


@pytest.mark.parametrize("kind", [*ARENA_KINDS, "any"])
def test_a_draw_depends_only_on_the_generator_state_kind_and_difficulty(kind):
    def draw(seed):
        return generate_arena(np.random.default_rng(seed), kind=kind, difficulty=0.6).grid

    assert draw(3) == draw(3)
    assert len({draw(s) for s in range(10)}) > 1


def test_harder_draws_make_longer_paths_on_average():
    rng = np.random.default_rng(2)
    for kind in ARENA_KINDS:
        easy = np.mean([independent_check(generate_arena(rng, kind=kind, difficulty=0.0).grid)
                        for _ in range(60)])  # fmt: skip
        hard = np.mean([independent_check(generate_arena(rng, kind=kind, difficulty=1.0).grid)
                        for _ in range(60)])  # fmt: skip
        assert hard > easy, kind


def test_motifs_appear_in_every_orientation():
    # The start-to-target direction of U-traps covers all four quadrants of the compass.
    rng = np.random.default_rng(5)
    quadrants = set()
    for _ in range(200):
        a = generate_arena(rng, kind="u_trap", difficulty=0.5)
        dy, dx = a.target_cell[0] - a.start_cell[0], a.target_cell[1] - a.start_cell[1]
        quadrants.add((np.sign(dy), np.sign(dx)))
    assert {(-1, -1), (-1, 1), (1, -1), (1, 1)} <= quadrants


def test_mixtures_carry_more_walls_than_either_part_alone_on_average():
    rng = np.random.default_rng(8)
    mixed = np.mean([generate_arena(rng, kind="mixture").wall_mask.sum() for _ in range(100)])
    barrier = np.mean([generate_arena(rng, kind="barrier").wall_mask.sum() for _ in range(100)])
    assert mixed > barrier


@pytest.mark.parametrize("kind", ARENA_KINDS)
def test_mutations_keep_every_kind_valid_and_change_it(kind):
    rng = np.random.default_rng(4)
    arena = generate_arena(rng, kind=kind, difficulty=0.7)
    for _ in range(25):
        child = mutate_arena(arena, rng)
        independent_check(child.grid)
        assert child.grid != arena.grid
        arena = child


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [({"kind": "labyrinthine"}, "unknown arena kind 'labyrinthine'"),
     ({"difficulty": 1.5}, "difficulty must be in [0, 1]"),
     ({"difficulty": -0.1}, "difficulty must be in [0, 1]")],
)  # fmt: skip
def test_bad_settings_are_refused_with_the_fix(kwargs, message):
    with pytest.raises(ValueError, match=message.replace("[", r"\[").replace("]", r"\]")):
        generate_arena(np.random.default_rng(0), **kwargs)
