"""The wall motifs of the structured generator, one function per kind.

Each function draws one motif on a :class:`Canvas` in a canonical orientation (mostly: start
below, target above) and places ``s`` and ``t``; the caller then applies a random symmetry, so
every motif appears in all eight orientations relative to the robot's fixed start heading.
``difficulty`` in ``[0, 1]`` scales what makes the motif hard for a reactive policy: narrower
gaps, deeper traps, longer and more bent corridors, more rooms and more maze, and a target
farther from the start by path length.
"""

from __future__ import annotations

import numpy as np

from currigen.domains.navigation.arena._canvas import Canvas, clamp, lerp, lerp_int
from currigen.domains.navigation.arena._grid import SIZE, Cell

_LAST = SIZE - 1


def _band(r0: int, r1: int, c0: int = 0, c1: int = _LAST) -> set[Cell]:
    """Cells of rows ``r0..r1`` and columns ``c0..c1`` (inclusive)."""
    return {(r, c) for r in range(max(0, r0), min(_LAST, r1) + 1) for c in range(c0, c1 + 1)}


def _gap_start(rng: np.random.Generator, width: int, side: str | None = None) -> int:
    """First column of a gap of ``width`` cells, at the left end, the right end, or anywhere."""
    if side == "left":
        return 0
    if side == "right":
        return SIZE - width
    return int(rng.integers(0, SIZE - width + 1))


def open_field(cv: Canvas, rng: np.random.Generator, d: float) -> None:
    """No walls; harder means a farther target, more often behind the robot."""
    cv.place_pair(rng, d, min_separation=clamp(lerp_int(rng, 4, 14, d), 3, 20))


def barrier(cv: Canvas, rng: np.random.Generator, d: float) -> None:
    """One to three walls across the arena with gaps; higher barriers alternate their gaps."""
    n = 1 if d < 0.4 else (2 if d < 0.75 else 3)
    width = clamp(lerp_int(rng, 5, 1, d), 1, 6)
    if n == 1 and d < 0.2:
        # A free-standing wall, open at both ends: the gentlest way round an obstacle.
        r, length = int(rng.integers(5, 10)), lerp_int(rng, 7, 11, d / 0.2)
        c0 = int(rng.integers(1, SIZE - length))
        cv.hline(r, c0, c0 + length - 1)
        cv.place_pair(rng, d, starts=_band(r + 2, _LAST), targets=_band(0, r - 2))
        return
    if n == 1:
        rows = [int(rng.integers(5, 10))]
    else:  # evenly spaced, at least two rows apart
        rows = [int(round(x)) for x in np.linspace(2, 12, n + 2)[1:-1]]
    side = ["left", "right"][int(rng.integers(2))]
    for r in rows:
        g = _gap_start(rng, width, side if n > 1 and d >= 0.5 else None)
        cv.hline(r, 0, _LAST)
        for c in range(g, g + width):
            cv.clear(r, c)
        side = "left" if side == "right" else "right"
    cut_rows = rows
    cv.place_pair(
        rng, d, starts=_band(max(cut_rows) + 1, _LAST), targets=_band(0, min(cut_rows) - 1)
    )


def u_trap(cv: Canvas, rng: np.random.Generator, d: float) -> None:
    """A cup: the target behind a cup whose mouth faces the start, or inside a cup facing away."""
    width = clamp(lerp_int(rng, 5, 9, d), 4, 11)
    depth = clamp(lerp_int(rng, 3, 6, d), 2, 8)
    c0 = int(rng.integers(1, SIZE - width))
    c1 = c0 + width - 1
    inside = bool(rng.random() < lerp(0.2, 0.7, d))
    if inside:
        # Mouth faces up (away from a start below): the target sits at the bottom of the cup.
        base = int(rng.integers(depth + 3, 12))
        top = base - depth
        cv.hline(base, c0, c1)
        cv.vline(c0, top, base)
        cv.vline(c1, top, base)
        targets = _band(base - 2, base - 1, c0 + 1, c1 - 1)
        cv.place_pair(rng, d, starts=_band(base + 2, _LAST), targets=targets, min_separation=3)
    else:
        # Mouth faces down (toward the start): heading straight for the target leads in.
        top = int(rng.integers(3, 13 - depth))
        base = top + depth
        cv.hline(top, c0, c1)
        cv.vline(c0, top, base)
        cv.vline(c1, top, base)
        starts = _band(base + 1, _LAST, c0, c1)
        cv.place_pair(rng, d, starts=starts, targets=_band(0, top - 2, c0, c1), min_separation=3)


def cups(cv: Canvas, rng: np.random.Generator, d: float) -> None:
    """Two or three small cups with mouths in random directions: several local optima."""
    n = 2 if d < 0.6 else 3
    for _ in range(n):
        w, h = int(rng.integers(3, 5)), int(rng.integers(2, 4))
        r0, c0 = int(rng.integers(1, SIZE - h - 1)), int(rng.integers(1, SIZE - w - 1))
        r1, c1 = r0 + h, c0 + w
        mouth = int(rng.integers(4))
        if mouth != 0:
            cv.hline(r0, c0, c1)
        if mouth != 1:
            cv.vline(c1, r0, r1)
        if mouth != 2:
            cv.hline(r1, c0, c1)
        if mouth != 3:
            cv.vline(c0, r0, r1)
    cv.place_pair(rng, d, min_separation=clamp(lerp_int(rng, 5, 12, d), 3, 20))


def _walk(rng: np.random.Generator, d: float) -> list[Cell]:
    """Cells of a corridor's centre line: an entrance on the bottom side, then 0-2 bends."""
    bends = 0 if d < 0.45 else (1 if d < 0.8 else 2)
    r, c = 12, int(rng.integers(3, 12))
    path, heading = [(r, c)], (-1, 0)
    legs = [lerp_int(rng, 4, 9, d)] + [int(rng.integers(3, 7)) for _ in range(bends)]
    for i, length in enumerate(legs):
        if i > 0:  # turn left or right, whichever has room
            options = [(0, 1), (0, -1)] if heading[0] else [(-1, 0), (1, 0)]
            rng.shuffle(options)
            heading = max(options, key=lambda h: _room(path[-1], h))
        for _ in range(length):
            nr, nc = path[-1][0] + heading[0], path[-1][1] + heading[1]
            if not (2 <= nr <= 12 and 2 <= nc <= 12) or (nr, nc) in path:
                break
            path.append((nr, nc))
    return path


def _room(cell: Cell, heading: Cell) -> int:
    r, c = cell
    if heading[0]:
        return (r - 2) if heading[0] < 0 else (12 - r)
    return (c - 2) if heading[1] < 0 else (12 - c)


def corridor(cv: Canvas, rng: np.random.Generator, d: float) -> None:
    """A one-cell corridor with 0-2 bends, dead-ending at the target; the entrance faces down."""
    path = _walk(rng, d)
    inner = set(path)
    for r, c in path:
        for dr in (-1, 0, 1):
            for dc in (-1, 0, 1):
                if (r + dr, c + dc) not in inner:
                    cv.wall(r + dr, c + dc)
    er, ec = path[0]
    cv.clear(er + 1, ec)  # the entrance
    tr, tc = path[-1]
    cv.place_pair(rng, d, starts=_band(er + 2, _LAST), targets={(tr, tc)}, min_separation=1)


def rooms(cv: Canvas, rng: np.random.Generator, d: float) -> None:
    """Two, three or five rooms separated by walls with one door each."""
    door = clamp(lerp_int(rng, 3, 1, d), 1, 4)
    n = 1 if d < 0.35 else (2 if d < 0.7 else 3)
    split = int(rng.integers(5, 10))
    cv.vline(split, 0, _LAST)
    g = int(rng.integers(0, SIZE - door + 1))
    for r in range(g, g + door):
        cv.clear(r, split)
    sides = [(0, split - 1), (split + 1, _LAST)]
    rng.shuffle(sides)
    # Two rooms at the easiest; then a cross wall in one side (three rooms); at the hardest a
    # cross wall in each side and a second one in the first side (five rooms).
    walls = []
    if n >= 2:
        walls.append((sides[0], int(rng.integers(4, 11))))
    if n == 3:
        walls.append((sides[1], int(rng.integers(4, 11))))
        first = walls[0][1]
        walls.append((sides[0], first - 3 if first >= 7 else first + 3))
    for (c0, c1), r in walls:
        cv.hline(r, c0, c1)
        g = c0 + int(rng.integers(0, max(1, c1 - c0 - door + 2)))
        for c in range(g, min(g + door, c1 + 1)):
            cv.clear(r, c)
    cv.place_pair(rng, max(d, 0.5), min_separation=6)


def maze(cv: Canvas, rng: np.random.Generator, d: float) -> None:
    """A depth-first-search maze on a lattice of 8 x k corridors, braided at low difficulty.

    Lattice cells sit on even grid indices and walls on odd ones. Low difficulty uses fewer
    lattice columns (the rest of the arena is open) and knocks out more walls (loops).
    """
    cols = clamp(lerp_int(rng, 4, 8, d), 3, 8)
    rows = 8
    offset = int(rng.integers(0, 8 - cols + 1))
    visited = {(0, 0)}
    stack = [(0, 0)]
    opened: set[tuple[Cell, Cell]] = set()
    while stack:
        r, c = stack[-1]
        options = [
            (r + dr, c + dc)
            for dr, dc in ((-1, 0), (0, 1), (1, 0), (0, -1))
            if 0 <= r + dr < rows and 0 <= c + dc < cols and (r + dr, c + dc) not in visited
        ]
        if not options:
            stack.pop()
            continue
        nxt = options[int(rng.integers(len(options)))]
        visited.add(nxt)
        opened.add(((r, c), nxt))
        opened.add((nxt, (r, c)))
        stack.append(nxt)
    c_lo, c_hi = 2 * offset, 2 * (offset + cols - 1)
    for gr in range(1, SIZE, 2):  # walls between lattice rows, and the pillars at odd/odd
        cv.hline(gr, max(0, c_lo - 1) if offset else c_lo, min(_LAST, c_hi + 1))
    for gc in range(c_lo + 1, c_hi, 2):
        cv.vline(gc, 0, _LAST)
    if c_lo > 0:
        cv.vline(c_lo - 1, 0, _LAST)
    if c_hi < _LAST:
        cv.vline(c_hi + 1, 0, _LAST)
    braid = lerp(0.35, 0.0, d)
    for a, b in sorted(opened):
        if a < b:
            wr, wc = a[0] + b[0], 2 * offset + a[1] + b[1]
            cv.clear(wr, wc)
    # Braiding: knock out random remaining walls between lattice cells to create loops.
    for gr in range(SIZE):
        for gc in range(c_lo, c_hi + 1):
            if (gr + gc - 2 * offset) % 2 == 1 and rng.random() < braid:
                cv.clear(gr, gc)
    # Doors from the maze to the open part, if any, so the open side is not sealed off.
    for edge in ([c_lo - 1] if c_lo > 0 else []) + ([c_hi + 1] if c_hi < _LAST else []):
        for _ in range(2):
            cv.clear(2 * int(rng.integers(0, rows)), edge)
    cv.place_pair(rng, max(d, 0.6), min_separation=8)


def pillars(cv: Canvas, rng: np.random.Generator, d: float) -> None:
    """Scattered single cells (short walls), and small blocks at higher difficulty."""
    n = clamp(lerp_int(rng, 5, 16, d, jitter=2), 3, 20)
    for _ in range(n):
        r, c = int(rng.integers(1, SIZE - 1)), int(rng.integers(1, SIZE - 1))
        if rng.random() < lerp(0.0, 0.4, d):
            cv.hline(r, c, c + 1)
            cv.hline(r + 1, c, c + 1)
        elif all(cv.is_free(r + dr, c + dc) for dr in (-1, 0, 1) for dc in (-1, 0, 1)):
            cv.wall(r, c)
    cv.place_pair(rng, d, min_separation=clamp(lerp_int(rng, 6, 14, d), 3, 20))


def zigzag(cv: Canvas, rng: np.random.Generator, d: float) -> None:
    """Barriers from alternating sides: a chain of U-turns."""
    n = clamp(lerp_int(rng, 2, 4, d, jitter=0), 2, 4)
    gap = clamp(lerp_int(rng, 4, 2, d, jitter=0), 1, 5)
    rows = [int(round(x)) for x in np.linspace(2, 12, n + 2)[1:-1]]
    left = bool(rng.random() < 0.5)
    for r in rows:
        if left:
            cv.hline(r, 0, _LAST - gap)
        else:
            cv.hline(r, gap, _LAST)
        left = not left
    cv.place_pair(rng, d, starts=_band(rows[-1] + 1, _LAST), targets=_band(0, rows[0] - 1))


def spiral(cv: Canvas, rng: np.random.Generator, d: float) -> None:
    """Nested square rings around the target, each with one opening, openings on alternate sides."""
    n = 1 if d < 0.4 else (2 if d < 0.8 else 3)
    centre = (7 + int(rng.integers(-1, 2)), 7 + int(rng.integers(-1, 2)))
    side = int(rng.integers(4))
    for k in range(n):
        h = 2 + 2 * k
        r0, r1, c0, c1 = centre[0] - h, centre[0] + h, centre[1] - h, centre[1] + h
        cv.hline(r0, c0, c1)
        cv.hline(r1, c0, c1)
        cv.vline(c0, r0, r1)
        cv.vline(c1, r0, r1)
        opening = {0: (r0, centre[1]), 1: (centre[0], c1), 2: (r1, centre[1]), 3: (centre[0], c0)}
        orow, ocol = opening[(side + 2 * k) % 4]
        cv.clear(orow, ocol)
    inner = _band(centre[0] - 1, centre[0] + 1, centre[1] - 1, centre[1] + 1)
    outer = 2 + 2 * (n - 1)
    outside = {
        cell
        for cell in _band(0, _LAST)
        if max(abs(cell[0] - centre[0]), abs(cell[1] - centre[1])) > outer
    }
    cv.place_pair(rng, d, starts=outside or None, targets=inner, min_separation=2)


def runs_motif(cv: Canvas, rng: np.random.Generator, d: float) -> None:
    """Straight wall runs of random number, length and orientation (the classic generator)."""
    n = clamp(lerp_int(rng, 2, 7, d), 1, 9)
    for _ in range(n):
        length = int(rng.integers(2, 9))
        along, across = int(rng.integers(0, SIZE - length + 1)), int(rng.integers(0, SIZE))
        if rng.random() < 0.5:
            cv.hline(across, along, along + length - 1)
        else:
            cv.vline(across, along, along + length - 1)
    cv.place_pair(rng, d, min_separation=clamp(lerp_int(rng, 5, 12, d), 3, 20))


KINDS = {
    "open": (open_field, "no walls; the challenge is turning toward a far target"),
    "barrier": (barrier, "walls across the arena with gaps; more walls and narrower gaps"),
    "u_trap": (u_trap, "a cup: the target behind its mouth, or inside one facing away"),
    "cups": (cups, "two or three small cups facing random ways: many local optima"),
    "corridor": (corridor, "a one-cell corridor with up to two bends, ending at the target"),
    "rooms": (rooms, "rooms joined by doors; more rooms and narrower doors"),
    "maze": (maze, "a depth-first-search maze, braided and partial when easy"),
    "pillars": (pillars, "scattered pillars and small blocks"),
    "zigzag": (zigzag, "barriers from alternating sides: a chain of U-turns"),
    "spiral": (spiral, "nested rings around the target with openings on alternate sides"),
    "runs": (runs_motif, "straight wall runs of random number, length and orientation"),
}
"""Kind name -> (drawing function, one-line description)."""
