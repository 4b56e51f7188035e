"""Statistics of the final stage: Mann-Whitney U, Vargha-Delaney A12, Holm's correction, and
the median difference with its intervals, verdict and detectable difference (``_effects``).

Every metric is a cost (lower is better). ``A12(a, b)`` is the probability that a value of ``a``
is *larger* than one of ``b`` (ties count half), so ``A12 < 0.5`` means ``a`` tends to be better.
Degenerate comparisons (fewer than two values in a group, or every value tied) give NaN with a
note instead of an exception, so a half-finished campaign still gets its tables.

A group may be a ``pandas.Series`` indexed by the runs' seeds: two groups that hold the same
seeds are then compared *paired* (their runs matched by seed) in the bootstrap intervals.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Mapping, Sequence

import numpy as np
import pandas as pd
from scipy.stats import mannwhitneyu

from currigen.experiments._effects import (
    DEFAULT_MARGIN,
    detectable_difference,
    shift_intervals,
    verdict,
)

ALPHA = 0.05
# Vargha & Delaney (2000) thresholds on |A12 - 0.5|, as 0.56 / 0.64 / 0.71 on A12.
_MAGNITUDE = ((0.06, "negligible"), (0.14, "small"), (0.21, "medium"))


def vargha_delaney_a12(a: Sequence[float], b: Sequence[float]) -> float:
    """P(X > Y) + 0.5 P(X = Y) for X drawn from ``a`` and Y from ``b``.

    Args:
        a: ``(m,)`` values of the first group.
        b: ``(n,)`` values of the second group.

    Returns:
        A12 in [0, 1], or NaN when a group is empty.
    """
    x = np.asarray(a, dtype=float)[:, None]
    y = np.asarray(b, dtype=float)[None, :]
    if x.size == 0 or y.size == 0:
        return math.nan
    return float(((x > y).sum() + 0.5 * (x == y).sum()) / (x.size * y.size))


def a12_magnitude(a12: float) -> str:
    """``negligible``, ``small``, ``medium`` or ``large`` (``n/a`` for NaN)."""
    if math.isnan(a12):
        return "n/a"
    d = abs(a12 - 0.5)
    return next((name for limit, name in _MAGNITUDE if d < limit), "large")


def holm(p_values: Sequence[float]) -> np.ndarray:
    """Holm-Bonferroni adjusted p-values, in the input order.

    NaN entries stay NaN and do not count towards the number of tests.

    Args:
        p_values: ``(m,)`` raw p-values.

    Returns:
        ``(m,)`` adjusted p-values, each ``min(1, max_{j<=i} (k - j + 1) p_(j))`` over the
        ``k`` finite values sorted ascending.
    """
    p = np.asarray(p_values, dtype=float)
    out = np.full(p.shape, np.nan)
    finite = np.flatnonzero(~np.isnan(p))
    order = finite[np.argsort(p[finite], kind="stable")]
    k = len(order)
    running = 0.0
    for rank, idx in enumerate(order):
        running = max(running, min(1.0, (k - rank) * p[idx]))
        out[idx] = running
    return out


def compare(a: Sequence[float], b: Sequence[float]) -> dict:
    """Two-sided Mann-Whitney U and A12 of two groups, NaN with a note when undefined."""
    x, y = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    row = {
        "n_a": len(x),
        "n_b": len(y),
        "median_a": float(np.median(x)) if len(x) else math.nan,
        "median_b": float(np.median(y)) if len(y) else math.nan,
        "U": math.nan,
        "p": math.nan,
        "A12": vargha_delaney_a12(x, y),
        "note": "",
    }
    if len(x) < 2 or len(y) < 2:
        row["note"] = "fewer than 2 values in a group; no test"
    elif np.unique(np.concatenate([x, y])).size == 1:
        row["note"] = "all values tied; no test"
    else:
        res = mannwhitneyu(x, y, alternative="two-sided")
        row["U"], row["p"] = float(res.statistic), float(res.pvalue)
    row["magnitude"] = a12_magnitude(row["A12"])
    return row


def _paired(a: Sequence[float], b: Sequence[float]) -> tuple[np.ndarray, np.ndarray, bool]:
    """The two groups as arrays, aligned by seed when both are Series of the same seeds."""
    if isinstance(a, pd.Series) and isinstance(b, pd.Series):
        same = a.index.is_unique and b.index.is_unique and set(a.index) == set(b.index)
        if same and len(a) >= 2:
            b = b.loc[a.index]
            return a.to_numpy(dtype=float), b.to_numpy(dtype=float), True
    return np.asarray(a, dtype=float), np.asarray(b, dtype=float), False


def _effect(a: Sequence[float], b: Sequence[float], p_holm: float, margin: float, alpha: float):
    """The effect-size columns of one comparison (see ``_effects``)."""
    x, y, paired = _paired(a, b)
    ci95, ci90, note = shift_intervals(x, y, paired=paired)
    word, why = verdict(p_holm=p_holm, ci95=ci95, ci90=ci90, margin=margin, alpha=alpha)
    diff = float(np.median(x) - np.median(y)) if len(x) and len(y) else math.nan
    return {
        "paired": paired,
        "diff": diff,
        "ci_low": ci95[0],
        "ci_high": ci95[1],
        "ci90_low": ci90[0],
        "ci90_high": ci90[1],
        "margin": margin,
        "verdict": word,
        "verdict_note": "; ".join(t for t in (note, why) if t),
    }


def _finish(
    rows: list[dict],
    pairs: list[tuple[Sequence[float], Sequence[float]]],
    *,
    alpha: float,
    margin: float,
    detectable: float,
) -> pd.DataFrame:
    frame = pd.DataFrame(rows)
    if frame.empty:
        return frame
    frame["p_holm"] = holm(frame["p"].to_numpy())
    frame["significant"] = frame["p_holm"] < alpha  # NaN compares False: not significant
    effects = [
        _effect(a, b, p, margin, alpha) for (a, b), p in zip(pairs, frame["p_holm"], strict=True)
    ]
    for column, values in pd.DataFrame(effects).items():
        frame[column] = values.to_numpy()
    frame["detectable"] = detectable
    return frame


def pairwise(
    groups: Mapping[str, Sequence[float]],
    *,
    alpha: float = ALPHA,
    margin: float = DEFAULT_MARGIN,
) -> pd.DataFrame:
    """Every pair of methods, in the given order, Holm-corrected over all pairs.

    Args:
        groups: Final values of one metric for each method (Series indexed by seed, for
            paired intervals, or plain sequences).
        alpha: Significance level of the corrected p-values.
        margin: Equivalence margin of the verdicts.

    Returns:
        One row per pair: ``method_a, method_b, n_a, n_b, median_a, median_b, U, p, A12,
        magnitude, note, p_holm, significant, paired, diff, ci_low, ci_high, ci90_low,
        ci90_high, margin, verdict, verdict_note, detectable``.
    """
    combos = list(itertools.combinations(groups, 2))
    rows = [{"method_a": a, "method_b": b, **compare(groups[a], groups[b])} for a, b in combos]
    detectable = detectable_difference(groups, n_tests=len(combos), alpha=alpha)
    pairs = [(groups[a], groups[b]) for a, b in combos]
    return _finish(rows, pairs, alpha=alpha, margin=margin, detectable=detectable)


def significance_matrix(pairs: pd.DataFrame, methods: Sequence[str]) -> pd.DataFrame:
    """Square table: cell (a, b) is ``p_holm`` and ``A12(a, b)``, starred when significant."""
    cells = pd.DataFrame(
        "", index=pd.Index(list(methods), name="method"), columns=list(methods), dtype=object
    )
    for m in methods:
        cells.loc[m, m] = "-"
    for r in pairs.itertuples():
        for a, b, a12 in ((r.method_a, r.method_b, r.A12), (r.method_b, r.method_a, 1 - r.A12)):
            if math.isnan(r.p_holm):
                cells.loc[a, b] = f"n/a (A12 {a12:.2f})" if not math.isnan(a12) else "n/a"
            else:
                star = "*" if r.significant else ""
                cells.loc[a, b] = f"{r.p_holm:.3f}{star} (A12 {a12:.2f})"
    return cells


def batch_vs_progressive(
    progressive: Mapping[str, Sequence[float]],
    batch: Mapping[str, Sequence[float]],
    *,
    alpha: float = ALPHA,
    margin: float = DEFAULT_MARGIN,
) -> pd.DataFrame:
    """Per method, progressive against batch; Holm over the methods. ``A12(progressive, batch)``
    and ``diff = median(progressive) - median(batch)`` (a batch run has its progressive run's
    seed, so the two are paired)."""
    methods = list(progressive)
    rows = [{"method": m, **compare(progressive[m], batch.get(m, []))} for m in methods]
    both = {f"{m}/progressive": progressive[m] for m in methods}
    both |= {f"{m}/batch": batch[m] for m in methods if m in batch}
    detectable = detectable_difference(both, n_tests=len(methods), alpha=alpha)
    pairs = [(progressive[m], batch.get(m, [])) for m in methods]
    frame = _finish(rows, pairs, alpha=alpha, margin=margin, detectable=detectable)
    return frame.rename(
        columns={
            "n_a": "n_progressive",
            "n_b": "n_batch",
            "median_a": "median_progressive",
            "median_b": "median_batch",
        }
    )


def describe(values: Sequence[float]) -> dict:
    """``n, median, q1, q3`` of a group (NaN when empty)."""
    x = np.asarray(values, dtype=float)
    if not len(x):
        return {"n": 0, "median": math.nan, "q1": math.nan, "q3": math.nan}
    q1, med, q3 = np.percentile(x, [25, 50, 75])
    return {"n": len(x), "median": float(med), "q1": float(q1), "q3": float(q3)}
