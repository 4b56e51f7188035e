"""``campaign FILE --plan PILOT``: how many repetitions each comparison needs, and how long.

A finished (pilot) campaign gives, for every pair of methods and every test metric, an observed
median difference and the spread of each method's runs. :func:`repetitions_needed` draws
designs of ``n`` repetitions from each method's own final values and finds the smallest ``n``
that detects the observed difference with 80 % power (Mann-Whitney at ``0.05 / k``, ``k`` the
pairs of FILE; see ``currigen.experiments._effects``). The time is the pilot's measured run
times: per method the median wall time of its complete runs (``campaign_state.json``; the sum
of its stages' times when that has none), scaled by the episodes of FILE's design over the
pilot's, times ``n`` repetitions of both methods (and their batch runs when FILE has the batch
variant), divided by the workers. That assumes the runs of FILE run as fast as the pilot's did,
on this machine, with the same worker count.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from currigen._clock import clock
from currigen.experiments._campaign import Campaign
from currigen.experiments._effects import MAX_REPETITIONS, POWER, repetitions_needed
from currigen.experiments._tidy import final_rows, metric_columns, read_results, tidy_results

#: Below this many complete pilot runs per method, the plan says its numbers are unreliable.
MIN_PILOT_RUNS = 5


class PlanError(ValueError):
    """The pilot directory holds no finished runs to plan from."""


@dataclass(frozen=True)
class PairPlan:
    """The plan of one comparison.

    Attributes:
        metric: The metric column (``f_test``, ``f_test@test-wide``, ...).
        a: First method.
        b: Second method.
        pilot_runs: Complete pilot runs of the smaller of the two.
        diff: The pilot's ``median(a) - median(b)``.
        needed: Repetitions per method for 80 % power; None when even
            :data:`MAX_REPETITIONS` do not reach it.
        seconds: Wall time of ``needed`` repetitions of both methods here, or None.
    """

    metric: str
    a: str
    b: str
    pilot_runs: int
    diff: float
    needed: int | None
    seconds: float | None


def _work(stages: int, evaluations: int) -> float:
    return float(sum(evaluations * i for i in range(1, stages + 1)))


def _pilot_results(pilot: Path) -> pd.DataFrame:
    path = pilot / "results.csv"
    results = read_results(path) if path.exists() else tidy_results(pilot)
    if results.empty or final_rows(results).empty:
        raise PlanError(
            f"{pilot} holds no complete progressive run to plan from; give the directory of a "
            "finished campaign (its results.csv or runs/)"
        )
    return results


def run_seconds(pilot: Path, results: pd.DataFrame) -> dict[tuple[str, str], float]:
    """Median wall time of a complete run, per ``(method, variant)``."""
    state_path = pilot / "campaign_state.json"
    times: dict[tuple[str, str], list[float]] = {}
    if state_path.exists():
        runs = json.loads(state_path.read_text(encoding="utf-8")).get("runs", {})
        for r in runs.values():
            if r.get("status") == "complete" and r.get("wall_time_s"):
                times.setdefault((r["method"], r["variant"]), []).append(float(r["wall_time_s"]))
    # Runs the state does not time (e.g. skipped as already complete): their stages' sum.
    done = results[results["status"] == "complete"]
    sums: dict[tuple[str, str], list[float]] = {}
    for (method, variant, _), seconds in (
        done.groupby(["method", "variant", "rep"])["wall_time_s"].sum().items()
    ):
        sums.setdefault((str(method), str(variant)), []).append(float(seconds))
    merged = {**sums, **times}
    return {key: float(np.median(values)) for key, values in merged.items()}


def _scale(campaign: Campaign, pilot: Path) -> float:
    """Episodes of FILE's progressive run over the pilot's (1 when the pilot says nothing)."""
    path = pilot / "campaign.json"
    if not path.exists():
        return 1.0
    s = json.loads(path.read_text(encoding="utf-8")).get("campaign", {})
    pilot_work = _work(int(s.get("stages", 8)), int(s.get("evaluations", 10_000)))
    ours = _work(campaign.campaign.stages, campaign.campaign.evaluations)
    return ours / pilot_work if pilot_work else 1.0


def plan_campaign(campaign: Campaign, pilot: str | Path, *, workers: int = 1) -> list[PairPlan]:
    """Every pair of FILE's methods that the pilot ran, on every test metric.

    Raises:
        PlanError: the pilot has no complete progressive run.
    """
    pilot = Path(pilot)
    results = _pilot_results(pilot)
    final = final_rows(results)
    names = [m.name for m in campaign.methods if (final["method"] == m.name).any()]
    pairs = [(a, b) for i, a in enumerate(names) for b in names[i + 1 :]]
    n_tests = max(1, len(campaign.methods) * (len(campaign.methods) - 1) // 2)
    seconds = run_seconds(pilot, results)
    scale = _scale(campaign, pilot)
    batch = campaign.batch_budget() is not None
    plans = []
    for metric in (m for m in metric_columns(results) if m != "f_train"):
        values = {m: final.loc[final["method"] == m, metric].dropna().to_numpy() for m in names}
        for a, b in pairs:
            x, y = values[a], values[b]
            if min(len(x), len(y)) < 2:
                continue
            needed = repetitions_needed(x, y, n_tests=n_tests)
            per_rep = sum(
                seconds.get((m, v), math.nan)
                for m in (a, b)
                for v in (("progressive", "batch") if batch else ("progressive",))
            )
            time = None if needed is None else needed * per_rep * scale / workers
            diff = float(np.median(x) - np.median(y))
            plans.append(PairPlan(metric, a, b, min(len(x), len(y)), diff, needed, time))
    return plans


def format_plan(plans: list[PairPlan], *, workers: int, repetitions: int) -> str:
    """The plan as a text table, with its reading."""
    lines = [
        f"Repetitions per method to detect each observed difference with {POWER:.0%} power "
        f"(Mann-Whitney, Holm's first step), and the wall time here with {workers} worker(s):",
        "",
        f"{'metric':<28} {'a':<18} {'b':<18} {'pilot n':>7} {'a - b':>8} {'needed':>7} "
        f"{'time':>10}",
    ]
    for p in plans:
        needed = f">{MAX_REPETITIONS}" if p.needed is None else str(p.needed)
        time = "-" if p.seconds is None or math.isnan(p.seconds) else clock(p.seconds)
        lines.append(
            f"{p.metric:<28} {p.a:<18} {p.b:<18} {p.pilot_runs:>7} {p.diff:>+8.3f} "
            f"{needed:>7} {time:>10}"
        )
    reachable = [p for p in plans if p.needed is not None and p.needed > repetitions]
    thin = [p for p in plans if p.pilot_runs < MIN_PILOT_RUNS]
    if thin:
        lines += [
            "",
            f"Warning: {len(thin)} comparison(s) rest on fewer than {MIN_PILOT_RUNS} pilot runs "
            f"per method (as few as {min(p.pilot_runs for p in thin)}). Their observed "
            "difference and spread are too uncertain for the repetitions above to be trusted: "
            f"finish at least {MIN_PILOT_RUNS} repetitions of each method in the pilot, then "
            "plan again.",
        ]
    lines += [
        "",
        f"FILE has {repetitions} repetitions; {len(reachable)} comparison(s) need more. "
        f"'>{MAX_REPETITIONS}': the observed difference is too small to detect at any size "
        "worth running (it may be none); an equivalence test may settle such a pair instead.",
    ]
    return "\n".join(lines)
