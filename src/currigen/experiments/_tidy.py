"""Tidy results: one row per method x variant x repetition x stage, read from run directories.

Columns: ``method, variant, rep, seed, stage, n_cases, f_train, f_test, archive_best_test,
f_val_test`` (s_v, the archive member chosen on the selection bag, on the test cases; NaN for
runs that chose none);
with several test sets, ``f_test@<set>``, ``archive_best_test@<set>`` and ``f_val_test@<set>``
for each set (the plain columns are then pooled over all sets' cases); for every held-out case
``test_<case>_quality`` and ``test_<case>_solved`` (the metrics
contract) and one ``test_<case>_<extra>`` per extra the domain records (navigation:
``final_distance``, ``mean_distance``, ``min_distance``, ``collisions``); then ``profile``
(the domain's semantics profile the run names, ``""`` when it names none), ``evaluations,
wall_time_s, input_tokens, output_tokens, cost_usd, batch_budget`` (batch rows only) and
``status`` (of the run: ``complete``, ``running`` or ``failed``).

Run directories of format 1 are read through the typed records, which upgrade them.
:func:`read_results` reads a ``results.csv`` or ``.parquet`` of either format (format 1 had only
``test_<case>_final_distance`` and ``test_<case>_reached``) into the current columns.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pandas as pd
from pydantic import ValidationError

from currigen._atomic import atomic_write_bytes, atomic_write_text
from currigen.curriculum import RunDirectory, StageRecord

METRICS = ("f_train", "f_test", "archive_best_test", "f_val_test")
#: The metrics each of several test sets has on its own.
SET_METRICS = ("f_test", "archive_best_test", "f_val_test")
#: Between a metric and a test set's label in a column name: ``f_test@test-wide``.
AT = "@"


def per_set(metric: str, label: str) -> str:
    """The column of ``metric`` on the test set ``label``."""
    return f"{metric}{AT}{label}"


def split_metric(column: str) -> tuple[str, str | None]:
    """``("f_test", "test-wide")`` for ``f_test@test-wide``; ``(column, None)`` when pooled."""
    metric, at, label = column.partition(AT)
    return (metric, label) if at else (column, None)


_LEADING = ["method", "variant", "rep", "seed", "stage", "n_cases", *METRICS]
_TRAILING = [
    "profile",
    "evaluations",
    "wall_time_s",
    "input_tokens",
    "output_tokens",
    "cost_usd",
    "batch_budget",
    "status",
]
_RUN_DIR = re.compile(r"^rep_(\d+)(_batch)?$")


def _stage_row(stage: StageRecord, base: dict) -> dict:
    metrics = stage.metrics
    row = {
        **base,
        "stage": stage.stage,
        "n_cases": len(metrics.train) or None,
        **{m: np.nan if getattr(metrics, m) is None else getattr(metrics, m) for m in METRICS},
        "evaluations": stage.evaluations,
        "wall_time_s": stage.wall_time_s,
        "input_tokens": stage.usage.input_tokens,
        "output_tokens": stage.usage.output_tokens,
        "cost_usd": stage.usage.cost_usd,
    }
    for part in metrics.test_sets or ():
        for m in SET_METRICS:
            value = getattr(part, m)
            row[per_set(m, part.name)] = np.nan if value is None else value
    for t in metrics.test:
        row[f"test_{t.name}_quality"] = t.quality
        row[f"test_{t.name}_solved"] = t.solved
        for key, value in t.extras.items():
            row[f"test_{t.name}_{key}"] = value
    return row


def read_run(run_dir: str | Path, *, method: str, rep: int, variant: str) -> list[dict]:
    """The rows of one run directory (empty when it has no summary yet)."""
    try:
        summary = RunDirectory(Path(run_dir)).read_summary()
    except ValidationError as error:
        raise ValueError(
            f"{Path(run_dir) / 'summary.json'} is not a run summary currigen can read: {error}"
        ) from None
    if summary is None:
        return []
    base = {
        "method": method,
        "variant": variant,
        "rep": rep,
        "seed": summary.config.get("seed"),
        "batch_budget": summary.config.get("batch_evaluations") if variant == "batch" else None,
        "status": summary.status,
        "profile": str((summary.config.get("optimizer") or {}).get("profile") or ""),
    }
    return [_stage_row(stage, base) for stage in summary.stages]


def tidy_results(campaign_dir: str | Path) -> pd.DataFrame:
    """Collect every run under ``campaign_dir/runs/<method>/rep_<k>[_batch]`` into one table.

    Rows are sorted by method (campaign order when ``campaign.json`` exists), variant, rep, stage.
    """
    root = Path(campaign_dir)
    rows: list[dict] = []
    for method_dir in sorted((root / "runs").glob("*")):
        for run_dir in sorted(method_dir.glob("rep_*")):
            match = _RUN_DIR.match(run_dir.name)
            if match is None or not run_dir.is_dir():
                continue
            variant = "batch" if match.group(2) else "progressive"
            rows += read_run(
                run_dir, method=method_dir.name, rep=int(match.group(1)), variant=variant
            )
    frame = pd.DataFrame(rows)
    if frame.empty:
        return pd.DataFrame(columns=_LEADING + _TRAILING)
    tests = sorted(c for c in frame.columns if c.startswith("test_"))
    sets = [c for c in frame.columns if AT in c]  # in the order the runs name their sets
    for col in _LEADING + _TRAILING:
        if col not in frame:
            frame[col] = None
    frame = frame[_LEADING + sets + tests + _TRAILING]
    order = method_order(root) or sorted(frame["method"].unique())
    frame["method"] = pd.Categorical(frame["method"], categories=order, ordered=True)
    frame["variant"] = pd.Categorical(frame["variant"], categories=["progressive", "batch"])
    frame = frame.sort_values(["method", "variant", "rep", "stage"], ignore_index=True)
    frame["method"] = frame["method"].astype(str)
    frame["variant"] = frame["variant"].astype(str)
    for col in ("input_tokens", "output_tokens", "n_cases", "batch_budget", "evaluations"):
        frame[col] = pd.array(frame[col], dtype="Int64")
    return _typed(frame, tests)


def _typed(frame: pd.DataFrame, tests: list[str]) -> pd.DataFrame:
    for col in tests:
        values = frame[col].dropna()
        if len(values) and values.map(lambda v: isinstance(v, (bool, np.bool_))).all():
            frame[col] = pd.array(frame[col], dtype="boolean")
        elif col.endswith("_quality") or pd.api.types.is_numeric_dtype(values):
            frame[col] = pd.to_numeric(frame[col], errors="coerce").astype(float)
    for col in ("cost_usd", "wall_time_s", *METRICS, *(c for c in frame.columns if AT in c)):
        frame[col] = pd.to_numeric(frame[col], errors="coerce").astype(float)
    return frame


def read_results(path: str | Path) -> pd.DataFrame:
    """A ``results.csv`` or ``results.parquet`` in the current columns (see the module doc).

    Tables of format 1 gain ``test_<case>_quality`` and ``test_<case>_solved`` from their
    ``test_<case>_final_distance`` and ``test_<case>_reached`` columns, which stay as extras.
    Tables written before s_v existed gain an empty ``f_val_test``.
    """
    path = Path(path)
    frame = pd.read_parquet(path) if path.suffix == ".parquet" else pd.read_csv(path)
    if "f_val_test" not in frame:
        frame["f_val_test"] = np.nan
    for col in [c for c in frame.columns if c.startswith("test_")]:
        for old, new in (("_final_distance", "_quality"), ("_reached", "_solved")):
            stem = col[: -len(old)]
            if col.endswith(old) and f"{stem}{new}" not in frame:
                frame[f"{stem}{new}"] = frame[col]
    leading = [c for c in _LEADING if c in frame]
    sets = [c for c in frame.columns if AT in c]
    trailing = [c for c in _TRAILING if c in frame]
    tests = sorted(c for c in frame.columns if c.startswith("test_"))
    return _typed(frame[leading + sets + tests + trailing].copy(), tests)


def method_order(campaign_dir: str | Path) -> list[str]:
    """Method names in campaign order, from ``campaign.json`` (empty if absent)."""
    path = Path(campaign_dir) / "campaign.json"
    if not path.exists():
        return []
    return [m["name"] for m in json.loads(path.read_text(encoding="utf-8"))["methods"]]


def method_labels(campaign_dir: str | Path) -> dict[str, str]:
    """Display label of each method, from ``campaign.json`` (name when no label)."""
    path = Path(campaign_dir) / "campaign.json"
    if not path.exists():
        return {}
    methods = json.loads(path.read_text(encoding="utf-8"))["methods"]
    return {m["name"]: m.get("label") or m["name"] for m in methods}


def final_rows(results: pd.DataFrame, *, variant: str = "progressive") -> pd.DataFrame:
    """The last stage of every *complete* run of ``variant`` (the input of the statistics)."""
    done = results[(results["variant"] == variant) & (results["status"] == "complete")]
    if done.empty:
        return done
    last = done.groupby(["method", "rep"], sort=False)["stage"].transform("max")
    return done[done["stage"] == last].reset_index(drop=True)


def metric_columns(results: pd.DataFrame) -> list[str]:
    """The metrics a campaign compares: those every run has, ``f_val_test`` when some run
    chose an s_v (runs of older versions did not), then each test set's own, set by set."""

    def present(column: str) -> bool:
        return column in results and bool(results[column].notna().any())

    pooled = [m for m in METRICS if m != "f_val_test" or present(m)]
    labels = list(dict.fromkeys(split_metric(c)[1] for c in results.columns if AT in c))
    return pooled + [per_set(m, x) for x in labels for m in SET_METRICS if present(per_set(m, x))]


def write_results(campaign_dir: str | Path, results: pd.DataFrame | None = None) -> pd.DataFrame:
    """Write ``results.csv`` and ``results.parquet`` into ``campaign_dir``; return the table."""
    root = Path(campaign_dir)
    results = tidy_results(root) if results is None else results
    atomic_write_text(root / "results.csv", results.to_csv(index=False))
    atomic_write_bytes(root / "results.parquet", results.to_parquet(index=False))
    return results
