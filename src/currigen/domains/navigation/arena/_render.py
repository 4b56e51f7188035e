"""Draw arenas (and optional trajectories) as one PNG figure with a panel per arena.

matplotlib is imported inside the drawing functions, so importing
``currigen.domains.navigation.arena`` stays light.
The figure is built on a bare ``Figure`` with the Agg canvas, never through ``pyplot``: no global
state, no GUI backend, and the same input gives the same bytes.

These sheets are what a language model reads after every stage, so they are laid out for
legibility at the size sent: fonts are fixed in pixels at the reference 100 dpi (tick labels
10 px, titles and legend 13 px), a size limit shrinks the panels but never the text, the legend
is measured and wrapped until it fits the sheet, and the start and target are drawn above the
trajectory. :data:`SYMBOLS` is the one description of the symbols: the legend is drawn from it
and :func:`picture_key` writes it out in words for the prompts.
"""

from __future__ import annotations

import io
import logging
import math
import os
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from currigen._atomic import atomic_write_bytes
from currigen.domains.navigation.arena._arena import Arena
from currigen.domains.navigation.arena._grid import SIZE

logger = logging.getLogger("currigen.domains.navigation.arena")

Trajectory = np.ndarray
"""``(T, 2)`` or ``(T, k >= 2)`` array of positions in metres; columns beyond x, y are ignored."""

_GRID_COLOR = "#d9d9d9"

#: Font sizes in pixels at 100 dpi (they scale with ``dpi``). 10 px keeps every tick label
#: readable for a model after the provider's own resizing; 9 px is the floor tests hold.
TICK_PX = 10.0
TITLE_PX = 13.0
LEGEND_PX = 13.0

#: Space around each panel's square, in inches: tick labels left and below, title above.
_LEFT, _RIGHT, _TOP, _BOTTOM = 0.30, 0.06, 0.28, 0.22
_MIN_PANEL_IN = 1.6  # below this the 15 labels of a side no longer fit even every other one


@dataclass(frozen=True)
class Symbol:
    """One kind of mark on a sheet: how it is drawn and how the prompt names it.

    Attributes:
        label: Legend label.
        words: The mark in words, as the prompts describe it (``"green disc"``).
        color: Face or line colour.
        marker: matplotlib marker, or ``""`` for a line.
        size: Marker size in points (0 for a line).
        linewidth: Line width in points (0 for a marker).
        zorder: Drawing order; higher is drawn on top.
    """

    label: str
    words: str
    color: str
    marker: str = ""
    size: float = 0.0
    linewidth: float = 0.0
    zorder: float = 2.0


#: The marks of a sheet, in legend order. Start and target sit above the trajectory (zorder 5,
#: 6 > 3, 4) so a path that runs over them never hides them.
SYMBOLS: dict[str, Symbol] = {
    "start": Symbol("start", "green disc", "#1a9641", "o", 8.0, zorder=5),
    "target": Symbol("target", "red star", "#d7191c", "*", 13.0, zorder=6),
    "wall": Symbol("wall", "black line", "black", linewidth=2.0, zorder=2),
    "trajectory": Symbol("trajectory", "blue line", "#2c7bb6", linewidth=1.2, zorder=3),
    "end": Symbol("end of trajectory", "blue cross", "#2c7bb6", "X", 8.0, zorder=4),
}


def legend_labels(*, with_trajectories: bool) -> list[str]:
    """The legend entries of a sheet, in order."""
    keys = ["start", "target", "wall"] + (["trajectory", "end"] if with_trajectories else [])
    return [SYMBOLS[k].label for k in keys]


def picture_key(*, with_trajectories: bool = True) -> str:
    """The symbols of a sheet in words, for a prompt (what :func:`render_arenas` draws)."""
    s = SYMBOLS
    marks = [
        f"the start is a {s['start'].words}",
        f"the target a {s['target'].words}",
        f"walls are {s['wall'].words}s (the square border is the arena's outer wall)",
    ]
    if with_trajectories:
        marks += [
            f"the robot's trajectory is a {s['trajectory'].words}",
            f"a {s['end'].words} marks where it ended",
        ]
    return (
        "In each panel " + ", ".join(marks[:-1]) + f" and {marks[-1]}. "
        f"Thin grey lines divide the {SIZE} x {SIZE} cells of the grid; the numbers on the left "
        "are the row numbers, from 0 at the top, and those along the bottom the column numbers, "
        "from 0 at the left. Each panel's title names the arena"
        + (" and gives the final distance d of the policy on it." if with_trajectories else ".")
    )


def render_arenas(
    arenas: Sequence[Arena],
    path: str | os.PathLike[str] | None = None,
    *,
    trajectories: Sequence[Trajectory | Sequence[Trajectory] | None] | None = None,
    titles: Sequence[str] | None = None,
    ncols: int | None = None,
    dpi: int = 100,
    panel_size: float = 3.0,
    max_side_px: int | None = None,
) -> bytes:
    """Draw arenas side by side, optionally with robot trajectories.

    Each panel shows the frame and walls, the start, the target, a light grid of the 15 x 15
    cells with row and column numbers (row 0 on top, as in the text), and, when given, each
    trajectory with its end marked; :data:`SYMBOLS` says how each is drawn. A legend below the
    panels names every symbol on the sheet.

    Args:
        arenas: Arenas to draw, one panel each, left to right then top to bottom.
        path: If given, the PNG is also written there.
        trajectories: One entry per arena: ``None``, a ``(T, 2)`` array (extra columns such as a
            heading are ignored), or a list of such arrays.
        titles: One title per arena; defaults to the arena names.
        ncols: Panels per row; defaults to at most 4.
        dpi: Resolution, dots per inch (fonts scale with it).
        panel_size: Side of one panel in inches, before ``max_side_px``.
        max_side_px: Longest side of the image in pixels; panels shrink to fit, text does not.

    Returns:
        The PNG file contents.

    Raises:
        ValueError: If ``arenas`` is empty or ``trajectories``/``titles`` have the wrong
            length.
    """
    fig = sheet_figure(
        arenas,
        trajectories=trajectories,
        titles=titles,
        ncols=ncols,
        dpi=dpi,
        panel_size=panel_size,
        max_side_px=max_side_px,
    )
    buf = io.BytesIO()
    # No "Software" entry: PNG metadata must not vary between matplotlib versions or runs. The
    # legend's entries go in "Description", so a test can check the images a run sent.
    legend = ", ".join(t.get_text() for t in fig.legends[0].get_texts())
    metadata = {"Software": None, "Description": f"legend: {legend}"}
    fig.savefig(buf, format="png", dpi=dpi, metadata=metadata)
    data = buf.getvalue()
    if path is not None:
        atomic_write_bytes(Path(path), data)
    return data


def sheet_figure(
    arenas: Sequence[Arena],
    *,
    trajectories=None,
    titles: Sequence[str] | None = None,
    ncols: int | None = None,
    dpi: int = 100,
    panel_size: float = 3.0,
    max_side_px: int | None = None,
):
    """The matplotlib ``Figure`` that :func:`render_arenas` saves (for tests and callers)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    arenas = list(arenas)
    n = len(arenas)
    if n == 0:
        raise ValueError("render_arenas needs at least one arena")
    trajectories = [_as_list(t) for t in _per_arena(trajectories, n, "trajectories")]
    titles = _per_arena(titles, n, "titles")
    ncols = max(1, min(ncols or min(n, 4), n))
    nrows = math.ceil(n / ncols)
    with_paths = any(trajectories)
    points = 72.0 / 100.0  # pixels at 100 dpi -> points

    # Fixed margins instead of a layout engine: constrained layout measured every tick label and
    # took most of the drawing time, and these sheets are drawn several times per stage.
    fig = Figure(dpi=dpi)
    FigureCanvasAgg(fig)
    panel, legend_cols, legend_h = _fit(fig, panel_size, ncols, nrows, with_paths, max_side_px)
    fig_w, fig_h = panel * ncols, panel * nrows + legend_h
    fig.set_size_inches(fig_w, fig_h)

    side = min(panel - _LEFT - _RIGHT, panel - _TOP - _BOTTOM)
    label_every = 1 if side * dpi / SIZE >= 1.25 * TICK_PX * dpi / 100 else 2
    for k in range(nrows * ncols):
        r, c = divmod(k, ncols)
        x0 = (c * panel + _LEFT) / fig_w
        y0 = (fig_h - (r + 1) * panel + _BOTTOM) / fig_h
        ax = fig.add_axes((x0, y0, side / fig_w, side / fig_h))
        if k >= n:
            ax.set_axis_off()
            continue
        _draw_arena(ax, arenas[k], TICK_PX * points, label_every)
        title = titles[k] if titles[k] is not None else arenas[k].name
        ax.set_title(title or f"arena {k}", fontsize=TITLE_PX * points, pad=3)
        for traj in trajectories[k]:
            _plot_trajectory(ax, traj)

    fig.legend(
        handles=_legend_handles(with_paths),
        loc="lower center",
        bbox_to_anchor=(0.5, 0.0),
        ncol=legend_cols,
        frameon=False,
        fontsize=LEGEND_PX * points,
        handlelength=1.6,
        columnspacing=1.2,
    )
    return fig


def sheet_size_px(
    n: int,
    *,
    with_trajectories: bool = True,
    dpi: int = 100,
    panel_size: float = 3.0,
    max_side_px: int | None = None,
) -> tuple[int, int]:
    """``(width, height)`` in pixels of the sheet of ``n`` arenas, without drawing it (for cost
    estimates: providers bill images by their pixels)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    if n < 1:
        raise ValueError("a sheet has at least one arena")
    ncols = min(n, 4)
    nrows = math.ceil(n / ncols)
    fig = Figure(dpi=dpi)
    FigureCanvasAgg(fig)
    panel, _, legend_h = _fit(fig, panel_size, ncols, nrows, with_trajectories, max_side_px)
    return int(panel * ncols * dpi), int((panel * nrows + legend_h) * dpi)


def _fit(fig, panel_size, ncols, nrows, with_paths, max_side_px) -> tuple[float, int, float]:
    """Panel side (inches) and legend columns and height (inches) within ``max_side_px``.

    Panels never shrink below the size at which their labels stay readable: a sheet with too
    many rows for the limit comes out larger than asked, with a warning, rather than unreadable.
    """
    dpi = fig.dpi
    floor = min(_MIN_PANEL_IN, panel_size)
    panel = panel_size if max_side_px is None else min(panel_size, max_side_px / dpi / ncols)
    panel = max(panel, floor)
    for _ in range(4):  # a narrower sheet may wrap the legend onto one more row; then refit
        fig.set_size_inches(panel * ncols, panel * nrows)
        cols, legend_h = _legend_layout(fig, with_paths, LEGEND_PX * 72.0 / 100.0)
        height = panel * nrows + legend_h
        if max_side_px is None or max(height, panel * ncols) * dpi <= max_side_px + 0.5:
            return panel, cols, legend_h
        if panel <= floor:
            break
        panel = max(floor, min(panel, (max_side_px / dpi - legend_h) / nrows))
    logger.warning(
        "%d arenas do not fit in %d px with readable labels; the image is %d px instead",
        ncols * nrows,
        max_side_px,
        round(max(height, panel * ncols) * dpi),
    )
    return panel, cols, legend_h


def _legend_layout(fig, with_paths: bool, fontsize: float) -> tuple[int, float]:
    """Columns and height (inches) of the widest legend that fits the figure's width."""
    width_px = fig.get_size_inches()[0] * fig.dpi
    renderer = fig.canvas.get_renderer()
    handles = _legend_handles(with_paths)
    for cols in range(len(handles), 0, -1):
        legend = fig.legend(
            handles=handles,
            ncol=cols,
            frameon=False,
            fontsize=fontsize,
            handlelength=1.6,
            columnspacing=1.2,
        )
        box = legend.get_window_extent(renderer)
        legend.remove()
        if box.width <= width_px - 4 or cols == 1:
            return cols, box.height / fig.dpi + 0.06
    raise AssertionError("unreachable")


def _legend_handles(with_paths: bool) -> list:
    from matplotlib.lines import Line2D

    def handle(key: str) -> Line2D:
        s = SYMBOLS[key]
        if s.marker:
            return Line2D([], [], color="none", marker=s.marker, markerfacecolor=s.color,
                          markeredgecolor=_edge(key), markersize=s.size, label=s.label)  # fmt: skip
        return Line2D([], [], color=s.color, linewidth=max(s.linewidth, 1.6), label=s.label)

    keys = ["start", "target", "wall"] + (["trajectory", "end"] if with_paths else [])
    return [handle(k) for k in keys]


def _edge(key: str) -> str:
    # Start and target get a black outline so they stand out on the blue path; the end cross
    # gets a dark blue one so it reads as a cross even where the line runs under it.
    return "#08306b" if key == "end" else "black"


def _plot_trajectory(ax, traj: np.ndarray) -> None:
    line, end = SYMBOLS["trajectory"], SYMBOLS["end"]
    ax.plot(traj[:, 0], traj[:, 1], color=line.color, linewidth=line.linewidth,
            zorder=line.zorder)  # fmt: skip
    ax.plot(*traj[-1, :2], marker=end.marker, color=end.color, markersize=end.size,
            markeredgecolor=_edge("end"), markeredgewidth=0.6, zorder=end.zorder)  # fmt: skip


def _draw_arena(ax, arena: Arena, tick_points: float, label_every: int) -> None:
    from matplotlib.collections import LineCollection

    centres = (np.arange(SIZE) + 0.5) / SIZE
    # One collection per kind of line: a Line2D each made the grid the costliest part to draw.
    inner = np.arange(1, SIZE) / SIZE
    cells = [((0, v), (1, v)) for v in inner] + [((v, 0), (v, 1)) for v in inner]
    ax.add_collection(LineCollection(cells, colors=_GRID_COLOR, linewidths=0.5, zorder=0))
    wall = SYMBOLS["wall"]
    walls = [((x1, y1), (x2, y2)) for x1, y1, x2, y2 in arena.segments]
    ax.add_collection(LineCollection(walls, colors=wall.color, linewidths=wall.linewidth,
                                     capstyle="butt", zorder=wall.zorder))  # fmt: skip
    for key, where in (("start", arena.start), ("target", arena.target)):
        s = SYMBOLS[key]
        ax.plot(*where, marker=s.marker, color=s.color, markeredgecolor=_edge(key),
                markeredgewidth=1.0, markersize=s.size, zorder=s.zorder)  # fmt: skip
    # Label cells by row and column so a reader can match the picture to the grid text. Plain
    # texts, not ticks: matplotlib's Tick objects took most of the drawing time.
    pad = 1.5 / 72.0  # inches between a label and the panel
    for i in range(0, SIZE, label_every):
        ax.annotate(str(i), (centres[i], 0.0), xycoords=("data", "axes fraction"),
                    xytext=(0, -pad * 72), textcoords="offset points", ha="center", va="top",
                    fontsize=tick_points, gid="cell-label")  # fmt: skip
        ax.annotate(str(i), (0.0, 1.0 - centres[i]), xycoords=("axes fraction", "data"),
                    xytext=(-pad * 72, 0), textcoords="offset points", ha="right",
                    va="center_baseline", fontsize=tick_points, gid="cell-label")  # fmt: skip
    ax.set_xticks([])
    ax.set_yticks([])
    margin = 0.01
    ax.set_xlim(-margin, 1 + margin)
    ax.set_ylim(-margin, 1 + margin)  # y upward: row 0 (largest y) is on top
    ax.set_aspect("equal")
    for spine in ax.spines.values():
        spine.set_visible(False)


def _per_arena(values, n: int, what: str) -> list:
    if values is None:
        return [None] * n
    values = list(values)
    if len(values) != n:
        raise ValueError(f"{what} has {len(values)} entries but there are {n} arenas")
    return values


def _as_list(entry) -> list[np.ndarray]:
    if entry is None:
        return []
    single = isinstance(entry, np.ndarray) and entry.ndim == 2
    entries = [entry] if single else list(entry)
    out = []
    for traj in entries:
        traj = np.asarray(traj, dtype=np.float64)
        if traj.ndim != 2 or traj.shape[1] < 2 or len(traj) == 0:
            raise ValueError(f"a trajectory must be a (T, 2) array, got shape {traj.shape}")
        out.append(traj)
    return out
