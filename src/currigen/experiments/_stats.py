"""Statistics of the final stage: Mann-Whitney U, Vargha-Delaney A12 and Holm's correction.

Every metric is a cost (lower is better). ``A12(a, b)`` is the probability that a value of ``a``
is *larger* than one of ``b`` (ties count half), so ``A12 < 0.5`` means ``a`` tends to be better.
Degenerate comparisons (fewer than two values in a group, or every value tied) give NaN with a
note instead of an exception, so a half-finished campaign still gets its tables.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Mapping, Sequence

import numpy as np
import pandas as pd
from scipy.stats import mannwhitneyu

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


def _finish(rows: list[dict], alpha: float) -> pd.DataFrame:
    frame = pd.DataFrame(rows)
    if frame.empty:
        return frame
    frame["p_holm"] = holm(frame["p"].to_numpy())
    frame["significant"] = frame["p_holm"] < alpha  # NaN compares False: not significant
    return frame


def pairwise(groups: Mapping[str, Sequence[float]], *, alpha: float = ALPHA) -> pd.DataFrame:
    """Every pair of methods, in the given order, Holm-corrected over all pairs.

    Args:
        groups: Final values of one metric for each method.
        alpha: Significance level of the corrected p-values.

    Returns:
        One row per pair: ``method_a, method_b, n_a, n_b, median_a, median_b, U, p, A12,
        magnitude, note, p_holm, significant``.
    """
    rows = [
        {"method_a": a, "method_b": b, **compare(groups[a], groups[b])}
        for a, b in itertools.combinations(groups, 2)
    ]
    return _finish(rows, alpha)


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
) -> pd.DataFrame:
    """Per method, progressive against batch; Holm over the methods. ``A12(progressive, batch)``."""
    rows = [{"method": m, **compare(progressive[m], batch.get(m, []))} for m in progressive]
    frame = _finish(rows, alpha)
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
