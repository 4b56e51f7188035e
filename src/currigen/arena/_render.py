"""Draw arenas (and optional trajectories) as one PNG figure with a panel per arena.

matplotlib is imported inside :func:`render_arenas`, so importing ``currigen.arena`` stays light.
The figure is built on a bare ``Figure`` with the Agg canvas, never through ``pyplot``: no global
state, no GUI backend, and the same input gives the same bytes.
"""

from __future__ import annotations

import io
import math
import os
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from currigen.arena._arena import Arena
from currigen.arena._grid import SIZE

Trajectory = np.ndarray
"""``(T, 2)`` or ``(T, k >= 2)`` array of positions in metres; columns beyond x, y are ignored."""

_START_COLOR = "#1a9641"
_TARGET_COLOR = "#d7191c"
_PATH_COLOR = "#2c7bb6"
_GRID_COLOR = "#d9d9d9"


def render_arenas(
    arenas: Sequence[Arena],
    path: str | os.PathLike[str] | None = None,
    *,
    trajectories: Sequence[Trajectory | Sequence[Trajectory] | None] | None = None,
    titles: Sequence[str] | None = None,
    ncols: int | None = None,
    dpi: int = 100,
    panel_size: float = 3.0,
) -> bytes:
    """Draw arenas side by side, optionally with robot trajectories.

    Each panel shows the frame and walls (black), the start (green disc), the target (red star),
    a light grid of the 15 x 15 cells with row and column numbers (row 0 on top, as in the text),
    and, when given, each trajectory as a blue line with its end marked by a cross.

    Args:
        arenas: Arenas to draw, one panel each, left to right then top to bottom.
        path: If given, the PNG is also written there.
        trajectories: One entry per arena: ``None``, a ``(T, 2)`` array (extra columns such as a
            heading are ignored), or a list of such arrays.
        titles: One title per arena; defaults to the arena names.
        ncols: Panels per row; defaults to at most 4.
        dpi: Resolution, dots per inch.
        panel_size: Side of one panel in inches.

    Returns:
        The PNG file contents.

    Raises:
        ValueError: If ``arenas`` is empty or ``trajectories``/``titles`` have the wrong length.
    """
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    from matplotlib.lines import Line2D

    arenas = list(arenas)
    n = len(arenas)
    if n == 0:
        raise ValueError("render_arenas needs at least one arena")
    trajectories = _per_arena(trajectories, n, "trajectories")
    titles = _per_arena(titles, n, "titles")
    ncols = max(1, min(ncols or min(n, 4), n))
    nrows = math.ceil(n / ncols)

    # Fixed margins instead of a layout engine: constrained layout measured every tick label and
    # took most of the drawing time, and these sheets are drawn several times per stage.
    legend_h = 0.45  # inches at the bottom for the shared legend
    fig_w = panel_size * ncols
    fig_h = panel_size * nrows + legend_h
    fig = Figure(figsize=(fig_w, fig_h), dpi=dpi)
    FigureCanvasAgg(fig)
    left, right, top, bottom = 0.32, 0.08, 0.32, 0.22  # inches around each panel's square
    side = min(panel_size - left - right, panel_size - top - bottom)
    axes = []
    for k in range(nrows * ncols):
        r, c = divmod(k, ncols)
        x0 = (c * panel_size + left) / fig_w
        y0 = (fig_h - (r + 1) * panel_size + bottom) / fig_h
        axes.append(fig.add_axes((x0, y0, side / fig_w, side / fig_h)))
    axes = np.array(axes, dtype=object).reshape(nrows, ncols)
    any_path = False
    for i, ax in enumerate(axes.flat):
        if i >= n:
            ax.set_axis_off()
            continue
        arena = arenas[i]
        _draw_arena(ax, arena)
        title = titles[i] if titles[i] is not None else arena.name
        ax.set_title(title or f"arena {i}", fontsize=10)
        for traj in _as_list(trajectories[i]):
            any_path = True
            ax.plot(traj[:, 0], traj[:, 1], color=_PATH_COLOR, linewidth=1.2, zorder=3)
            ax.plot(*traj[-1, :2], marker="X", color=_PATH_COLOR, markersize=7, zorder=5)

    handles = [
        Line2D([], [], color="none", marker="o", markerfacecolor=_START_COLOR,
               markeredgecolor="black", markersize=8, label="start"),
        Line2D([], [], color="none", marker="*", markerfacecolor=_TARGET_COLOR,
               markeredgecolor="black", markersize=11, label="target"),
        Line2D([], [], color="black", linewidth=2, label="wall"),
    ]  # fmt: skip
    if any_path:
        handles.append(Line2D([], [], color=_PATH_COLOR, marker="X", label="trajectory (X = end)"))
    fig.legend(
        handles=handles,
        loc="lower center",
        bbox_to_anchor=(0.5, 0.0),
        ncol=len(handles),
        frameon=False,
        fontsize=9,
    )

    buf = io.BytesIO()
    # No "Software" entry: PNG metadata must not vary between matplotlib versions or runs.
    fig.savefig(buf, format="png", dpi=dpi, metadata={"Software": None})
    data = buf.getvalue()
    if path is not None:
        Path(path).write_bytes(data)
    return data


def _draw_arena(ax, arena: Arena) -> None:
    centres = (np.arange(SIZE) + 0.5) / SIZE
    for k in range(1, SIZE):
        ax.axhline(k / SIZE, color=_GRID_COLOR, linewidth=0.5, zorder=0)
        ax.axvline(k / SIZE, color=_GRID_COLOR, linewidth=0.5, zorder=0)
    for x1, y1, x2, y2 in arena.segments:
        ax.plot([x1, x2], [y1, y2], color="black", linewidth=2, solid_capstyle="butt", zorder=2)
    ax.plot(*arena.start, marker="o", color=_START_COLOR, markeredgecolor="black",
            markersize=8, zorder=4)  # fmt: skip
    ax.plot(*arena.target, marker="*", color=_TARGET_COLOR, markeredgecolor="black",
            markersize=12, zorder=4)  # fmt: skip
    # Label cells by row and column so a reader can match the picture to the grid text.
    ax.set_xticks(centres, [str(c) for c in range(SIZE)], fontsize=5)
    ax.set_yticks(1.0 - centres, [str(r) for r in range(SIZE)], fontsize=5)
    ax.tick_params(length=0, pad=1)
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
