"""What a campaign shows while it runs: run k of N, elapsed time, ETA, one line per run.

Every finished or failed run gets a plain line (readable in a CI log or a pipe); in a terminal a
live line at the bottom adds a bar over the campaign's episodes with the runs done and running.
The ETA divides the time spent in this process by the episodes finished in it, so runs found
already complete on a resumed campaign do not make it look faster than it is.
"""

from __future__ import annotations

import json
import time
from collections.abc import Callable
from pathlib import Path

from rich.console import Console
from rich.markup import escape
from rich.progress import BarColumn, Progress, SpinnerColumn, TextColumn
from rich.table import Column

from currigen import _interrupt
from currigen._clock import clock
from currigen.experiments._jobs import JobResult, RunJob


def _final_test_f(out_dir: str) -> float | None:
    """``f(s*; C_test)`` of a run's last stage, read from its summary (None if unknown)."""
    try:
        summary = json.loads((Path(out_dir) / "summary.json").read_text(encoding="utf-8"))
        return float(summary["stages"][-1]["metrics"]["f_test"])
    except (OSError, ValueError, KeyError, IndexError, TypeError):
        return None


#: Longest silence of a piped campaign's progress, seconds.
PIPED_EVERY_S = 30.0


class CampaignProgress:
    """The campaign's progress lines and live bar.

    Args:
        console: Where to write.
        enabled: False prints nothing at all (``--quiet``, tests).
        total_work: Episodes of every planned run.
        runs: Number of planned runs.
        live: Draw the live bar; default: only when ``console`` is a terminal.
        now: Clock in seconds.
    """

    def __init__(
        self,
        console: Console,
        *,
        enabled: bool,
        total_work: float,
        runs: int,
        live: bool | None = None,
        now: Callable[[], float] = time.monotonic,
    ) -> None:
        self.console, self.enabled, self.runs, self.now = console, enabled, runs, now
        self.total_work = total_work or 1.0
        self.live = enabled and (console.is_terminal if live is None else live)
        self.done = self.failed = self.skipped = 0
        self._skipped_work = 0.0
        self._work = 0.0
        self._started_at = now()
        self._bar = Progress(
            SpinnerColumn(),
            TextColumn("{task.description}"),
            BarColumn(bar_width=None, table_column=Column(ratio=1, min_width=8)),
            TextColumn("{task.fields[clock]}", style="progress.elapsed"),
            console=console,
            transient=True,
            expand=True,
            refresh_per_second=2,
            disable=not self.live,
        )
        self._task = self._bar.add_task("campaign", total=self.total_work, clock="")
        self._last_line_at = self._started_at

    def __enter__(self) -> CampaignProgress:
        self._bar.__enter__()
        return self

    def __exit__(self, *exc) -> None:
        self._bar.__exit__(*exc)

    @property
    def elapsed_s(self) -> float:
        return self.now() - self._started_at

    def eta_s(self) -> float | None:
        """Seconds left at this process's pace; None before any episode was run here."""
        done_here = self._work - self._skipped_work
        if done_here <= 0:
            return None
        return self.elapsed_s / done_here * max(0.0, self.total_work - self._work)

    def _say(self, text: str) -> None:
        if self.enabled:
            self._last_line_at = self.now()
            self.console.print(text, highlight=False, soft_wrap=not self.live)

    def job_skipped(self, job: RunJob) -> None:
        """``job`` was complete before this process started."""
        self.skipped += 1
        self.done += 1
        self._skipped_work += job.work

    def job_finished(self, job: RunJob, result: JobResult) -> None:
        """``job`` finished (or failed) in this process."""
        if self.skipped and self.done == self.skipped:
            self._say(f"{self.skipped} of {self.runs} runs were already complete (skipped)")
        self.done += 1
        head = f"run {self.done} of {self.runs}"
        if result.status in ("complete", "skipped"):
            f_test = _final_test_f(job.out_dir)
            score = "" if f_test is None else f" · f(s*; C_test) {f_test:.3f}"
            self._say(f"{head} done: {escape(job.key)} in {clock(result.wall_time_s)}{score}")
            return
        self.failed += 1
        first = (result.error or "").splitlines()[0] if result.error else "no reason recorded"
        self._say(f"[red]{head} failed: {escape(job.key)}:[/red] {escape(first)}")

    def update(self, work: float, running: int, waiting: int = 0) -> None:
        """The episodes finished so far (partial runs included), and the runs being run and
        waiting for a worker."""
        self._work = work
        queue = f", {waiting} waiting" if waiting else ""
        failed = f", {self.failed} failed" if self.failed else ""
        text = f"campaign: {self.done} of {self.runs} runs done, {running} running{queue}{failed}"
        clock_text = f"{clock(self.elapsed_s)} · ETA {clock(self.eta_s())}"
        self._bar.update(self._task, completed=work, description=text, clock=clock_text)
        if not self.live and self.now() - self._last_line_at >= PIPED_EVERY_S:
            # A log gets the live line's text every half minute: runs take minutes each.
            self._say(f"  ... {text} · {clock_text}")
        _interrupt.check()  # a Ctrl-C swallowed by a finaliser stops the campaign here

    def finish(self) -> None:
        self._bar.update(self._task, completed=self.total_work)
