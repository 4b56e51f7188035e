"""The recipe of ``builtin:test-wide``: 13 families of arenas of segments, 4 arenas each.

Every arena is written out by hand-chosen numbers below: no random draw, no seed, and nothing
was tuned on how any policy or teacher does on them. The families were chosen to lie outside
what currigen's generators draw (``arena/_motif_kinds.py``, ``_random.py``, ``_mutate.py``,
and the procedural teachers, which use those kinds): every arena has walls off the 15 x 15
lattice, and most have walls at angles a grid cannot hold, so no grid teacher can ever propose
one. ``docs/arenas.md`` ("builtin:test-wide") describes the families.

All arenas are 1 m x 1 m, in the jgea frame (metres, y downward), with the start heading 0.

Regenerate the shipped file (a test checks that it is what this module writes)::

    PYTHONPATH=src python tests/domains/navigation/arena/wide_families.py \\
        > src/currigen/domains/navigation/arena/data/test-wide.txt
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

Point = tuple[float, float]
Wall = tuple[float, float, float, float]


@dataclass(frozen=True)
class Layout:
    walls: tuple[Wall, ...]
    start: Point
    target: Point


def _round(v: float) -> float:
    return round(v, 4) + 0.0  # + 0.0 turns -0.0 into 0.0


def _map(layout: Layout, f: Callable[[float, float], Point]) -> Layout:
    def p(x, y):
        u, v = f(x, y)
        return _round(u), _round(v)

    walls = tuple((*p(x1, y1), *p(x2, y2)) for x1, y1, x2, y2 in layout.walls)
    return Layout(walls, p(*layout.start), p(*layout.target))


#: The 8 symmetries of the unit square, as maps of (x, y) in the jgea frame.
SYMMETRIES: tuple[Callable[[float, float], Point], ...] = (
    lambda x, y: (x, y),
    lambda x, y: (1 - x, y),
    lambda x, y: (x, 1 - y),
    lambda x, y: (1 - x, 1 - y),
    lambda x, y: (y, x),
    lambda x, y: (1 - y, x),
    lambda x, y: (y, 1 - x),
    lambda x, y: (1 - y, 1 - x),
)


def turned(layout: Layout, k: int) -> Layout:
    return _map(layout, SYMMETRIES[k])


def rotated(layout: Layout, degrees: float, centre: Point = (0.5, 0.5)) -> Layout:
    a = math.radians(degrees)
    cx, cy = centre

    def f(x, y):
        dx, dy = x - cx, y - cy
        return cx + dx * math.cos(a) - dy * math.sin(a), cy + dx * math.sin(a) + dy * math.cos(a)

    return _map(layout, f)


def polyline(points: list[Point], closed: bool = False) -> list[Wall]:
    pts = points + ([points[0]] if closed else [])
    return [(*pts[i], *pts[i + 1]) for i in range(len(pts) - 1)]


def polygon(centre: Point, radius: float, sides: int, phase: float = 0.0) -> list[Point]:
    cx, cy = centre
    return [
        (
            cx + radius * math.cos(phase + 2 * math.pi * k / sides),
            cy + radius * math.sin(phase + 2 * math.pi * k / sides),
        )
        for k in range(sides)
    ]


# 1. spiral: one wall winding in to the target, a single corridor at any angle --------------
def spiral(pitch: float, turns: float, start: Point, clockwise: bool) -> Layout:
    sides = 16
    r0 = 0.08
    points = []
    for k in range(int(turns * sides) + 1):
        theta = 2 * math.pi * k / sides
        r = r0 + pitch * theta / (2 * math.pi)
        s = 1 if clockwise else -1
        points.append((0.5 + r * math.cos(s * theta), 0.5 + r * math.sin(s * theta)))
    return Layout(tuple(polyline(points)), start, (0.5, 0.5))


# 2. comb: a spine with teeth toward the start; pockets between teeth trap a direct approach ---
def comb(spine_y: float, teeth: int, tooth: float, slant: float, gap_left: bool) -> Layout:
    x0, x1 = (0.16, 1.0) if gap_left else (0.0, 0.84)
    walls = [(x0, spine_y, x1, spine_y)]
    span = x1 - x0
    for k in range(teeth):
        x = x0 + span * (k + 0.5) / teeth
        walls.append((x, spine_y, x + slant, spine_y + tooth))
    return Layout(tuple(walls), (0.5, 0.9), (0.5 if gap_left else 0.45, 0.12))


# 3. staircase: steps of short walls along a diagonal, one step missing --------------------
def staircase(step: float, missing: int, n: int) -> Layout:
    """``n`` steps up from the left frame at y = 0.93; the last riser runs on to the top frame,
    so the missing tread is the only way through."""
    walls = []
    x, y = 0.0, 1.0 - 0.07
    for k in range(n):
        if k != missing:
            walls.append((x, y, x + step, y))  # tread
        top = 0.0 if k == n - 1 else y - step
        walls.append((x + step, y, x + step, top))  # riser
        x, y = x + step, y - step
    return Layout(tuple(walls), (0.12, 0.12), (0.92, 0.86))


# 4. islands: a field of small closed polygons across the straight line --------------------
def islands(sides: int, radius: float, pitch: float, offset: float) -> Layout:
    walls = []
    row = 0
    y = 0.2
    while y < 0.85:
        shift = pitch / 2 if row % 2 else 0.0
        x = 0.14 + shift + offset
        while x < 0.88:
            walls += polyline(polygon((x, y), radius, sides, phase=0.3 * row), closed=True)
            x += pitch
        y += pitch * math.sqrt(3) / 2
        row += 1
    return Layout(tuple(walls), (0.06, 0.94), (0.94, 0.06))


# 5. nested diamonds: rings turned 45 degrees around the target, doors on alternate sides ----
def nested_diamonds(radii: tuple[float, ...], door: float, first_side: int) -> Layout:
    walls = []
    for i, r in enumerate(radii):
        corners = [(0.5 + r, 0.5), (0.5, 0.5 + r), (0.5 - r, 0.5), (0.5, 0.5 - r)]
        side = (first_side + 2 * i) % 4  # alternate sides: the next door is opposite
        for k in range(4):
            (ax, ay), (bx, by) = corners[k], corners[(k + 1) % 4]
            if k != side:
                walls.append((ax, ay, bx, by))
                continue
            # A door in the middle of this side.
            mx, my = (ax + bx) / 2, (ay + by) / 2
            length = math.hypot(bx - ax, by - ay)
            ux, uy = (bx - ax) / length, (by - ay) / length
            h = door / 2
            walls.append((ax, ay, mx - ux * h, my - uy * h))
            walls.append((mx + ux * h, my + uy * h, bx, by))
    return Layout(tuple(walls), (0.08, 0.92), (0.5, 0.5))


# 6. corner detour: a long slanted wall from a corner; start and target close but on its two
#    sides near the root, so the way is out along the wall and back ---------------------------
def corner_detour(end: Point, start: Point, target: Point) -> Layout:
    return Layout(((0.0, 0.0, *end),), start, target)


# 7. funnel: two slanted walls narrowing to a throat that leads to the target --------------
def funnel(throat: float, mouth: float, depth: float, facing_start: bool) -> Layout:
    """A barrier across at y = 0.5 with a throat; two slanted walls widen from the throat
    toward the start (below) or, harder, toward the target (above)."""
    barrier, mouth_y = 0.5, (0.5 + depth if facing_start else 0.5 - depth)
    walls = (
        (0.5 - mouth / 2, mouth_y, 0.5 - throat / 2, barrier),
        (0.5 + mouth / 2, mouth_y, 0.5 + throat / 2, barrier),
        (0.0, barrier, 0.5 - throat / 2, barrier),
        (0.5 + throat / 2, barrier, 1.0, barrier),
    )
    return Layout(walls, (0.5, 0.9), (0.5, 0.1))


# 8. chicane: two parallel slanted walls across the arena, each with one door, doors apart --
def chicane(angle: float, spacing: float, door: float, door_a: float, door_b: float) -> Layout:
    t = math.tan(math.radians(angle))
    walls = []
    for centre_y, door_x in ((0.5 - spacing / 2, door_a), (0.5 + spacing / 2, door_b)):

        def y_at(x, cy=centre_y):
            return cy + (x - 0.5) * t

        walls.append((0.0, y_at(0.0), door_x - door / 2, y_at(door_x - door / 2)))
        walls.append((door_x + door / 2, y_at(door_x + door / 2), 1.0, y_at(1.0)))
    return Layout(tuple(walls), (0.5, 0.92), (0.5, 0.08))


# 9. turned maze: a small hand-drawn maze on a 4 x 4 lattice, turned by an angle -------------
_MAZE_CELL = 0.17
# Walls of the maze on its lattice, (col, row) end points; the outer wall has an entrance on the
# bottom side (under column 0) and the target in the cell at column 3, row 0.
_MAZE = (
    ((1, 4), (4, 4)),
    ((4, 4), (4, 0)),
    ((4, 0), (0, 0)),
    ((0, 0), (0, 4)),
    ((1, 4), (1, 2)),
    ((1, 1), (3, 1)),
    ((2, 2), (2, 4)),
    ((3, 1), (3, 3)),
    ((0, 1), (1, 1)),
    ((3, 0), (3, 1)),
)


def turned_maze(degrees: float, mirror: bool) -> Layout:
    half = 2 * _MAZE_CELL

    def p(c, r):
        x = 0.5 - half + c * _MAZE_CELL
        return (1 - x if mirror else x), 0.5 - half + r * _MAZE_CELL

    walls = tuple((*p(*a), *p(*b)) for a, b in _MAZE)
    target = p(3.5, 0.5)
    return rotated(Layout(walls, (0.5, 0.95), target), degrees)


# 10. slit: a wall across with a narrow slit on the straight line and a wide gap far away ---
def slit(width: float, slit_x: float, wide_left: bool, tilt: float) -> Layout:
    y0 = 0.5 - tilt / 2

    def y(x):
        return y0 + tilt * x

    wide = (0.0, 0.2) if wide_left else (0.8, 1.0)
    cuts = sorted([wide, (slit_x - width / 2, slit_x + width / 2)])
    walls = []
    x = 0.0
    for a, b in cuts:
        if a > x:
            walls.append((x, y(x), a, y(a)))
        x = b
    if x < 1.0:
        walls.append((x, y(x), 1.0, y(1.0)))
    return Layout(tuple(walls), (slit_x, 0.88), (slit_x, 0.12))


# 11. arc pocket: the target close to the start but behind a polygonal arc open on its far side
def arc_pocket(
    centre: Point, radius: float, opening_deg: float, facing_deg: float, start: Point
) -> Layout:
    sides = 14
    open_half = math.radians(opening_deg) / 2
    face = math.radians(facing_deg)
    points = []
    for k in range(sides + 1):
        a = face + open_half + (2 * math.pi - 2 * open_half) * k / sides
        points.append((centre[0] + radius * math.cos(a), centre[1] + radius * math.sin(a)))
    return Layout(tuple(polyline(points)), start, centre)


# 12. start enclosed: the start inside a closed polygon with one exit facing away --------------
def start_enclosed(sides: int, radius: float, exit_deg: float, door: float) -> Layout:
    centre = (0.3, 0.7)
    corners = polygon(centre, radius, sides, phase=math.radians(exit_deg) - math.pi / sides)
    walls = []
    for k in range(sides):
        (ax, ay), (bx, by) = corners[k], corners[(k + 1) % sides]
        if k != 0:
            walls.append((ax, ay, bx, by))
            continue
        mx, my = (ax + bx) / 2, (ay + by) / 2
        length = math.hypot(bx - ax, by - ay)
        ux, uy = (bx - ax) / length, (by - ay) / length
        walls.append((ax, ay, mx - ux * door / 2, my - uy * door / 2))
        walls.append((mx + ux * door / 2, my + uy * door / 2, bx, by))
    return Layout(tuple(walls), centre, (0.82, 0.2))


# 13. spokes: walls radiating from a hub, the target in another sector ----------------------
def spokes(
    n: int, inner: float, outer: float, phase_deg: float, start_sector: int, target_sector: int
) -> Layout:
    walls = []
    for k in range(n):
        a = math.radians(phase_deg) + 2 * math.pi * k / n
        walls.append(
            (
                0.5 + inner * math.cos(a),
                0.5 + inner * math.sin(a),
                0.5 + outer * math.cos(a),
                0.5 + outer * math.sin(a),
            )
        )

    def in_sector(s, r):
        a = math.radians(phase_deg) + 2 * math.pi * (s + 0.5) / n
        return 0.5 + r * math.cos(a), 0.5 + r * math.sin(a)

    return Layout(tuple(walls), in_sector(start_sector, 0.3), in_sector(target_sector, 0.25))


FAMILIES: dict[str, tuple[str, list[Layout]]] = {
    "spiral": (
        "one wall winding in to the target at the centre",
        [
            spiral(0.13, 2.25, (0.08, 0.92), True),
            spiral(0.14, 2.0, (0.92, 0.08), False),
            turned(spiral(0.12, 2.5, (0.92, 0.92), True), 1),
            turned(spiral(0.15, 1.75, (0.08, 0.5), False), 5),
        ],
    ),
    "comb": (
        "a spine with teeth toward the start; the pockets between teeth trap a direct approach",
        [
            comb(0.32, 5, 0.22, 0.0, True),
            turned(comb(0.36, 6, 0.2, 0.08, False), 1),
            turned(comb(0.3, 4, 0.26, -0.1, True), 5),
            turned(comb(0.34, 7, 0.18, 0.0, False), 6),
        ],
    ),
    "staircase": (
        "steps of short walls along a diagonal, one step missing",
        [
            staircase(0.125, 2, 7),
            turned(staircase(0.11, 5, 8), 1),
            turned(staircase(0.14, 1, 6), 3),
            turned(staircase(0.12, 4, 7), 4),
        ],
    ),
    "islands": (
        "a field of small closed polygons across the straight line",
        [
            islands(3, 0.045, 0.19, 0.0),
            turned(islands(4, 0.05, 0.2, 0.03), 1),
            turned(islands(6, 0.04, 0.17, 0.01), 2),
            turned(islands(5, 0.055, 0.22, 0.02), 5),
        ],
    ),
    "nested_diamonds": (
        "rings turned 45 degrees around the target, doors on alternate sides",
        [
            nested_diamonds((0.2, 0.38), 0.1, 0),
            turned(nested_diamonds((0.16, 0.31, 0.46), 0.09, 1), 1),
            nested_diamonds((0.22, 0.42), 0.12, 2),
            turned(nested_diamonds((0.17, 0.33), 0.1, 3), 4),
        ],
    ),
    "corner_detour": (
        "a long slanted wall from a corner; start and target close, on its two sides",
        [
            corner_detour((0.82, 0.9), (0.28, 0.12), (0.1, 0.3)),
            turned(corner_detour((0.9, 0.78), (0.3, 0.16), (0.13, 0.34)), 1),
            turned(corner_detour((0.86, 0.86), (0.35, 0.15), (0.15, 0.35)), 3),
            turned(corner_detour((0.75, 0.92), (0.22, 0.1), (0.08, 0.26)), 6),
        ],
    ),
    "funnel": (
        "two slanted walls narrowing to a throat that leads to the target",
        [
            funnel(0.09, 0.5, 0.25, True),
            turned(funnel(0.08, 0.6, 0.3, False), 1),
            turned(funnel(0.1, 0.45, 0.2, True), 5),
            turned(funnel(0.085, 0.55, 0.28, False), 6),
        ],
    ),
    "chicane": (
        "two parallel slanted walls across the arena, each with one door, the doors apart",
        [
            chicane(15, 0.3, 0.11, 0.15, 0.85),
            turned(chicane(-20, 0.28, 0.1, 0.82, 0.2), 1),
            turned(chicane(10, 0.34, 0.12, 0.5, 0.12), 5),
            turned(chicane(-12, 0.32, 0.1, 0.2, 0.55), 6),
        ],
    ),
    "turned_maze": (
        "a small hand-drawn maze on a 4 x 4 lattice, turned by an angle",
        [
            turned_maze(20, False),
            turned_maze(-30, True),
            turned(turned_maze(35, False), 1),
            turned(turned_maze(-15, True), 3),
        ],
    ),
    "slit": (
        "a wall across with a narrow slit on the straight line and a wide gap far away",
        [
            slit(0.07, 0.5, True, 0.0),
            turned(slit(0.075, 0.62, False, 0.12), 1),
            turned(slit(0.065, 0.4, True, -0.1), 5),
            turned(slit(0.08, 0.55, False, 0.06), 6),
        ],
    ),
    "arc_pocket": (
        "the target near the start, behind a polygonal arc that opens on its far side",
        [
            arc_pocket((0.5, 0.45), 0.14, 70, -90, (0.5, 0.8)),
            arc_pocket((0.55, 0.5), 0.16, 80, 0, (0.18, 0.5)),
            turned(arc_pocket((0.45, 0.5), 0.13, 60, 45, (0.2, 0.2)), 3),
            turned(arc_pocket((0.5, 0.55), 0.15, 90, 135, (0.82, 0.25)), 4),
        ],
    ),
    "start_enclosed": (
        "the start inside a closed polygon whose one exit faces away from the target",
        [
            start_enclosed(6, 0.15, 135, 0.1),
            turned(start_enclosed(8, 0.16, 90, 0.1), 1),
            turned(start_enclosed(5, 0.17, 180, 0.11), 3),
            turned(start_enclosed(4, 0.18, 120, 0.1), 6),
        ],
    ),
    "spokes": (
        "walls radiating from a hub; start and target in different sectors",
        [
            spokes(6, 0.07, 0.4, 0, 1, 4),
            spokes(5, 0.05, 0.42, 20, 0, 3),
            turned(spokes(7, 0.06, 0.41, 10, 2, 5), 1),
            turned(spokes(4, 0.08, 0.44, 45, 0, 2), 5),
        ],
    ),
}


def _num(v: float) -> str:
    return f"{v:g}" if float(f"{v:g}") == v else repr(v)


def arena_lines() -> list[str]:
    """The arena lines of the file, family by family."""
    lines = []
    for family, (_, layouts) in FAMILIES.items():
        for k, layout in enumerate(layouts, start=1):
            parts = [
                "extent 1 1",
                f"start {_num(layout.start[0])} {_num(layout.start[1])}",
                f"target {_num(layout.target[0])} {_num(layout.target[1])}",
            ]
            parts += ["wall " + " ".join(_num(v) for v in w) for w in layout.walls]
            lines.append(f"{family}_{k} " + "; ".join(parts))
    return lines


HEADER = """\
# Test arenas: used ONLY to measure generalization (builtin:test-wide). Never show them to a
# teacher, never train on them, and never tune anything on them.
#
# 13 families of 4 arenas of segments, 1 m x 1 m, in metres with y DOWNWARD (JGEA's frame),
# designed so that no generator of currigen draws them: every wall is off the 15 x 15 lattice and
# most are slanted. Written by tests/domains/navigation/arena/wide_families.py from hand-chosen
# numbers (no random draw); docs/arenas.md describes the families."""


def file_text() -> str:
    out = [HEADER]
    lines = iter(arena_lines())
    for family, (what, layouts) in FAMILIES.items():
        out.append("")
        out.append(f"# {family}: {what}")
        out += [next(lines) for _ in layouts]
    return "\n".join(out) + "\n"


if __name__ == "__main__":
    print(file_text(), end="")
