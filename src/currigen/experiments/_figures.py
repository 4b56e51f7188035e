"""Campaign figures: progression over stages, final distributions, progressive versus batch.

Every figure is written as PNG (for the report) and PDF (for papers) into ``DIR/figures/``.
Methods keep their campaign colour in every figure (``method_colors``).
"""

from __future__ import annotations

import io
from collections.abc import Sequence
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # files only; never open a window, also on machines without a display
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from matplotlib.font_manager import FontProperties  # noqa: E402

from currigen._atomic import atomic_write_bytes  # noqa: E402
from currigen.experiments._palette import method_colors  # noqa: E402
from currigen.experiments._tidy import AT, METRICS, final_rows, method_labels  # noqa: E402

AXIS_LABELS = {
    "f_train": r"$f(s^\star; C_\mathrm{train})$",
    "f_test": r"$f(s^\star; C_\mathrm{test})$",
    "archive_best_test": r"$\min_s f(s; C_\mathrm{test})$",
    "f_val_test": r"$f(s_v; C_\mathrm{test})$",
}


def save(fig: plt.Figure, stem: Path) -> list[Path]:
    """Write ``stem.png`` (150 dpi) and ``stem.pdf`` and close the figure.

    Each file is rendered in memory and replaced atomically, so a campaign killed while its
    figures are drawn leaves whole files (the report step draws them again on resume).
    """
    paths = [stem.with_suffix(".png"), stem.with_suffix(".pdf")]
    for p in paths:
        buf = io.BytesIO()
        fig.savefig(buf, format=p.suffix[1:], dpi=150, bbox_inches="tight")
        atomic_write_bytes(p, buf.getvalue())
    plt.close(fig)
    return paths


def plot_progression(
    ax: plt.Axes,
    results: pd.DataFrame,
    metric: str,
    methods: Sequence[str],
    colors: dict[str, str],
    labels: dict[str, str],
) -> None:
    """Median (line) and interquartile range (band) over repetitions, against stage."""
    prog = results[results["variant"] == "progressive"]
    for m in methods:
        rows = prog[prog["method"] == m]
        if rows.empty:
            continue
        q = rows.groupby("stage")[metric].quantile([0.25, 0.5, 0.75]).unstack()
        ax.fill_between(q.index, q[0.25], q[0.75], color=colors[m], alpha=0.2, linewidth=0)
        ax.plot(q.index, q[0.5], color=colors[m], marker="o", markersize=3, label=labels.get(m, m))
    ax.set_xlabel("stage")
    ax.set_ylabel(AXIS_LABELS.get(metric, metric))
    ax.xaxis.get_major_locator().set_params(integer=True)
    ax.grid(alpha=0.3)


def _levels(pairs: list[tuple[int, int]]) -> list[int]:
    """Stack brackets: each gets the lowest level on which it overlaps no earlier bracket."""
    taken: list[list[tuple[int, int]]] = []
    out = []
    for lo, hi in sorted(pairs, key=lambda p: (p[1] - p[0], p[0])):
        level = next(
            (i for i, spans in enumerate(taken) if all(hi < a or lo > b for a, b in spans)),
            len(taken),
        )
        if level == len(taken):
            taken.append([])
        taken[level].append((lo, hi))
        out.append(((lo, hi), level))
    lookup = dict(out)
    return [lookup[p] for p in pairs]


def _stars(p: float) -> str:
    return "***" if p < 0.001 else "**" if p < 0.01 else "*"


def _set_method_ticks(ax: plt.Axes, positions: Sequence[float], names: Sequence[str]) -> None:
    """One tick label per method, broken at spaces (then slanted) when they would not fit
    side by side: "Procedural v1" beside "Procedural v2" collides at four boxes a panel."""
    size = FontProperties(size=plt.rcParams["xtick.labelsize"]).get_size_in_points()
    width_in = ax.get_position().width * ax.figure.get_figwidth()
    fits = width_in * 72 / (0.55 * size) / max(1, len(names))  # about 0.55 em a character
    shown, slanted = list(names), False
    if max(map(len, shown), default=0) > fits:
        shown = [_break_at_middle_space(n) for n in shown]
        if max(len(line) for n in shown for line in n.split("\n")) > fits:
            shown, slanted = list(names), True  # slanted on one line reads better than both
    ax.set_xticks(
        list(positions), shown, rotation=30 if slanted else 0, ha="right" if slanted else "center"
    )


def _break_at_middle_space(name: str) -> str:
    """``name`` on two lines, broken at the space nearest its middle (as it is without one)."""
    spaces = [i for i, c in enumerate(name) if c == " "]
    if not spaces:
        return name
    cut = min(spaces, key=lambda i: abs(i - len(name) / 2))
    return name[:cut] + "\n" + name[cut + 1 :]


def plot_final(
    ax: plt.Axes,
    final: pd.DataFrame,
    metric: str,
    methods: Sequence[str],
    colors: dict[str, str],
    labels: dict[str, str],
    pairs: pd.DataFrame | None = None,
) -> None:
    """Box plots of the final values, with brackets over Holm-significant pairs."""
    shown = [m for m in methods if (final["method"] == m).any()]
    data = [final.loc[final["method"] == m, metric].dropna().to_numpy() for m in shown]
    if not shown:
        ax.text(0.5, 0.5, "no complete runs", ha="center", va="center", transform=ax.transAxes)
        return
    box = ax.boxplot(
        data,
        patch_artist=True,
        widths=0.6,
        showfliers=False,  # points are drawn
        medianprops={"color": "black"},
    )
    for patch, m in zip(box["boxes"], shown, strict=True):
        patch.set_facecolor(colors[m])
        patch.set_alpha(0.75)
    for i, values in enumerate(data, start=1):
        jitter = np.random.default_rng(i).uniform(-0.12, 0.12, len(values))  # fixed, not global
        ax.scatter(i + jitter, values, s=8, color="black", alpha=0.5, zorder=3, linewidths=0)
    _set_method_ticks(ax, range(1, len(shown) + 1), [labels.get(m, m) for m in shown])
    ax.set_ylabel(AXIS_LABELS.get(metric, metric))
    ax.grid(axis="y", alpha=0.3)
    if pairs is None or pairs.empty:
        return
    sig = pairs[
        pairs["significant"] & pairs["method_a"].isin(shown) & pairs["method_b"].isin(shown)
    ]
    if sig.empty:
        return
    top = max(float(np.nanmax(v)) for v in data if len(v))
    bottom = min(float(np.nanmin(v)) for v in data if len(v))
    step = 0.09 * ((top - bottom) or 1.0)
    if len(sig) <= MAX_BRACKETS:
        _brackets(ax, sig, shown, top, step)
    else:
        _star_rows(ax, sig, shown, colors, top, step)


#: Up to this many significant pairs get brackets; beyond, brackets would stack too high, so
#: each box gets a row of stars coloured like the methods it differs from (the paper's style).
MAX_BRACKETS = 4


def _brackets(ax: plt.Axes, sig: pd.DataFrame, shown: list[str], top: float, step: float) -> None:
    index = {m: i for i, m in enumerate(shown, start=1)}
    spans = [(index[a], index[b]) for a, b in zip(sig["method_a"], sig["method_b"], strict=True)]
    levels = _levels(spans)
    for (lo, hi), level, p in zip(spans, levels, sig["p_holm"], strict=True):
        y = top + step * (level + 0.6)
        ax.plot([lo, lo, hi, hi], [y - step * 0.25, y, y, y - step * 0.25], color="0.2", lw=0.8)
        ax.text((lo + hi) / 2, y, _stars(p), ha="center", va="bottom", fontsize=8)
    ax.set_ylim(top=top + step * (max(levels) + 1.6))


def _star_rows(
    ax: plt.Axes,
    sig: pd.DataFrame,
    shown: list[str],
    colors: dict[str, str],
    top: float,
    step: float,
) -> None:
    pairs = set(zip(sig["method_a"], sig["method_b"], strict=True))
    n = len(shown)
    offsets = np.linspace(-0.3, 0.3, n) if n > 1 else np.zeros(1)
    y = top + step * 0.7
    for i, a in enumerate(shown, start=1):
        for j, b in enumerate(shown):
            if (a, b) in pairs or (b, a) in pairs:
                ax.scatter(
                    i + offsets[j],
                    y,
                    marker="*",
                    s=28,
                    color=colors[b],
                    zorder=4,
                    linewidths=0.3,
                    edgecolors="0.2",
                )
    ax.set_ylim(top=top + step * 1.5)


def plot_batch(
    ax: plt.Axes,
    results: pd.DataFrame,
    metric: str,
    methods: Sequence[str],
    colors: dict[str, str],
    labels: dict[str, str],
    table: pd.DataFrame | None = None,
) -> None:
    """Per method, a progressive box (filled) beside a batch box (hatched)."""
    prog, bat = final_rows(results), final_rows(results, variant="batch")
    shown = [m for m in methods if (bat["method"] == m).any()] if len(bat) else []
    marks = []
    for i, m in enumerate(shown):
        highest = -np.inf
        for offset, frame, hatch in ((-0.2, prog, ""), (0.2, bat, "///")):
            values = frame.loc[frame["method"] == m, metric].dropna().to_numpy()
            if not len(values):
                continue
            b = ax.boxplot(
                [values],
                positions=[i + offset],
                widths=0.34,
                patch_artist=True,
                showfliers=False,
                medianprops={"color": "black"},
            )
            ax.scatter(
                i + offset + np.random.default_rng(i).uniform(-0.07, 0.07, len(values)),
                values,
                s=6,
                color="black",
                alpha=0.5,
                zorder=3,
                linewidths=0,
            )
            highest = max(highest, float(values.max()))
            b["boxes"][0].set(facecolor=colors[m], alpha=0.75, hatch=hatch)
        if table is not None and not table.empty:
            row = table[(table["method"] == m) & (table["metric"] == metric)]
            if len(row) and bool(row["significant"].iloc[0]):
                marks.append((i, highest, _stars(float(row["p_holm"].iloc[0]))))
    lo, hi = ax.get_ylim()
    for i, y, text in marks:  # above the taller of the two boxes
        ax.text(i, y + 0.03 * (hi - lo), text, ha="center", va="bottom", fontsize=9)
    if marks:
        ax.set_ylim(top=max(hi, max(y for _, y, _ in marks) + 0.12 * (hi - lo)))
    _set_method_ticks(ax, range(len(shown)), [labels.get(m, m) for m in shown])
    ax.set_xlim(-0.6, len(shown) - 0.4)
    ax.set_ylabel(AXIS_LABELS.get(metric, metric))
    ax.grid(axis="y", alpha=0.3)


def headline_figure(
    results: pd.DataFrame,
    final: pd.DataFrame,
    stats,
    methods: Sequence[str],
    colors: dict[str, str],
    labels: dict[str, str],
    metric: str = "f_test",
) -> plt.Figure:
    """The figure for a paper: ``metric`` against stage (median, IQR) beside its final
    distribution with the Holm-significant pairs marked; one legend above both panels."""
    width = 4.4 + max(3.2, 0.7 * len(methods) + 1.5)
    fig, (left, right) = plt.subplots(
        1, 2, figsize=(width, 3.4), layout="constrained", width_ratios=[4.4, width - 4.4]
    )
    plot_progression(left, results, metric, methods, colors, labels)
    left.set_title("progression (median and IQR over repetitions)", fontsize=9)
    plot_final(right, final, metric, methods, colors, labels, stats.pairwise.get(metric))
    right.set_title("final stage (brackets: Holm p < 0.05)", fontsize=9)
    handles, names = left.get_legend_handles_labels()
    if handles:
        fig.legend(
            handles,
            names,
            loc="outside upper center",
            ncols=min(len(names), 6),
            frameon=False,
            fontsize=8,
        )
    return fig


def campaign_figures(
    campaign_dir: str | Path, results: pd.DataFrame, stats, methods: Sequence[str]
) -> list[Path]:
    """Write every campaign figure into ``campaign_dir/figures``; return the paths.

    Args:
        campaign_dir: The campaign directory.
        results: The tidy table.
        stats: ``CampaignStats`` (for the significance marks).
        methods: Method order (fixes colours).
    """
    out = Path(campaign_dir) / "figures"
    colors = method_colors(methods)
    labels = method_labels(campaign_dir)
    final = final_rows(results)
    paths: list[Path] = []
    # Figures show the pooled metrics; each test set's own are in the tables and the report.
    metrics = [m for m in stats.pairwise if AT not in m] or list(METRICS[:3])
    for metric in metrics:
        fig, ax = plt.subplots(figsize=(4.2, 3.2))
        plot_progression(ax, results, metric, methods, colors, labels)
        ax.legend(fontsize=7, frameon=False, loc="best")
        ax.set_title("Progression (median, IQR)", fontsize=9)
        paths += save(fig, out / f"progression_{metric}")
        fig, ax = plt.subplots(figsize=(max(3.2, 0.7 * len(methods) + 1.5), 3.2))
        plot_final(ax, final, metric, methods, colors, labels, stats.pairwise.get(metric))
        ax.set_title("Final distribution", fontsize=9)
        paths += save(fig, out / f"final_{metric}")
    paths += save(
        headline_figure(results, final, stats, methods, colors, labels), out / "headline_f_test"
    )
    if (results["variant"] == "batch").any():
        width = max(4.0, 0.9 * len(methods) + 1.5)
        fig, axes = plt.subplots(
            len(metrics), 1, figsize=(width, 2.4 * len(metrics)), sharex=True, layout="constrained"
        )
        for ax, metric in zip(axes, metrics, strict=True):
            plot_batch(ax, results, metric, methods, colors, labels, stats.batch)
        from matplotlib.patches import Patch

        handles = [
            Patch(facecolor="0.7", label="progressive"),
            Patch(facecolor="0.7", hatch="///", label="batch"),
        ]
        fig.legend(handles=handles, loc="outside upper center", ncols=2, frameon=False)
        paths += save(fig, out / "batch_vs_progressive")
    return paths
