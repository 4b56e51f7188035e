"""Every comparison of a campaign in one long table, and the short table of its verdicts.

``DIR/comparisons.csv`` (beside ``results.csv``) holds one row per metric and pair of methods
(``kind = pairwise``) and per metric and method for progressive against batch
(``kind = batch``, ``method_a`` the progressive and ``method_b`` the batch variant): the
medians, the Mann-Whitney and Holm columns, A12, the median difference with its intervals, the
verdict and the metric's detectable difference (see ``currigen.experiments._effects``).
``stats/verdicts.md|csv|tex`` shows the same rows in a form one reads.
"""

from __future__ import annotations

import math

import pandas as pd

_LEADING = ["metric", "kind", "method_a", "method_b"]
_BATCH_NAMES = {
    "method": "method_a",
    "n_progressive": "n_a",
    "n_batch": "n_b",
    "median_progressive": "median_a",
    "median_batch": "median_b",
}


def comparisons_table(pairwise: dict[str, pd.DataFrame], batch: pd.DataFrame) -> pd.DataFrame:
    """The long table of every comparison (module docstring)."""
    frames = [
        table.assign(metric=metric, kind="pairwise")
        for metric, table in pairwise.items()
        if not table.empty
    ]
    if not batch.empty:
        renamed = batch.rename(columns=_BATCH_NAMES)
        frames.append(renamed.assign(kind="batch", method_b=renamed["method_a"] + " (batch)"))
    if not frames:
        return pd.DataFrame(columns=_LEADING)
    frame = pd.concat(frames, ignore_index=True)
    return frame[_LEADING + [c for c in frame.columns if c not in _LEADING]]


def _number(value: float) -> str:
    return "n/a" if value is None or math.isnan(value) else f"{value:+.3f}"


def _word(row) -> str:
    if row.verdict == "equivalent":
        return f"equivalent within ±{row.margin:g}"
    return str(row.verdict)


def verdict_table(comparisons: pd.DataFrame) -> pd.DataFrame:
    """One readable row per comparison: the difference, its interval and the verdict."""
    rows = [
        {
            "metric": r.metric,
            "a": r.method_a,
            "b": r.method_b,
            "median a": r.median_a,
            "median b": r.median_b,
            "a - b": _number(r.diff),
            "95 % interval": f"[{_number(r.ci_low)}, {_number(r.ci_high)}]",
            "p_holm": r.p_holm,
            "A12": r.A12,
            "verdict": _word(r),
            "detectable": r.detectable,
        }
        for r in comparisons.itertuples()
    ]
    return pd.DataFrame(rows)
