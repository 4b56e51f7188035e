"""Every comparison of a campaign in one long table, and the short table of its verdicts.

``DIR/comparisons.csv`` (beside ``results.csv``) holds one row per metric and pair of methods
(``kind = pairwise``) and per metric and method for progressive against batch
(``kind = batch``, ``method_a`` the progressive and ``method_b`` the batch variant): the
medians, the Mann-Whitney and Holm columns, A12, the median difference with its intervals, the
verdict and the metric's detectable difference (see ``currigen.experiments._effects``).
``stats/verdicts.md|csv|tex`` shows the same rows in a form one reads.

With several test sets, each test metric is compared on every set (``metric`` is then
``f_test@<set>``; ``measure`` and ``test_set`` split it) and pooled (``test_set = pooled``).
``stats/verdicts_by_set.*`` lays the verdicts of each measure and pair side by side, set by
set, and *flags* a pair whose verdict flips between sets: two sets give different decisive
verdicts (better, worse or equivalent; an inconclusive set is only weaker evidence, not a
flip).
"""

from __future__ import annotations

import math

import pandas as pd

from currigen.experiments._tidy import split_metric

_LEADING = ["metric", "measure", "test_set", "kind", "method_a", "method_b"]
POOLED = "pooled"
DECISIVE = ("better", "worse", "equivalent")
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
    several = any(split_metric(m)[1] for m in frame["metric"])
    parts = [split_metric(m) for m in frame["metric"]]
    frame["measure"] = [measure for measure, _ in parts]
    frame["test_set"] = [
        label or (POOLED if several and measure != "f_train" else "") for measure, label in parts
    ]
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
            "measure": r.measure,
            "test set": r.test_set,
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
    table = pd.DataFrame(rows)
    if len(table) and (table["test set"] == "").all():
        table = table.drop(columns="test set")  # one test set: nothing to tell apart
    return table


def flips(verdicts: list[str]) -> bool:
    """Whether the decisive verdicts among ``verdicts`` (one per test set) disagree."""
    return len({v for v in verdicts if v in DECISIVE}) > 1


def by_set_table(comparisons: pd.DataFrame) -> pd.DataFrame:
    """Per measure and pair, the verdict on each test set and pooled, and whether it flips.

    Empty unless the campaign has several test sets.
    """
    rows = comparisons[comparisons["test_set"] != ""] if len(comparisons) else comparisons
    if rows.empty or set(rows["test_set"]) == {""}:
        return pd.DataFrame()
    labels = list(dict.fromkeys(x for x in rows["test_set"] if x != POOLED))
    table = []
    for (measure, kind, a, b), group in rows.groupby(
        ["measure", "kind", "method_a", "method_b"], sort=False
    ):
        by = {r.test_set: r for r in group.itertuples()}
        cells = {x: f"{_word(by[x])} ({_number(by[x].diff)})" if x in by else "" for x in labels}
        pooled = by.get(POOLED)
        table.append(
            {
                "measure": measure,
                "kind": kind,
                "a": a,
                "b": b,
                **cells,
                POOLED: "" if pooled is None else f"{_word(pooled)} ({_number(pooled.diff)})",
                "flips": flips([str(by[x].verdict) for x in labels if x in by]),
            }
        )
    return pd.DataFrame(table)
