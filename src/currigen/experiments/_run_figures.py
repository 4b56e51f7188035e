"""Per-run views: metrics against stage, arena sheets of ``s*`` and the MAP-Elites archive.

Each function returns a matplotlib ``Figure``, so the report can inline it (``png_bytes``) and a
script can save it. Arena sheets reuse the images the run drew (``behaviour.png``, ``test.png``),
drawing from the saved stage state only those the run left for later.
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

from currigen._legacy import upgrade_archive  # noqa: E402
from currigen.curriculum import RunDirectory, StageRecord, draw_missing_pictures  # noqa: E402
from currigen.experiments._figures import AXIS_LABELS  # noqa: E402
from currigen.experiments._palette import OKABE_ITO  # noqa: E402
from currigen.experiments._tidy import METRICS  # noqa: E402


def png_bytes(fig: plt.Figure, *, dpi: int = 110) -> bytes:
    """Render ``fig`` as PNG bytes and close it."""
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi, bbox_inches="tight")
    plt.close(fig)
    return buf.getvalue()


def _stages(run_dir: Path) -> list[StageRecord]:
    summary = RunDirectory(Path(run_dir)).read_summary()
    if summary is None:
        raise FileNotFoundError(f"{run_dir} holds no summary.json; is it a run directory?")
    return summary.stages


def distinct_colors(n: int) -> list[str]:
    """``n`` colours, no two alike: Okabe-Ito up to 8, ``tab20`` up to 20, then a hue circle."""
    if n <= len(OKABE_ITO):
        return list(OKABE_ITO[:n])
    cmap = plt.get_cmap("tab20" if n <= 20 else "hsv")
    return [matplotlib.colors.to_hex(cmap(i / (20 if n <= 20 else n))) for i in range(n)]


def _legend_below(ax: plt.Axes, ncols: int) -> None:
    """A legend under the axes, so it never covers a line."""
    ax.legend(
        fontsize=7, frameon=False, ncols=ncols, loc="upper center", bbox_to_anchor=(0.5, -0.22)
    )


def run_progression_figure(
    run_dir: str | Path, *, solved_below: float | None = None, solved_label: str = "solved"
) -> plt.Figure:
    """Left: the three metrics against stage. Right: quality on each held-out case.

    On the right, a filled marker means the case counted as solved at that stage; every case
    has its own colour, and ``solved_below`` (if given) is drawn as a labelled dashed line.
    Legends sit under the axes, outside the data.
    """
    stages = _stages(Path(run_dir))
    x = [s.stage for s in stages]
    fig, (left, right) = plt.subplots(1, 2, figsize=(9.0, 3.6), layout="constrained")
    for metric, color in zip(METRICS, OKABE_ITO, strict=False):
        y = [getattr(s.metrics, metric) for s in stages]
        y = [np.nan if v is None else v for v in y]
        left.plot(x, y, marker="o", markersize=3, color=color, label=AXIS_LABELS[metric])
    left.set(xlabel="stage", ylabel="f (lower is better)", title=r"$s^\star$ and the archive")
    _legend_below(left, 1)
    names = [t.name for t in stages[-1].metrics.test] if stages else []
    for name, color in zip(names, distinct_colors(len(names)), strict=True):
        scores = [next((t for t in s.metrics.test if t.name == name), None) for s in stages]
        y = [np.nan if t is None else t.quality for t in scores]
        right.plot(x, y, color=color, label=name)
        for xs, t in zip(x, scores, strict=True):
            if t is not None:
                face = color if t.solved else "white"
                right.plot(xs, t.quality, marker="o", markersize=4, color=color, mfc=face)
    if solved_below is not None:
        right.axhline(solved_below, color="0.35", linestyle="--", linewidth=1, label=solved_label)
    right.set(
        xlabel="stage",
        ylabel="quality on test (lower is better)",
        title=r"$s^\star$ on each test case (filled: solved)",
    )
    if names:
        _legend_below(right, 3)
    for ax in (left, right):
        ax.title.set_fontsize(9)
        ax.grid(alpha=0.3)
        ax.xaxis.get_major_locator().set_params(integer=True)
    return fig


def headline_curve_figure(run_dir: str | Path) -> plt.Figure:
    """The headline curve: mean f of each stage's s* on the held-out cases, against stage.

    The same policy's f on its own training cases is drawn thin and dashed for comparison.
    """
    stages = _stages(Path(run_dir))
    x = [s.stage for s in stages]
    fig, ax = plt.subplots(figsize=(4.6, 3.0), layout="constrained")
    test = [np.nan if s.metrics.f_test is None else s.metrics.f_test for s in stages]
    train = [np.nan if s.metrics.f_train is None else s.metrics.f_train for s in stages]
    ax.plot(x, test, marker="o", color=OKABE_ITO[1], linewidth=2, label=AXIS_LABELS["f_test"])
    ax.plot(
        x,
        train,
        marker=".",
        color="0.45",
        linewidth=1,
        linestyle="--",
        label=AXIS_LABELS["f_train"] + " (its training cases)",
    )
    if stages:
        ax.annotate(
            f"{test[-1]:.3f}",
            (x[-1], test[-1]),
            textcoords="offset points",
            xytext=(-6, 6),
            ha="right",
            fontsize=8,
            color=OKABE_ITO[1],
        )
    ax.set(xlabel="stage", ylabel="mean f (lower is better)")
    ax.set_title(r"training curve of $s^\star$ on the test cases", fontsize=9)
    ax.grid(alpha=0.3)
    ax.xaxis.get_major_locator().set_params(integer=True)
    _legend_below(ax, 1)
    return fig


def arena_sheet(run_dir: str | Path, stage: int | None = None) -> plt.Figure | None:
    """``s*`` on the training arenas and on the test arenas, from a stage's pictures.

    Args:
        run_dir: The run directory.
        stage: Stage number; None for the last one.

    Returns:
        The figure, or None when the stage drew no images.
    """
    run_dir = Path(run_dir)
    stages = _stages(run_dir)
    if not stages:
        return None
    record = stages[-1] if stage is None else next(s for s in stages if s.stage == stage)
    # A campaign's runs leave these to be drawn when wanted (RunConfig.pictures).
    pictures = draw_missing_pictures(run_dir, stages=[record.stage])[record.stage]
    panels = [
        (title, pictures[key])
        for key, title in (("behaviour", "training arenas"), ("test", "test arenas"))
        if key in pictures
    ]
    if not panels:
        return None
    fig, axes = plt.subplots(
        1, len(panels), figsize=(5.0 * len(panels), 5.0), layout="constrained", squeeze=False
    )
    for ax, (title, path) in zip(axes[0], panels, strict=True):
        ax.imshow(mpimg.imread(path))
        ax.set_title(f"$s^\\star$ of stage {record.stage} on the {title}", fontsize=10)
        ax.axis("off")
    return fig


def load_elites(path: str | Path) -> tuple[np.ndarray, np.ndarray, list[int], list[tuple]]:
    """Descriptors ``(n, D)``, fitness ``(n,)``, bins and ranges of an ``archive.json``.

    Reads the elites only, so any genotype's archive (and format ``currigen-archive/1``) works.
    """
    data = upgrade_archive(json.loads(Path(path).read_text(encoding="utf-8")))
    elites = data.get("elites")
    if elites is None or "descriptor_ranges" not in data:
        raise ValueError(f"{path}: no 'elites' list; expected an ArchiveSnapshot archive.json")
    ranges = [(float(lo), float(hi)) for lo, hi in data["descriptor_ranges"]]
    desc = np.array([e["descriptors"] for e in elites], dtype=float).reshape(-1, len(ranges))
    fit = np.array([e["fitness"] for e in elites], dtype=float)
    return desc, fit, [int(b) for b in data["bins"]], ranges


def archive_heatmap(
    path: str | Path, *, ax: plt.Axes | None = None, title: str | None = None
) -> plt.Figure:
    """Fitness of the elite in each descriptor cell of an ``archive.json`` (``ribs.visualize``).

    Descriptors are the final ``x_robot - x_target`` and ``y_robot - y_target`` averaged over the
    bag (metres). Values outside the range fall into the edge bins, as in the archive.
    """
    from ribs.archives import GridArchive
    from ribs.visualize import grid_archive_heatmap

    desc, fit, bins, ranges = load_elites(path)
    if len(ranges) != 2:
        raise ValueError(f"{path}: a heatmap needs 2 descriptors, the archive has {len(ranges)}")
    # pyribs maximizes, so the elites go in with objective -f (the lowest f wins a cell) and the
    # heatmap is drawn from a data frame whose objective is f again, so colours read as f.
    archive = GridArchive(solution_dim=(), dims=bins, ranges=ranges, solution_dtype=object)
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
