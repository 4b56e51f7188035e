"""Tidy results: one row per method x variant x repetition x stage, read from run directories.

Columns: ``method, variant, rep, seed, stage, n_cases, f_train, f_test, archive_best_test``,
``test_<arena>_final_distance`` and ``test_<arena>_reached`` for every test arena,
``evaluations, wall_time_s, input_tokens, output_tokens, cost_usd, batch_budget`` (batch rows
only) and ``status`` (of the run: ``complete``, ``running`` or ``failed``).
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pandas as pd

METRICS = ("f_train", "f_test", "archive_best_test")
_LEADING = ["method", "variant", "rep", "seed", "stage", "n_cases", *METRICS]
_TRAILING = [
    "evaluations",
    "wall_time_s",
    "input_tokens",
    "output_tokens",
    "cost_usd",
    "batch_budget",
    "status",
]
_RUN_DIR = re.compile(r"^rep_(\d+)(_batch)?$")


def _stage_row(stage: dict, base: dict) -> dict:
    metrics = stage.get("metrics", {})
    usage = stage.get("usage") or {}
    row = {
        **base,
        "stage": stage["stage"],
        "n_cases": len(metrics.get("train", [])) or None,
        **{m: metrics.get(m, np.nan) for m in METRICS},
        "evaluations": stage.get("evaluations"),
        "wall_time_s": stage.get("wall_time_s"),
        "input_tokens": usage.get("input_tokens"),
        "output_tokens": usage.get("output_tokens"),
        "cost_usd": usage.get("cost_usd"),
    }
    for t in metrics.get("test", []):
        row[f"test_{t['name']}_final_distance"] = t.get("final_distance")
        row[f"test_{t['name']}_reached"] = t.get("reached")
    return row


def read_run(run_dir: str | Path, *, method: str, rep: int, variant: str) -> list[dict]:
    """The rows of one run directory (empty when it has no summary yet)."""
    path = Path(run_dir) / "summary.json"
    if not path.exists():
        return []
    summary = json.loads(path.read_text(encoding="utf-8"))
    config = summary.get("config") or {}
    base = {
        "method": method,
        "variant": variant,
        "rep": rep,
        "seed": config.get("seed"),
        "batch_budget": config.get("batch_evaluations") if variant == "batch" else None,
        "status": summary.get("status", "running"),
    }
    return [_stage_row(stage, base) for stage in summary.get("stages", [])]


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
    for col in _LEADING + _TRAILING:
        if col not in frame:
            frame[col] = None
    frame = frame[_LEADING + tests + _TRAILING]
    order = method_order(root) or sorted(frame["method"].unique())
    frame["method"] = pd.Categorical(frame["method"], categories=order, ordered=True)
    frame["variant"] = pd.Categorical(frame["variant"], categories=["progressive", "batch"])
    frame = frame.sort_values(["method", "variant", "rep", "stage"], ignore_index=True)
    frame["method"] = frame["method"].astype(str)
    frame["variant"] = frame["variant"].astype(str)
    for col in ("input_tokens", "output_tokens", "n_cases", "batch_budget", "evaluations"):
        frame[col] = pd.array(frame[col], dtype="Int64")
    for col in [c for c in tests if c.endswith("_reached")]:
        frame[col] = pd.array(frame[col], dtype="boolean")
    for col in ("cost_usd", "wall_time_s", *METRICS, *[c for c in tests if "distance" in c]):
        frame[col] = pd.to_numeric(frame[col], errors="coerce").astype(float)
    return frame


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


def write_results(campaign_dir: str | Path, results: pd.DataFrame | None = None) -> pd.DataFrame:
    """Write ``results.csv`` and ``results.parquet`` into ``campaign_dir``; return the table."""
    root = Path(campaign_dir)
    results = tidy_results(root) if results is None else results
    results.to_csv(root / "results.csv", index=False)
    results.to_parquet(root / "results.parquet", index=False)
    return results
