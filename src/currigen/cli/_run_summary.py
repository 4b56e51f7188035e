"""What ``currigen run`` and ``resume`` print at the end: the table, its legend, the totals."""

from __future__ import annotations

from pathlib import Path

from rich import box
from rich.table import Table

from currigen._clock import clock
from currigen.cli import _columns as col
from currigen.cli._progress import usage_text
from currigen.curriculum import DomainView, RunConfig, RunSummary


def _fmt(value: float | None) -> str:
    return "-" if value is None else f"{value:.3f}"


def _view(summary: RunSummary) -> DomainView:
    from currigen.domains import domain_view

    config = summary.config
    name = config.get("domain") or RunConfig.model_fields["domain"].default
    return domain_view(str(name), config.get("optimizer") or {})


def summary_table(summary: RunSummary) -> Table:
    """One row per stage: the case added (and how, when the teacher's case was not used as
    is) and the metrics; 80 columns wide, with a two-line legend."""
    view = _view(summary)
    quality = view.quality_heading
    columns = ("stage", "case", quality, col.F_TRAIN, col.F_TEST, col.ARCHIVE_BEST_TEST)
    table = Table(
        title=f"run {summary.status}",
        title_justify="left",
        caption=legend(summary, view),
        caption_justify="left",
        box=box.SIMPLE_HEAD,
        show_edge=False,
        collapse_padding=True,
    )
    for column in columns:
        if column == "case":  # a long case name folds; the numbers keep their width
            table.add_column(column, justify="left", overflow="fold")
        else:
            table.add_column(column, justify="right", no_wrap=True, min_width=len(column))
    for s in summary.stages:
        m = s.metrics
        case = s.case_name if s.source == "teacher" else f"{s.case_name} ({s.source})"
        table.add_row(
            str(s.stage),
            case,
            _fmt(m.quality_mean),
            _fmt(m.f_train),
            _fmt(m.f_test),
            _fmt(m.archive_best_test),
        )
    return table


def legend(summary: RunSummary, view: DomainView | None = None) -> str:
    """The symbols of the table in short lines (``run --help`` explains every column)."""
    view = view or _view(summary)
    return (
        f"{view.fitness_legend}\ns*: the run's best policy; C_train: the cases so far; C_test: "
        f"the test {view.case_noun}s\nmin_s: the best policy of the archive. Lower is better "
        "everywhere."
    )


def episodes(summary: RunSummary) -> int:
    """Episodes simulated by the optimizer: each evaluation runs one per case of the bag."""
    return sum(s.evaluations * len(s.metrics.train) for s in summary.stages)


def totals_line(
    summary: RunSummary, *, elapsed_s: float | None = None, first_stage: int = 1
) -> str:
    """``8 stages · 4,000 evaluations (18,000 episodes) · ... · s* on test: ...``.

    ``elapsed_s`` is the wall time of this process, which ran stages ``first_stage`` to the
    last; the optimizer and teacher times are the run's, over all its stages. A resumed run
    says so, so that the two never read as one total.
    """
    n = len(summary.stages)
    t = summary.totals
    parts = [
        f"{n} stage{'s' * (n != 1)}",
        f"{t.evaluations:,} evaluations ({episodes(summary):,} episodes)",
        f"optimizer {clock(t.wall_time_s)}, teacher {clock(t.teacher_time_s)}",
    ]
    if elapsed_s is not None and first_stage > 1:
        ran = f"stage {n}" if first_stage == n else f"stages {first_stage}-{n}"
        parts[-1] = f"{parts[-1]} over all stages; this session ran {ran} in {clock(elapsed_s)}"
    elif elapsed_s is not None:
        parts[-1] = f"{clock(elapsed_s)} wall time ({parts[-1]})"
    if t.input_tokens or t.output_tokens:
        from currigen.curriculum import Usage

        usage = Usage(t.input_tokens, t.output_tokens, cost_usd=t.cost_usd)
        parts.append(f"teacher {usage_text(usage)}")
    if summary.stages and summary.stages[-1].metrics.f_test is not None:
        m = summary.stages[-1].metrics
        view = _view(summary)
        solved = sum(c.solved for c in m.test)
        parts.append(
            f"s* on the {len(m.test)} test {view.case_noun}s: {col.F_TEST} {m.f_test:.3f}, "
            f"{solved} of {len(m.test)} {view.solved_rule().word}"
        )
    return "total: " + " · ".join(parts)


def complete_message(run_dir: Path, summary: RunSummary, verb: str = "resume") -> str:
    """What ``resume`` (or ``run`` on the same finished directory) says about a run that has
    nothing left to do, and what to do instead."""
    n = len(summary.stages)
    report = run_dir / "report.html"
    see = str(report) if report.exists() else f"none yet; write it with: currigen report {run_dir}"
    return (
        f"{run_dir} is already complete ({n} of {n} stages); there is nothing to {verb}, "
        "nothing ran.\n"
        f"  its report: {see}\n"
        f"  to train its curriculum again with another budget, start a new run:\n"
        f"  currigen run --teacher file:run:{run_dir} --evals N --out NEW_DIR"
    )
