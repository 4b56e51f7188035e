"""Per-run views: metrics against stage, arena sheets of ``s*`` and the MAP-Elites archive.

Each function returns a matplotlib ``Figure``, so the report can inline it (``png_bytes``) and a
script can save it. Arena sheets reuse the images the run already drew (``behaviour.png``,
``test.png``) instead of simulating again.
"""

from __future__ import annotations

import io
import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # files only, also on machines without a display
import matplotlib.image as mpimg  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from currigen.experiments._figures import AXIS_LABELS  # noqa: E402
from currigen.experiments._palette import OKABE_ITO  # noqa: E402
from currigen.experiments._tidy import METRICS  # noqa: E402


def png_bytes(fig: plt.Figure, *, dpi: int = 110) -> bytes:
    """Render ``fig`` as PNG bytes and close it."""
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi, bbox_inches="tight")
    plt.close(fig)
    return buf.getvalue()


def _summary(run_dir: Path) -> dict:
    return json.loads((Path(run_dir) / "summary.json").read_text(encoding="utf-8"))


def run_progression_figure(run_dir: str | Path) -> plt.Figure:
    """Left: the three metrics against stage. Right: final distance on each test arena."""
    stages = _summary(Path(run_dir))["stages"]
    x = [s["stage"] for s in stages]
    fig, (left, right) = plt.subplots(1, 2, figsize=(8.4, 3.0), layout="constrained")
    for metric, color in zip(METRICS, OKABE_ITO, strict=False):
        y = [s["metrics"].get(metric) for s in stages]
        y = [np.nan if v is None else v for v in y]
        left.plot(x, y, marker="o", markersize=3, color=color, label=AXIS_LABELS[metric])
    left.set(xlabel="stage", ylabel="f (lower is better)")
    left.legend(fontsize=7, frameon=False)
    names = [t["name"] for t in stages[-1]["metrics"].get("test", [])] if stages else []
    for i, name in enumerate(names):
        y = [
            next((t["final_distance"] for t in s["metrics"]["test"] if t["name"] == name), np.nan)
            for s in stages
        ]
        right.plot(x, y, marker=".", color=OKABE_ITO[i % len(OKABE_ITO)], label=name)
    right.axhline(0.05, color="0.5", lw=0.8, ls="--")  # the "reached" threshold
    right.set(xlabel="stage", ylabel="final distance on test (m)")
    if names:
        right.legend(fontsize=7, frameon=False, ncols=2)
    for ax in (left, right):
        ax.grid(alpha=0.3)
        ax.xaxis.get_major_locator().set_params(integer=True)
    return fig


def arena_sheet(run_dir: str | Path, stage: int | None = None) -> plt.Figure | None:
    """``s*`` on the training arenas and on the test arenas, from a stage's images.

    Args:
        run_dir: The run directory.
        stage: Stage number; None for the last one.

    Returns:
        The figure, or None when the stage drew no images.
    """
    run_dir = Path(run_dir)
    stages = _summary(run_dir)["stages"]
    if not stages:
        return None
    record = stages[-1] if stage is None else next(s for s in stages if s["stage"] == stage)
    images = record.get("images") or {}
    panels = [
        (title, run_dir / images[key])
        for key, title in (("behaviour", "training arenas"), ("test", "test arenas"))
        if images.get(key) and (run_dir / images[key]).exists()
    ]
    if not panels:
        return None
    fig, axes = plt.subplots(
        1, len(panels), figsize=(5.0 * len(panels), 5.0), layout="constrained", squeeze=False
    )
    for ax, (title, path) in zip(axes[0], panels, strict=True):
        ax.imshow(mpimg.imread(path))
        ax.set_title(f"$s^\\star$ of stage {record['stage']} on the {title}", fontsize=10)
        ax.axis("off")
    return fig


def load_elites(path: str | Path) -> tuple[np.ndarray, np.ndarray, int, tuple[float, float]]:
    """Descriptors ``(n, 2)``, fitness ``(n,)``, bins and range of an ``archive.json``."""
    data = json.loads(Path(path).read_text(encoding="utf-8"))
    elites = data.get("elites")
    if elites is None:
        raise ValueError(f"{path}: no 'elites' list; expected an ArchiveSnapshot archive.json")
    desc = np.array([e["descriptors"] for e in elites], dtype=float).reshape(-1, 2)
    fit = np.array([e["fitness"] for e in elites], dtype=float)
    lo, hi = data.get("descriptor_range", (-0.5, 0.5))
    return desc, fit, int(data.get("bins", 10)), (float(lo), float(hi))


def archive_heatmap(
    path: str | Path, *, ax: plt.Axes | None = None, title: str | None = None
) -> plt.Figure:
    """Fitness of the elite in each descriptor cell of an ``archive.json`` (``ribs.visualize``).

    Descriptors are the final ``x_robot - x_target`` and ``y_robot - y_target`` averaged over the
    bag (metres). Values outside the range fall into the edge bins, as in the archive.
    """
    from ribs.archives import GridArchive
    from ribs.visualize import grid_archive_heatmap

    desc, fit, bins, (lo, hi) = load_elites(path)
    # pyribs maximizes, so the elites go in with objective -f (the lowest f wins a cell) and the
    # heatmap is drawn from a data frame whose objective is f again, so colours read as f.
    archive = GridArchive(
        solution_dim=(), dims=[bins, bins], ranges=[(lo, hi), (lo, hi)], solution_dtype=object
    )
    if len(fit):
        archive.add(np.arange(len(fit)).astype(object), -fit, desc)
    df = archive.data(return_type="pandas")
    df["objective"] = -df["objective"]
    fig = ax.figure if ax is not None else plt.figure(figsize=(4.0, 3.4), layout="constrained")
    ax = ax or fig.add_subplot()
    grid_archive_heatmap(
        archive,
        ax=ax,
        df=df,
        cmap="viridis_r",
        aspect="equal",
        cbar_kwargs={"label": "f (lower is better)"},
        pcm_kwargs={"edgecolors": "0.85", "linewidth": 0.3},
    )
    ax.set(xlabel=r"$\Delta x$ at the end (m)", ylabel=r"$\Delta y$ at the end (m)")
    ax.set_title(title or f"archive: {len(fit)} elites", fontsize=9)
    return fig
