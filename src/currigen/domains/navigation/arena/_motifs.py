"""Structured random arenas: parameterized wall motifs with a difficulty knob.

:func:`generate_arena` draws one arena of a named *kind* (see :data:`ARENA_KINDS`): barriers with
gaps, U-traps, cups, corridors, rooms joined by doors, depth-first-search mazes, pillars,
zigzags, spirals, open fields, straight wall runs, and ``mixture`` (the walls of two kinds laid
over each other). Every draw is valid and solvable by construction (a motif that seals the
target off gets the fewest wall cells on a path cleared), appears in one of the eight
orientations of the square at random, and is checked by :func:`parse_grid`. The result depends
only on the generator's state, the kind and the difficulty.

Unlike :func:`random_arena` (a few straight runs, which can never make a trap, a corridor or a
room), these motifs produce the structures that force a policy to generalize: going around,
backing out of dead ends, finding doors, following walls.
"""

from __future__ import annotations

import numpy as np

from currigen.domains.navigation.arena._arena import Arena
from currigen.domains.navigation.arena._canvas import Canvas
from currigen.domains.navigation.arena._grid import EMPTY, WALL
from currigen.domains.navigation.arena._motif_kinds import KINDS

MIXTURE = "mixture"
ANY = "any"

ARENA_KINDS: tuple[str, ...] = (*KINDS, MIXTURE)
"""Every kind :func:`generate_arena` draws, in a stable order."""

# Kinds whose walls combine into a readable mixture (a maze or a spiral fills the whole arena).
_MIXABLE = ("barrier", "u_trap", "cups", "corridor", "rooms", "pillars", "zigzag", "runs")


def describe_kind(kind: str) -> str:
    """One line on what ``kind`` draws."""
    if kind == MIXTURE:
        return "the walls of two other kinds laid over each other"
    if kind == ANY:
        return "a kind drawn uniformly at random for each arena"
    _check_kind(kind)
    return KINDS[kind][1]


def generate_arena(
    rng: np.random.Generator, *, kind: str = ANY, difficulty: float = 0.5, name: str = ""
) -> Arena:
    """Draw one valid, solvable arena of ``kind`` at ``difficulty``.

    Args:
        rng: Source of randomness; it is advanced.
        kind: One of :data:`ARENA_KINDS`, or ``"any"`` for a kind drawn from ``rng``.
        difficulty: In ``[0, 1]``; 0 is the gentlest version of the motif, 1 the hardest.
        name: Name of the arena.

    Raises:
        ValueError: unknown kind or difficulty outside ``[0, 1]``.
    """
    if not 0.0 <= difficulty <= 1.0:
        raise ValueError(f"difficulty must be in [0, 1], got {difficulty}")
    if kind == ANY:
        kind = ARENA_KINDS[int(rng.integers(len(ARENA_KINDS)))]
    _check_kind(kind)
    canvas = Canvas()
    if kind == MIXTURE:
        first, second = rng.choice(len(_MIXABLE), size=2, replace=False)
        KINDS[_MIXABLE[first]][0](canvas, rng, difficulty)
        overlay = Canvas()
        KINDS[_MIXABLE[second]][0](overlay, rng, 0.6 * difficulty)
        for r, row in enumerate(overlay.cells):
            for c, cell in enumerate(row):
                if cell == WALL and canvas.cells[r][c] == EMPTY:
                    canvas.cells[r][c] = WALL
    else:
        KINDS[kind][0](canvas, rng, difficulty)
    return canvas.finish(rng, name=name)


def _check_kind(kind: str) -> None:
    if kind not in ARENA_KINDS:
        raise ValueError(
            f"unknown arena kind {kind!r}; choose one of: {', '.join(ARENA_KINDS)}, or {ANY}"
        )
