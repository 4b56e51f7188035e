"""Run a whole campaign: plan the run directories, schedule them, record what happened.

Layout of a campaign directory::

    DIR/campaign.json             the validated campaign, its seeds, batch budget and backend
    DIR/campaign_state.json       status, error and wall time of every run
    DIR/runs/<method>/rep_<k>/    a progressive run directory (``run_curriculum``)
    DIR/runs/<method>/rep_<k>_batch/   its batch variant
    DIR/results.csv, .parquet     tidy results (see ``tidy_results``)
    DIR/stats/, DIR/figures/      statistics and figures

Running the same command again resumes: complete runs are skipped, interrupted or failed ones
are resumed, missing ones are started. :func:`run_campaign` only wires the parts together:
:func:`plan_jobs` expands the campaign, :class:`_Scheduler` runs the jobs on an executor and
chains each batch run to its progressive run, :class:`CampaignProgress` shows progress, and
:mod:`currigen.experiments._state` records everything.
"""

from __future__ import annotations

import concurrent.futures as cf
import json
import os
import time
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

from rich.console import Console

from currigen.experiments import _jobs
from currigen.experiments._campaign import Campaign
from currigen.experiments._campaign_progress import CampaignProgress
from currigen.experiments._executors import Executor, make_executor
from currigen.experiments._jobs import JobResult, RunJob, execute_job, run_status
from currigen.experiments._state import CampaignState, record_campaign

_POLL_S = 0.5


@dataclass
class CampaignOutcome:
    """What ``run_campaign`` did.

    Attributes:
        results: Outcome of every planned job, by key.
        skipped_methods: Methods not run, with the reason (e.g. a missing API key).
        wall_time_s: Seconds this call spent running the jobs (analysis not included).
        analysis_s: Seconds of the analysis after the runs (0 without one).
    """

    results: dict[str, JobResult] = field(default_factory=dict)
    skipped_methods: dict[str, str] = field(default_factory=dict)
    wall_time_s: float = 0.0
    analysis_s: float = 0.0

    @property
    def failed(self) -> list[str]:
        """Keys of the jobs that failed."""
        return [k for k, r in self.results.items() if r.status == "failed"]


def _stage_work(evaluations: int, stage: int) -> float:
    return float(evaluations * stage)  # a stage-i evaluation is i episodes


def _active_methods(campaign: Campaign, methods: list[str] | None, env: Mapping[str, str]):
    """The methods to run and the skipped ones with the reason."""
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
    return active, skipped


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
    active, skipped = _active_methods(campaign, methods, os.environ if environ is None else environ)
    budget = campaign.batch_budget()
    progressive_work = sum(_stage_work(s.evaluations, i) for i in range(1, s.stages + 1))
    progressive, batch = [], []
    for rep, seed in enumerate(s.rep_seeds(), start=1):
        for m in active:
            run_dir = out_dir / "runs" / m.name / f"rep_{rep:02d}"
            key = f"{m.name}/rep_{rep:02d}"
            config = campaign.run_config(m, seed)
            progressive.append(
                RunJob(
                    key,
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
                        f"{key}_batch",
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


class _Scheduler:
    """Submits jobs to an executor, records their outcome and chains each batch job.

    A batch job starts when its progressive run completes (or is already complete); when the
    progressive run fails, the batch job is recorded as failed without running.
    """

    def __init__(
        self,
        pool: Executor,
        *,
        backend: str,
        backend_name: str,
        single_thread: bool,
        state: CampaignState,
        outcome: CampaignOutcome,
        batch: list[RunJob],
        progress: CampaignProgress,
    ) -> None:
        self.pool, self.backend, self.backend_name = pool, backend, backend_name
        self.single_thread, self.state, self.outcome = single_thread, state, outcome
        self.progress = progress
        self.running: dict[cf.Future, RunJob] = {}
        self.finished_work = 0.0
        self._batch_of = {j.source_dir: j for j in batch}

    def submit(self, job: RunJob) -> None:
        """Run ``job``, or record it as skipped when its directory is already complete."""
        if run_status(job.out_dir) == "complete" and not _jobs.backend_mismatch(
            job, self.backend_name
        ):
            self.outcome.results[job.key] = JobResult(job.key, "skipped")
            self.state.record(job, "complete")
            self.finished_work += job.work
            self.progress.job_skipped(job)
            self._follow(job, ok=True)
            return
        self.state.record(job, "queued")
        future = self.pool.submit(execute_job, job, self.backend, self.single_thread)
        self.running[future] = job

    def collect(self, timeout: float) -> None:
        """Record every job that finished within ``timeout`` seconds, and start followers."""
        done, _ = cf.wait(self.running, timeout=timeout, return_when=cf.FIRST_COMPLETED)
        for future in done:
            job = self.running.pop(future)
            try:
                result = future.result()
            except Exception as error:  # a crashed worker process, a lost ray task
                result = JobResult(job.key, "failed", f"{type(error).__name__}: {error}")
            self.outcome.results[job.key] = result
            ok = result.status in ("complete", "skipped")
            status = "complete" if ok else "failed"
            self.state.record(job, status, result.error, result.wall_time_s)
            self.finished_work += job.work
            self.progress.job_finished(job, result)
            self._follow(job, ok=ok)

    def _follow(self, job: RunJob, *, ok: bool) -> None:
        follower = self._batch_of.get(job.out_dir)
        if follower is None:
            return
        if ok:
            self.submit(follower)
            return
        message = f"not run: its progressive run {job.key} failed"
        self.outcome.results[follower.key] = JobResult(follower.key, "failed", message)
        self.state.record(follower, "failed", message)
        self.finished_work += follower.work
        self.progress.job_finished(follower, self.outcome.results[follower.key])


def run_campaign(
    campaign: Campaign,
    out_dir: str | Path,
    *,
    workers: int = 1,
    executor: str = "local",
    address: str | None = None,
    methods: list[str] | None = None,
    backend: str | None = None,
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
        backend: Module that runs one curriculum; None for the real one. A test-only hook:
            the command line cannot set it, and a campaign directory refuses a second backend.
        console: Where messages and the progress bar go.
        progress: Show progress: a line per finished run, and a live bar in a terminal.
        analyse: Write results, statistics and figures at the end.

    Returns:
        The outcome of every job and the skipped methods.

    Raises:
        CampaignError: ``out_dir`` holds a campaign of another backend.
    """
    out = Path(out_dir).resolve()
    out.mkdir(parents=True, exist_ok=True)
    console = console or Console(stderr=True)
    backend = backend or _jobs.DEFAULT_BACKEND
    backend_name = _jobs.load_backend(backend).NAME
    progressive, batch, skipped = plan_jobs(campaign, out, methods=methods)
    for name, reason in skipped.items():
        console.print(f"[yellow]skipping method {name!r}: {reason}[/yellow]")
    record_campaign(out, campaign, backend_name)
    outcome = CampaignOutcome(skipped_methods=skipped)
    jobs = progressive + batch
    bar = CampaignProgress(
        console, enabled=progress, total_work=sum(j.work for j in jobs), runs=len(jobs)
    )
    pool = make_executor(executor, workers=workers, address=address)
    scheduler = _Scheduler(
        pool,
        backend=backend,
        backend_name=backend_name,
        single_thread=workers > 1 and executor != "serial",  # serial runs in this very process
        state=CampaignState(out, campaign, skipped),
        outcome=outcome,
        batch=batch,
        progress=bar,
    )
    with bar:
        interrupted = False
        try:
            for job in progressive:
                scheduler.submit(job)
            while scheduler.running:
                scheduler.collect(_POLL_S)
                partial = sum(_done_work(j, campaign) for j in scheduler.running.values())
                running = min(len(scheduler.running), pool.workers)  # the rest wait for one
                bar.update(
                    scheduler.finished_work + partial, running, len(scheduler.running) - running
                )
            bar.finish()
        except KeyboardInterrupt:
            interrupted = True
            raise
        finally:
            # On Ctrl-C the workers are stopped at once, not waited for (minutes per run).
            pool.abort() if interrupted else pool.shutdown()
    outcome.wall_time_s = bar.elapsed_s
    if analyse:
        from currigen.experiments._analysis import analyse_campaign

        started = time.monotonic()
        if progress:
            console.print("analysing the results: results.csv, stats/ and figures/ ...")
        analyse_campaign(out)
        outcome.analysis_s = time.monotonic() - started
    return outcome
