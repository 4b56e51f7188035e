"""What a campaign shows: run k of N lines, and an ETA that skipped runs do not flatter."""

from __future__ import annotations

import io

from rich.console import Console

from currigen.experiments._campaign_progress import CampaignProgress
from currigen.experiments._jobs import JobResult, RunJob


class FakeClock:
    def __init__(self) -> None:
        self.t = 0.0

    def __call__(self) -> float:
        return self.t


def _job(key: str, work: float = 100.0) -> RunJob:
    return RunJob(key, key.split("/")[0], "progressive", 1, 0, f"/nonexistent/{key}", work=work)


def test_runs_found_complete_count_as_done_but_not_as_pace():
    clock, buffer = FakeClock(), io.StringIO()
    progress = CampaignProgress(Console(file=buffer, width=100), enabled=True, total_work=400.0,
                                runs=4, now=clock)  # fmt: skip
    progress.job_skipped(_job("a/rep_01"))
    progress.job_skipped(_job("a/rep_02"))
    progress.update(200.0, running=1, waiting=1)
    assert progress.eta_s() is None  # nothing ran in this process yet
    clock.t = 60.0
    progress.job_finished(_job("b/rep_01"), JobResult("b/rep_01", "complete", wall_time_s=59.0))
    progress.update(300.0, running=1)
    assert progress.eta_s() == 60.0  # 100 episodes a minute here; 100 are left
    clock.t = 70.0
    progress.job_finished(_job("b/rep_02"), JobResult("b/rep_02", "failed", "Boom: no\nmore"))
    assert buffer.getvalue().splitlines() == [
        "2 of 4 runs were already complete (skipped)",
        "run 3 of 4 done: b/rep_01 in 0:00:59",
        "run 4 of 4 failed: b/rep_02: Boom: no",
    ]


def test_a_disabled_campaign_progress_prints_nothing():
    buffer = io.StringIO()
    progress = CampaignProgress(Console(file=buffer), enabled=False, total_work=1.0, runs=1)
    progress.job_finished(_job("a/rep_01"), JobResult("a/rep_01", "failed", "x"))
    assert buffer.getvalue() == ""


def test_a_piped_campaign_prints_its_status_at_least_every_30_seconds():
    clock, buffer = FakeClock(), io.StringIO()
    console = Console(file=buffer, width=100, force_terminal=False)
    progress = CampaignProgress(console, enabled=True, total_work=400.0, runs=4, now=clock)
    for _ in range(130):  # 65 s of polling at the runner's 0.5 s, no run finished
        clock.t += 0.5
        progress.update(10.0, running=2, waiting=2)
    lines = buffer.getvalue().splitlines()
    assert len(lines) == 2, lines
    assert lines[0].startswith("  ... campaign: 0 of 4 runs done, 2 running, 2 waiting · 0:00:30")


def test_the_campaign_totals_add_up_to_the_whole_command():
    from currigen.cli.campaign import _totals_line
    from currigen.experiments._runner import CampaignOutcome

    outcome = CampaignOutcome(results={"a": JobResult("a", "complete")})
    outcome.wall_time_s, outcome.analysis_s = 41.0, 20.0
    line = _totals_line(outcome, "out", total_s=70.0, report_s=9.0)
    assert "runs 0:00:41, analysis 0:00:20, report 0:00:09 · 0:01:10 in all" in line
