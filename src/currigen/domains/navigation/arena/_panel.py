"""Draw one arena into one matplotlib axes: a grid's cells or an arena of segments, in either frame.

The picture is the same in both frames: in the paper frame (y upward) the axes run upward, in
the jgea frame (y downward) they are turned over, so row 0 and the top of an arena of segments
are always on top. Labels name what the text says: a grid's row and column numbers, or an arena
of segments' coordinates in metres as written (y measured down from the top), whatever the
frame the panel is drawn in. Trajectories are drawn by the caller, in the panel's frame.
"""

from __future__ import annotations

import numpy as np

from currigen.domains.navigation.arena._arena import Arena
from currigen.domains.navigation.arena._grid import SIZE
from currigen.domains.navigation.arena._kernel_geometry import JGEA_CELL_SIZE, ArenaGeometry
from currigen.domains.navigation.arena._parse import AnyArena
from currigen.domains.navigation.arena._symbols import GRID_COLOR, RANGE_SYMBOLS, SYMBOLS, edge

COORDINATES = ("paper", "jgea")
"""The frames a sheet can be drawn in (``_kernel_geometry.py``)."""

_PAD_POINTS = 1.5  # between a label and the panel


def panel_geometry(arena: AnyArena, coordinates: str, cell_size: float) -> ArenaGeometry:
    """The geometry drawn for ``arena`` in the frame ``coordinates``."""
    if coordinates == "paper":
        return arena.paper_geometry()
    if coordinates == "jgea":
        return arena.jgea_geometry(cell_size)
    raise ValueError(f"coordinates must be one of {', '.join(COORDINATES)}, not {coordinates!r}")


def draw_panel(
    ax,
    arena: AnyArena,
    *,
    tick_points: float,
    label_every: int,
    coordinates: str = "paper",
    cell_size: float = JGEA_CELL_SIZE,
) -> None:
    """Draw the walls, the start, the target and the labels of one arena.

    Args:
        ax: A matplotlib axes.
        arena: A grid or an arena of segments.
        tick_points: Label font size in points.
        label_every: Label every k-th row and column of a grid (1 or 2).
        coordinates: ``"paper"`` (y upward) or ``"jgea"`` (y downward); trajectories drawn on
            the axes afterwards must be in the same frame.
        cell_size: A grid's cell side in the jgea frame, in metres.
    """
    from matplotlib.collections import LineCollection

    geometry = panel_geometry(arena, coordinates, cell_size)
    width, height = geometry.extent
    if isinstance(arena, Arena):
        lines = _grid_lines(width, height)
    else:
        lines = _metre_lines(width, height)
        _draw_ranges(ax, arena, geometry)
    # One collection per kind of line: a Line2D each made the grid the costliest part to draw.
    ax.add_collection(LineCollection(lines, colors=GRID_COLOR, linewidths=0.5, zorder=0))
    wall = SYMBOLS["wall"]
    walls = [((x1, y1), (x2, y2)) for x1, y1, x2, y2 in geometry.segments]
    ax.add_collection(
        LineCollection(
            walls, colors=wall.color, linewidths=wall.linewidth, capstyle="butt", zorder=wall.zorder
        )
    )
    for key, where in (("start", geometry.start), ("target", geometry.target)):
        s = SYMBOLS[key]
        ax.plot(
            *where,
            marker=s.marker,
            color=s.color,
            markeredgecolor=edge(key),
            markeredgewidth=1.0,
            markersize=s.size,
            zorder=s.zorder,
        )
    if isinstance(arena, Arena):
        _grid_labels(ax, width, height, geometry.y_down, tick_points, label_every)
    else:
        _metre_labels(ax, width, height, geometry.y_down, tick_points)
    ax.set_xticks([])
    ax.set_yticks([])
    margin = 0.01 * max(width, height)
    ax.set_xlim(-margin, width + margin)
    if geometry.y_down:
        ax.set_ylim(height + margin, -margin)  # y downward: the top (y = 0) is on top
    else:
        ax.set_ylim(-margin, height + margin)  # y upward: row 0 (largest y) is on top
    ax.set_aspect("equal")
    for spine in ax.spines.values():
        spine.set_visible(False)


def _grid_lines(width: float, height: float) -> list:
    inner_x = np.arange(1, SIZE) / SIZE * width
    inner_y = np.arange(1, SIZE) / SIZE * height
    return [((0, v), (width, v)) for v in inner_y] + [((v, 0), (v, height)) for v in inner_x]


def _grid_labels(ax, width, height, y_down, tick_points, label_every) -> None:
    # Label cells by row and column so a reader can match the picture to the grid text. Plain
    # texts, not ticks: matplotlib's Tick objects took most of the drawing time.
    centres = (np.arange(SIZE) + 0.5) / SIZE
    for i in range(0, SIZE, label_every):
        row_y = centres[i] * height if y_down else height - centres[i] * height
        _label(ax, str(i), centres[i] * width, row_y, tick_points)


def _tick_step(side: float) -> float:
    """A round label step that puts at most 6 labels along a side."""
    return next(
        (step for step in (0.1, 0.2, 0.25, 0.5, 1.0, 2.0, 5.0) if side / step <= 5.0 + 1e-9), 10.0
    )


def _metre_lines(width: float, height: float) -> list:
    step = _tick_step(max(width, height)) / 2
    xs = np.arange(step, width - 1e-9, step)
    ys = np.arange(step, height - 1e-9, step)
    return [((0, v), (width, v)) for v in ys] + [((v, 0), (v, height)) for v in xs]


def _metre_labels(ax, width, height, y_down, tick_points) -> None:
    step = _tick_step(max(width, height))
    for k in range(int(np.floor(max(width, height) / step + 1e-9)) + 1):
        value = k * step
        text = f"{value:g}"
        x = value if value <= width + 1e-9 else None
        y = value if value <= height + 1e-9 else None
        # The numbers are the text's (y measured down from the top) in either frame.
        _label(ax, text, x, None if y is None else (y if y_down else height - y), tick_points)


def _label(ax, text: str, x: float | None, y: float | None, tick_points: float) -> None:
    if x is not None:
        ax.annotate(
            text,
            (x, 0.0),
            xycoords=("data", "axes fraction"),
            xytext=(0, -_PAD_POINTS),
            textcoords="offset points",
            ha="center",
            va="top",
            fontsize=tick_points,
            gid="cell-label",
        )
    if y is not None:
        ax.annotate(
            text,
            (0.0, y),
            xycoords=("axes fraction", "data"),
            xytext=(-_PAD_POINTS, 0),
            textcoords="offset points",
            ha="right",
            va="center_baseline",
            fontsize=tick_points,
            gid="cell-label",
        )


def _draw_ranges(ax, arena, geometry: ArenaGeometry) -> None:
    """Light boxes over the start and target ranges that are not points."""
    from matplotlib.patches import Rectangle

    height = geometry.extent[1]
    for key, ((xlo, xhi), (ylo, yhi)) in (
        ("start_range", arena.spec.start),
        ("target_range", arena.spec.target),
    ):
        if xlo == xhi and ylo == yhi:
            continue
        if not geometry.y_down:
            ylo, yhi = height - yhi, height - ylo
        s = RANGE_SYMBOLS[key]
        ax.add_patch(
            Rectangle(
                (xlo, ylo),
                xhi - xlo,
                yhi - ylo,
                facecolor=s.color,
                alpha=0.18,
                edgecolor=s.color,
                linewidth=0.8,
                zorder=s.zorder,
            )
        )


def has_ranges(arenas) -> bool:
    """Whether any arena of the sheet shows a start or target range."""
    return any(not isinstance(a, Arena) and _shows_range(a) for a in arenas)


def _shows_range(arena) -> bool:
    return any(lo != hi for lo, hi in (*arena.spec.start, *arena.spec.target))
