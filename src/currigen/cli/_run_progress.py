"""Live progress of a curriculum run in the terminal (rich), and the final table."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

from rich.console import Console
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn
from rich.table import Table

from currigen.curriculum import CaseProposal, NullProgress, RunSummary, StageRecord, case_name


def _fmt(value: float | None) -> str:
    return "-" if value is None else f"{value:.3f}"


class RichProgress(NullProgress):
    """Shows the stage, evaluations, best quality per case and the teacher's reasoning."""

    def __init__(self, console: Console | None = None, *, quiet: bool = False):
        self.console = console or Console(stderr=True)
        self.quiet = quiet
        self._bar = Progress(
            TextColumn("[bold]stage {task.fields[stage]}"),
            BarColumn(),
            MofNCompleteColumn(),
            TextColumn("evals  {task.fields[quality]}"),
            TimeElapsedColumn(),
            console=self.console,
            transient=True,
            disable=quiet,
        )
        self._task = None
        self._started = False

    def _print(self, *args) -> None:
        if not self.quiet:
            self._bar.console.print(*args)

    def run_started(self, out_dir: Path, n_stages: int, first_stage: int) -> None:
        self._bar.start()
        self._started = True
        where = "starting" if first_stage == 1 else f"continuing at stage {first_stage}"
        self._print(f"[bold]currigen run[/] {out_dir}: {n_stages} stages, {where}")

    def teacher_asked(self, stage: int) -> None:
        self._print(f"[dim]asking the teacher for case s{stage - 1} ...[/]")

    def case_accepted(
        self, stage: int, case_name: str, proposal: CaseProposal, source: str
    ) -> None:
        note = "" if source == "teacher" else f" [yellow]({source})[/]"
        self._print(f"[cyan]{case_name}[/]{note} from {proposal.source}: {proposal.reasoning}")

    def stage_started(self, stage: int, case_names: Sequence[str], budget: int) -> None:
        self._task = self._bar.add_task("", total=budget, stage=stage, quality="")

    def optimizer_progress(
        self, stage: int, evaluations: int, budget: int, quality: Sequence[float]
    ) -> None:
        if self._task is not None:
            shown = " ".join(f"{case_name(i)}={q:.3f}" for i, q in enumerate(quality))
            self._bar.update(self._task, completed=evaluations, quality=shown)

    def stage_finished(self, record: StageRecord) -> None:
        if self._task is not None:
            self._bar.remove_task(self._task)
            self._task = None
        m = record.metrics
        per_case = " ".join(f"{c.name}={c.quality:.3f}" for c in m.train)
        self._print(
            f"stage {record.stage} done in {record.wall_time_s:.1f}s: quality {per_case}; "
            f"f(s*; train) {_fmt(m.f_train)}, f(s*; test) {_fmt(m.f_test)}"
        )

    def run_finished(self, summary: RunSummary) -> None:
        self.stop()

    def stop(self) -> None:
        if self._started:
            self._bar.stop()
            self._started = False


def summary_table(summary: RunSummary) -> Table:
    """One row per stage: the case added, its source and the metrics."""
    table = Table(title=f"run {summary.status}", title_justify="left")
    for column in ("stage", "case", "source", "mean dist", "f train", "f test", "archive test"):
        table.add_column(column, justify="left" if column in ("case", "source") else "right")
    for s in summary.stages:
        m = s.metrics
        table.add_row(
            str(s.stage),
            s.case_name,
            s.source,
            _fmt(m.quality_mean),
            _fmt(m.f_train),
            _fmt(m.f_test),
            _fmt(m.archive_best_test),
        )
    return table
