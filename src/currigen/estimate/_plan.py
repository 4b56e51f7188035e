"""Estimates of runs and campaigns: requests, tokens, cost, episodes and wall time."""

from __future__ import annotations

import logging
from collections.abc import Mapping
from dataclasses import asdict, dataclass, replace
from typing import Any

from currigen.curriculum import RunConfig
from currigen.estimate._calibrate import Calibration
from currigen.estimate._conversation import predict_requests
from currigen.estimate._tokens import CHARS_PER_TOKEN

__all__ = [
    "ASSUMED_LATENCY_S",
    "Estimate",
    "estimate_for_summary",
    "estimate_run",
    "estimate_vs_actual",
    "run_episodes",
]

logger = logging.getLogger("currigen.estimate")

ASSUMED_LATENCY_S = 30.0
"""Assumed seconds per LLM answer in the wall-time estimate (a long answer with thinking)."""


@dataclass(frozen=True)
class Estimate:
    """What one method (or one run) is expected to cost.

    Attributes:
        name: Method name (``run`` for a single run).
        runs: Runs it covers.
        requests: LLM requests, all runs.
        input_tokens: Estimated input tokens (text + images), all runs.
        image_tokens: The images' share of ``input_tokens``.
        output_tokens: Estimated output tokens (thinking at its full budget), all runs.
        cost_usd: From the price table; None when the model has no known price.
        model: ``provider/model`` or None for offline teachers.
        episodes: Optimizer episodes (training), all runs.
        optimizer_s: Optimizer seconds from the calibration (None without one).
        wall_s: ``optimizer_s`` plus ``requests * ASSUMED_LATENCY_S``.
    """

    name: str
    runs: int
    requests: int
    input_tokens: int
    image_tokens: int
    output_tokens: int
    cost_usd: float | None
    model: str | None
    episodes: int
    optimizer_s: float | None
    wall_s: float | None

    def times(self, runs: int, name: str | None = None) -> Estimate:
        """The same estimate for ``runs`` repetitions."""

        def scale(x):
            return None if x is None else x * runs

        return replace(
            self,
            name=name or self.name,
            runs=self.runs * runs,
            requests=self.requests * runs,
            input_tokens=self.input_tokens * runs,
            image_tokens=self.image_tokens * runs,
            output_tokens=self.output_tokens * runs,
            cost_usd=scale(self.cost_usd),
            episodes=self.episodes * runs,
            optimizer_s=scale(self.optimizer_s),
            wall_s=scale(self.wall_s),
        )

    def to_json(self) -> dict[str, Any]:
        """The record kept in ``summary.json`` (with the rules it used)."""
        return {**asdict(self), "assumptions": ASSUMPTIONS}


ASSUMPTIONS = (
    f"text at {CHARS_PER_TOKEN:g} characters per token; images by the provider's published "
    "rule; answers accepted without repair; thinking counted at its full budget; no prompt "
    f"caching; {ASSUMED_LATENCY_S:g} s per LLM answer"
)


def run_episodes(config: RunConfig) -> int:
    """Training episodes of one run: each evaluation runs one episode per case in the bag."""
    if config.administration == "batch":
        return int(config.stage_budget()) * config.stages
    return sum(config.evaluations * k for k in range(1, config.stages + 1))


def _llm(config: RunConfig):
    from currigen.llm import ProviderSettings
    from currigen.teachers import teacher_options, teacher_uses_llm

    if not teacher_uses_llm(config.teacher):
        return None
    provider = getattr(teacher_options(config.teacher, config.teacher_options), "provider", None)
    return None if not provider else ProviderSettings(**dict(provider))


def _asks_a_person(config: RunConfig) -> bool:
    from currigen.teachers import check_spec

    return check_spec(config.teacher).asks_a_person


#: Seconds per training episode of a whole run over the calibration's seconds per episode,
#: by administration. A whole run also scores its policies on the test cases after every
#: stage, lets the teacher screen its candidates and writes its files, but it steps a bag of
#: up to 8 cases together and caches repeated episodes, which the short calibration stage on
#: 4 cases does not. Fitted to the paper campaign's offline part as committed
#: (docs/reproduction/paper-s15: 2,062 s for 30 progressive runs, 1,800 s for 30 batch runs,
#: 2 workers) with that day's machine speed, and checked against whole runs timed beside the
#: calibration on 2027-01 (docs/cost-estimate.md, "Wall time").
RUN_PER_CALIBRATION = {"progressive": 0.9, "batch": 0.8}


def run_seconds(config: RunConfig, calibration: Calibration) -> float:
    """The optimizer's seconds of one run of ``config`` at the calibration's pace."""
    ratio = RUN_PER_CALIBRATION.get(config.administration, 1.0)
    return run_episodes(config) * calibration.seconds_per_episode * ratio


def estimate_run(
    config: RunConfig, *, calibration: Calibration | None = None, name: str = "run"
) -> Estimate:
    """The estimate of one run of ``config``; nothing is called, nothing is written.

    Args:
        config: The run.
        calibration: Seconds per episode on this machine (see :func:`calibrate`); None leaves
            the wall time unknown.
        name: Label of the estimate.
    """
    episodes = run_episodes(config)
    optimizer_s = None if calibration is None else run_seconds(config, calibration)
    settings = _llm(config)
    if settings is None:
        return Estimate(
            name,
            1,
            0,
            0,
            0,
            0,
            None if _asks_a_person(config) else 0.0,  # what a person's chat costs is unknown
            None,
            episodes,
            optimizer_s,
            optimizer_s,
        )
    budget = getattr(settings.options, "thinking_budget", None)
    requests = predict_requests(config, settings.provider, budget)
    tokens_in = sum(r.input_tokens for r in requests)
    tokens_out = sum(r.output_tokens for r in requests)
    prices = settings.effective_prices
    cost = None
    if prices is not None:
        cost = (tokens_in * prices.input + tokens_out * prices.output) / 1e6
    wall = None if optimizer_s is None else optimizer_s + len(requests) * ASSUMED_LATENCY_S
    return Estimate(
        name,
        1,
        len(requests),
        tokens_in,
        sum(r.image_tokens for r in requests),
        tokens_out,
        cost,
        f"{settings.provider}/{settings.model}",
        episodes,
        optimizer_s,
        wall,
    )


def estimate_for_summary(config: RunConfig) -> dict[str, Any] | None:
    """The estimate recorded in ``summary.json`` of a run with an LLM teacher (no calibration:
    a real run measures its own time), or None."""
    try:
        if _llm(config) is None:
            return None
        return estimate_run(config).to_json()
    except Exception as exc:  # an estimate must never stop the run it describes
        logger.warning("no cost estimate for this run (%s: %s)", type(exc).__name__, exc)
        return None


COMPARED = (
    ("LLM requests", "requests"),
    ("input tokens", "input_tokens"),
    ("output tokens", "output_tokens"),
    ("cost (USD)", "cost_usd"),
    ("optimizer episodes", "episodes"),
    ("wall time (s)", "wall_s"),
)
"""The figures an estimate and a finished run share, with their labels."""


def estimate_vs_actual(
    summary: Mapping[str, Any], transcript: list[Mapping[str, Any]]
) -> list[tuple[str, Any, Any]]:
    """``(label, estimated, actual)`` rows of a run whose summary holds an estimate.

    Actual requests are the answers in the transcript; tokens and cost are the providers'
    reported usage (``totals``); wall time is the optimizer's plus the teacher's. The
    estimate in a run's summary has no wall time: it is made without the calibration.
    """
    estimate = summary.get("estimate") or {}
    totals = summary.get("totals") or {}
    actual = {
        "requests": sum(1 for e in transcript if e.get("role") == "assistant"),
        "input_tokens": totals.get("input_tokens", 0),
        "output_tokens": totals.get("output_tokens", 0),
        "cost_usd": totals.get("cost_usd"),
        # An evaluation runs one episode per case of the bag: k at stage k, or all in batch.
        "episodes": sum(
            s.get("evaluations", 0) * len(s.get("curriculum") or [None] * s.get("stage", 1))
            for s in summary.get("stages") or []
        ),
        "wall_s": _wall(totals),
    }
    return [(label, estimate.get(key), actual[key]) for label, key in COMPARED]


def _wall(totals: Mapping[str, Any]) -> float | None:
    """The run's wall time: its optimizer stages plus the teacher's time (LLM latency)."""
    if totals.get("wall_time_s") is None:
        return None
    return float(totals["wall_time_s"]) + float(totals.get("teacher_time_s") or 0.0)
