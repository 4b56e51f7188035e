"""Helpers of the experiments tests: small synthetic campaigns (no optimizer needed)."""

from __future__ import annotations

from pathlib import Path

from currigen.experiments import Campaign, parse_campaign, run_campaign

#: The test-only backend of made-up runs (tests/synthetic_backend.py).
SYNTHETIC = "synthetic_backend"


def make_campaign(
    *,
    methods=("expert", "random"),
    reps=3,
    stages=3,
    evaluations=100,
    batch="equal-episodes",
    overrides: dict | None = None,
    name="synthetic",
) -> Campaign:
    """A campaign of N offline methods x R reps x S stages (overrides: method -> fields)."""
    overrides = overrides or {}
    data = {
        "campaign": {
            "name": name,
            "repetitions": reps,
            "seed": 7,
            "stages": stages,
            "evaluations": evaluations,
        },
        "methods": [
            {"name": m, "teacher": m.split("_")[0], "overrides": overrides.get(m, {})}
            for m in methods
        ],
    }
    if batch is not None:
        data["batch"] = {"evaluations": batch}
    return parse_campaign(data, source="test.toml")


def run_synthetic(campaign: Campaign, out: Path, **kwargs):
    """Run with the synthetic backend, serially unless told otherwise, without a bar."""
    kwargs.setdefault("executor", "serial")
    kwargs.setdefault("progress", False)
    return run_campaign(campaign, out, backend=SYNTHETIC, **kwargs)
