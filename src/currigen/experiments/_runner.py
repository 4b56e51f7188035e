"""Run a whole campaign: plan the run directories, schedule them, record what happened.

Layout of a campaign directory::

    DIR/campaign.json             the validated campaign, its seeds and batch budget
    DIR/campaign_state.json       status, error and wall time of every run
    DIR/runs/<method>/rep_<k>/    a progressive run directory (``run_curriculum``)
    DIR/runs/<method>/rep_<k>_batch/   its batch variant
    DIR/results.csv, .parquet     tidy results (see ``tidy_results``)
    DIR/stats/, DIR/figures/      statistics and figures

Running the same command again resumes: complete runs are skipped, interrupted or failed ones
are resumed, missing ones are started.
"""

from __future__ import annotations

import concurrent.futures as cf
import json
import os
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

from rich.console import Console
from rich.progress import (
    BarColumn,
    Progress,
    TaskProgressColumn,
    TextColumn,
    TimeElapsedColumn,
    TimeRemainingColumn,
)

from currigen.experiments._campaign import Campaign
from currigen.experiments._executors import make_executor
from currigen.experiments._jobs import DEFAULT_BACKEND, JobResult, RunJob, execute_job, run_status
from currigen.experiments._state import CampaignState, write_json

_POLL_S = 0.5


@dataclass
class CampaignOutcome:
    """What ``run_campaign`` did.

    Attributes:
        results: Outcome of every planned job, by key.
        skipped_methods: Methods not run, with the reason (e.g. a missing API key).
    """

    results: dict[str, JobResult] = field(default_factory=dict)
    skipped_methods: dict[str, str] = field(default_factory=dict)

    @property
    def failed(self) -> list[str]:
        """Keys of the jobs that failed."""
        return [k for k, r in self.results.items() if r.status == "failed"]


def _stage_work(evaluations: int, stage: int) -> float:
    return float(evaluations * stage)  # a stage-i evaluation is i episodes


def plan_jobs(
    campaign: Campaign,
    out_dir: Path,
    *,
    methods: list[str] | None = None,
    environ: Mapping[str, str] | None = None,
) -> tuple[list[RunJob], list[RunJob], dict[str, str]]:
    """Expand a campaign into jobs.

    Args:
        campaign: The campaign.
        out_dir: The campaign directory.
        methods: Run only these methods (names); None for all.
        environ: Environment used to check API keys; defaults to ``os.environ``.

    Returns:
        ``(progressive, batch, skipped)``: jobs in repetition-major order (so a campaign
        stopped half-way has every method at the same depth), the batch jobs in the same order,
        and skipped methods with the reason.
    """
    s = campaign.campaign
    env = dict(os.environ if environ is None else environ)
    if methods is not None:
        unknown = sorted(set(methods) - {m.name for m in campaign.methods})
        if unknown:
            raise ValueError(
                f"unknown methods {unknown}; the campaign has "
                f"{', '.join(m.name for m in campaign.methods)}"
            )
    skipped: dict[str, str] = {}
    active = []
    for m in campaign.methods:
        if methods is not None and m.name not in methods:
            skipped[m.name] = "not selected with --methods"
        elif (var := m.missing_key(env)) is not None:
            skipped[m.name] = f"needs an API key in ${var} (set it, or leave the method out)"
        else:
            active.append(m)
    budget = campaign.batch_budget()
    progressive_work = sum(_stage_work(s.evaluations, i) for i in range(1, s.stages + 1))
    progressive, batch = [], []
    for rep, seed in enumerate(s.rep_seeds(), start=1):
        for m in active:
            run_dir = out_dir / "runs" / m.name / f"rep_{rep:02d}"
            config = campaign.run_config(m, seed)
            progressive.append(
                RunJob(
                    f"{m.name}/rep_{rep:02d}",
                    m.name,
                    "progressive",
                    rep,
                    seed,
                    str(run_dir),
                    config,
                    work=progressive_work,
                )
            )
            if budget is not None:
                batch.append(
                    RunJob(
                        f"{m.name}/rep_{rep:02d}_batch",
                        m.name,
                        "batch",
                        rep,
                        seed,
                        str(run_dir.with_name(run_dir.name + "_batch")),
                        config,
                        source_dir=str(run_dir),
                        batch_budget=budget,
                        work=float(budget * s.stages),
                    )
                )
    return progressive, batch, skipped


def _done_work(job: RunJob, campaign: Campaign) -> float:
    """Episodes already finished in ``job.out_dir``, read from its summary (no locking needed)."""
    try:
        summary = json.loads((Path(job.out_dir) / "summary.json").read_text(encoding="utf-8"))
    except (OSError, json.JSONDecodeError):
        return 0.0
    if summary.get("status") == "complete":
        return job.work
    n = len(summary.get("stages", []))
    if job.variant == "batch":
        return job.work if n else 0.0
    return sum(_stage_work(campaign.campaign.evaluations, i) for i in range(1, n + 1))


def run_campaign(
    campaign: Campaign,
    out_dir: str | Path,
    *,
    workers: int = 1,
    executor: str = "local",
    address: str | None = None,
    methods: list[str] | None = None,
    backend: str = DEFAULT_BACKEND,
    console: Console | None = None,
    progress: bool = True,
    analyse: bool = True,
) -> CampaignOutcome:
    """Run (or resume) every run of a campaign, then write tidy results, statistics, figures.

    Args:
        campaign: The validated campaign.
        out_dir: Campaign directory; created if needed.
        workers: Parallel runs.
        executor: ``local`` (process pool), ``ray`` or ``serial`` (in this process).
        address: Ray cluster address; None starts a local ray instance.
        methods: Only these methods; None for all.
        backend: Module that runs a curriculum (tests pass a synthetic one).
        console: Where messages and the progress bar go.
        progress: Show the progress bar.
        analyse: Write results, statistics and figures at the end.

    Returns:
        The outcome of every job and the skipped methods.
    """
    out = Path(out_dir).resolve()
    out.mkdir(parents=True, exist_ok=True)
    console = console or Console(stderr=True)
    progressive, batch, skipped = plan_jobs(campaign, out, methods=methods)
    for name, reason in skipped.items():
        console.print(f"[yellow]skipping method {name!r}: {reason}[/yellow]")
    write_json(
        out / "campaign.json",
        {
            **campaign.model_dump(mode="json"),
            "rep_seeds": campaign.campaign.rep_seeds(),
            "batch_budget": campaign.batch_budget(),
        },
    )
    state = CampaignState(out, campaign, skipped)
    outcome = CampaignOutcome(skipped_methods=skipped)
    batch_of = {j.source_dir: j for j in batch}
    pool = make_executor(executor, workers=workers, address=address)
    single = workers > 1 and executor != "serial"  # serial runs in this very process
    columns = (
        TextColumn("{task.description}"),
        BarColumn(),
        TaskProgressColumn(),
        TimeElapsedColumn(),
        TextColumn("eta"),
        TimeRemainingColumn(),
    )
    total = sum(j.work for j in progressive + batch)
    with Progress(*columns, console=console, disable=not progress) as bar:
        task = bar.add_task("campaign", total=total or 1.0)
        running: dict[cf.Future, RunJob] = {}
        finished_work = 0.0

        def submit(job: RunJob) -> None:
            nonlocal finished_work
            if run_status(job.out_dir) == "complete":  # no worker needed to skip it
                outcome.results[job.key] = JobResult(job.key, "skipped")
                state.record(job, "complete")
                finished_work += job.work
                if job.out_dir in batch_of:
                    submit(batch_of[job.out_dir])
                return
            state.record(job, "queued")
            running[pool.submit(execute_job, job, backend, single)] = job

        try:
            for job in progressive:
                submit(job)
            while running:
                done, _ = cf.wait(running, timeout=_POLL_S, return_when=cf.FIRST_COMPLETED)
                for future in done:
                    job = running.pop(future)
                    try:
                        result = future.result()
                    except Exception as error:  # a crashed worker process, a lost ray task
                        result = JobResult(job.key, "failed", f"{type(error).__name__}: {error}")
                    outcome.results[job.key] = result
                    ok = result.status in ("complete", "skipped")
                    state.record(
                        job, "complete" if ok else "failed", result.error, result.wall_time_s
                    )
                    finished_work += job.work
                    if not ok:
                        console.print(
                            f"[red]run {job.key} failed:[/red] "
                            f"{(result.error or '').splitlines()[0]}"
                        )
                    if job.out_dir in batch_of:
                        follower = batch_of[job.out_dir]
                        if ok:
                            submit(follower)
                        else:
                            msg = f"not run: its progressive run {job.key} failed"
                            outcome.results[follower.key] = JobResult(follower.key, "failed", msg)
                            state.record(follower, "failed", msg)
                            finished_work += follower.work
                partial = sum(_done_work(j, campaign) for j in running.values())
                n_done = len(outcome.results)
                bar.update(
                    task,
                    completed=finished_work + partial,
                    description=f"campaign {n_done}/{len(progressive) + len(batch)} runs"
                    + (f", {len(outcome.failed)} failed" if outcome.failed else ""),
                )
            bar.update(task, completed=total or 1.0)
        finally:
            pool.shutdown()
    if analyse:
        from currigen.experiments._analysis import analyse_campaign

        analyse_campaign(out)
    return outcome
