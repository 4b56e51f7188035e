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
from pathlib import Path

import numpy as np

from currigen._atomic import atomic_write_bytes
from currigen.domains.navigation.arena._grid import SIZE
from currigen.domains.navigation.arena._kernel_geometry import JGEA_CELL_SIZE
from currigen.domains.navigation.arena._panel import COORDINATES, draw_panel, has_ranges
from currigen.domains.navigation.arena._parse import AnyArena
from currigen.domains.navigation.arena._symbols import RANGE_SYMBOLS, SYMBOLS, Symbol, edge

logger = logging.getLogger("currigen.domains.navigation.arena")

Trajectory = np.ndarray
"""``(T, 2)`` or ``(T, k >= 2)`` array of positions in metres; columns beyond x, y are ignored."""

#: Font sizes in pixels at 100 dpi (they scale with ``dpi``). 10 px keeps every tick label
#: readable for a model after the provider's own resizing; 9 px is the floor tests hold.
TICK_PX = 10.0
TITLE_PX = 13.0
LEGEND_PX = 13.0

#: Space around each panel's square, in inches: tick labels left and below, title above.
_LEFT, _RIGHT, _TOP, _BOTTOM = 0.30, 0.06, 0.28, 0.22
_MIN_PANEL_IN = 1.6  # below this the 15 labels of a side no longer fit even every other one


def legend_labels(*, with_trajectories: bool, with_ranges: bool = False) -> list[str]:
    """The legend entries of a sheet, in order."""
    return [_symbol(k).label for k in _legend_keys(with_trajectories, with_ranges)]


def _legend_keys(with_paths: bool, with_ranges: bool) -> list[str]:
    keys = ["start", "target", "wall"] + (["trajectory", "end"] if with_paths else [])
    return keys + (["start_range", "target_range"] if with_ranges else [])


def _symbol(key: str) -> Symbol:
    return SYMBOLS[key] if key in SYMBOLS else RANGE_SYMBOLS[key]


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
    arenas: Sequence[AnyArena],
    path: str | os.PathLike[str] | None = None,
    *,
    trajectories: Sequence[Trajectory | Sequence[Trajectory] | None] | None = None,
    titles: Sequence[str] | None = None,
    ncols: int | None = None,
    dpi: int = 100,
    panel_size: float = 3.0,
    max_side_px: int | None = None,
    coordinates: str = "paper",
    cell_size: float = JGEA_CELL_SIZE,
) -> bytes:
    """Draw arenas side by side, optionally with robot trajectories.

    Each panel shows the frame and walls, the start, the target, a light grid of the 15 x 15
    cells with row and column numbers (row 0 on top, as in the text), and, when given, each
    trajectory with its end marked; :data:`SYMBOLS` says how each is drawn. An arena of
    segments gets thin lines every 0.05 or 0.1 m and labels in metres as its text writes them
    (y measured down from the top), and a light box over a start or target range. A legend
    below the panels names every symbol on the sheet.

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
        coordinates: The frame the walls are drawn in and the trajectories are given in:
            ``"paper"`` (y upward, as today's kernel simulates) or ``"jgea"`` (metres, y
            downward, as the jgea kernel simulates; grids at ``cell_size``). The picture looks
            the same in both.
        cell_size: A grid's cell side in metres under ``"jgea"``.

    Returns:
        The PNG file contents.

    Raises:
        ValueError: If ``arenas`` is empty, ``trajectories``/``titles`` have the wrong
            length, or ``coordinates`` or ``cell_size`` is not valid.
    """
    fig = sheet_figure(
        arenas,
        trajectories=trajectories,
        titles=titles,
        ncols=ncols,
        dpi=dpi,
        panel_size=panel_size,
        max_side_px=max_side_px,
        coordinates=coordinates,
        cell_size=cell_size,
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
    arenas: Sequence[AnyArena],
    *,
    trajectories=None,
    titles: Sequence[str] | None = None,
    ncols: int | None = None,
    dpi: int = 100,
    panel_size: float = 3.0,
    max_side_px: int | None = None,
    coordinates: str = "paper",
    cell_size: float = JGEA_CELL_SIZE,
):
    """The matplotlib ``Figure`` that :func:`render_arenas` saves (for tests and callers)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    arenas = list(arenas)
    n = len(arenas)
    if n == 0:
        raise ValueError("render_arenas needs at least one arena")
    if coordinates not in COORDINATES:
        raise ValueError(
            f"coordinates must be one of {', '.join(COORDINATES)}, not {coordinates!r}"
        )
    trajectories = [_as_list(t) for t in _per_arena(trajectories, n, "trajectories")]
    titles = _per_arena(titles, n, "titles")
    ncols = max(1, min(ncols or min(n, 4), n))
    nrows = math.ceil(n / ncols)
    keys = _legend_keys(any(trajectories), has_ranges(arenas))
    points = 72.0 / 100.0  # pixels at 100 dpi -> points

    # Fixed margins instead of a layout engine: constrained layout measured every tick label and
    # took most of the drawing time, and these sheets are drawn several times per stage.
    fig = Figure(dpi=dpi)
    FigureCanvasAgg(fig)
    panel, legend_cols, legend_h = _fit(fig, panel_size, ncols, nrows, keys, max_side_px)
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
        draw_panel(
            ax,
            arenas[k],
            tick_points=TICK_PX * points,
            label_every=label_every,
            coordinates=coordinates,
            cell_size=cell_size,
        )
        title = titles[k] if titles[k] is not None else arenas[k].name
        ax.set_title(title or f"arena {k}", fontsize=TITLE_PX * points, pad=3)
        for traj in trajectories[k]:
            _plot_trajectory(ax, traj)

    fig.legend(
        handles=_legend_handles(keys),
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
    keys = _legend_keys(with_trajectories, False)
    panel, _, legend_h = _fit(fig, panel_size, ncols, nrows, keys, max_side_px)
    return int(panel * ncols * dpi), int((panel * nrows + legend_h) * dpi)


def _fit(fig, panel_size, ncols, nrows, keys, max_side_px) -> tuple[float, int, float]:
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
        cols, legend_h = _legend_layout(fig, keys, LEGEND_PX * 72.0 / 100.0)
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


def _legend_layout(fig, keys: list[str], fontsize: float) -> tuple[int, float]:
    """Columns and height (inches) of the widest legend that fits the figure's width."""
    width_px = fig.get_size_inches()[0] * fig.dpi
    renderer = fig.canvas.get_renderer()
    handles = _legend_handles(keys)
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


def _legend_handles(keys: list[str]) -> list:
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    def handle(key: str):
        s = _symbol(key)
        if key in RANGE_SYMBOLS:
            return Patch(facecolor=s.color, alpha=0.18, edgecolor=s.color, label=s.label)
        if s.marker:
            return Line2D(
                [],
                [],
                color="none",
                marker=s.marker,
                markerfacecolor=s.color,
                markeredgecolor=edge(key),
                markersize=s.size,
                label=s.label,
            )
        return Line2D([], [], color=s.color, linewidth=max(s.linewidth, 1.6), label=s.label)

    return [handle(k) for k in keys]


def _plot_trajectory(ax, traj: np.ndarray) -> None:
    line, end = SYMBOLS["trajectory"], SYMBOLS["end"]
    ax.plot(traj[:, 0], traj[:, 1], color=line.color, linewidth=line.linewidth, zorder=line.zorder)
    ax.plot(
        *traj[-1, :2],
        marker=end.marker,
        color=end.color,
        markersize=end.size,
        markeredgecolor=edge("end"),
        markeredgewidth=0.6,
        zorder=end.zorder,
    )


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
