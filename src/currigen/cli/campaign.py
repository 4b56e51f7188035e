"""``currigen campaign``: run an experiment campaign from a TOML file."""

from __future__ import annotations

from pathlib import Path

import click

_EXECUTORS = ("local", "ray", "serial")  # = currigen.experiments.EXECUTORS, kept light for --help


@click.command("campaign")
@click.argument("file", type=click.Path(exists=True, dir_okay=False, path_type=Path))
@click.option(
    "--out",
    "out_dir",
    default=None,
    type=click.Path(file_okay=False, path_type=Path),
    help="Campaign directory (created; rerun the same command to resume); needed unless --dry-run.",
)
@click.option(
    "--workers",
    default=1,
    show_default=True,
    type=click.IntRange(min=1),
    help="Runs in parallel (local pool size, or CPUs of a local ray instance).",
)
@click.option(
    "--executor",
    type=click.Choice(_EXECUTORS),
    default="local",
    show_default=True,
    help='local: process pool; ray: ray tasks (pip install "currigen[ray]"); '
    "serial: in this process, for debugging.",
)
@click.option(
    "--address",
    default=None,
    help="Ray cluster address (e.g. auto, ray://host:10001); default: a local instance.",
)
@click.option(
    "--methods",
    default=None,
    metavar="A,B",
    help="Run only these methods (comma-separated names from the file).",
)
@click.option(
    "--no-analysis", is_flag=True, help="Skip results.csv, stats/ and figures/ at the end."
)
@click.option(
    "--dry-run",
    is_flag=True,
    help="Print the estimated LLM requests, tokens, cost, episodes and wall time of every "
    "method, then stop: nothing is called or written, no key is needed.",
)
@click.option(
    "--plan",
    "pilot",
    default=None,
    type=click.Path(exists=True, file_okay=False, path_type=Path),
    metavar="PILOT_DIR",
    help="Read the finished campaign in PILOT_DIR and print, for every pair of FILE's methods "
    "and every test metric, the repetitions that detect its observed difference with 80 % "
    "power and the wall time they would take here (from the pilot's run times, at --workers); "
    "then stop.",
)
@click.option(
    "--select",
    type=click.Choice(["train", "validation"]),
    default=None,
    help="Which policy each run's best.json holds: train (s*, the paper's) or validation "
    "(s_v, best on a selection bag; always also in best_validated.json). Default: the file's "
    "[defaults] select, else train. Runs already complete keep theirs.",
)
@click.option(
    "--quiet", "-q", is_flag=True, help="No progress lines; only the totals and the report path."
)
def campaign(
    file: Path,
    out_dir: Path | None,
    workers: int,
    executor: str,
    address: str | None,
    methods: str | None,
    no_analysis: bool,
    dry_run: bool,
    pilot: Path | None,
    select: str | None,
    quiet: bool,
) -> None:
    """Run every repetition of every method in FILE into DIR/runs/<method>/rep_<k>/.

    Finished runs are skipped and interrupted ones resumed, so the same command continues a
    stopped campaign. A failed run is recorded in DIR/campaign_state.json and the others go on.
    Methods whose LLM has no API key are skipped with a message. At the end DIR gets
    results.csv/.parquet, stats/ (Mann-Whitney U, A12, Holm), figures/ and report.html.

    Progress goes to stderr: a line per finished run (run k of N, its wall time and
    f(s*; C_test), the fitness of its best policy on the test arenas, lower is better) and, in
    a terminal, a live bar with elapsed time and ETA.

    Example: currigen campaign campaigns/smoke.toml --out runs/smoke --workers 2
    """
    import time

    from currigen.cli._errors import USAGE, CommandError
    from currigen.experiments import CampaignError, load_campaign

    started = time.monotonic()  # the totals line's "in all" counts the checks too

    try:
        spec = load_campaign(file)
    except CampaignError as error:
        raise CommandError(str(error), USAGE) from None
    if select is not None:
        spec = spec.model_copy(update={"defaults": {**spec.defaults, "select": select}})
    selected = [m.strip() for m in methods.split(",") if m.strip()] if methods else None
    if pilot is not None:
        _print_plan(spec, pilot, workers)
        return
    if dry_run:
        from currigen.estimate import print_campaign_estimate

        unknown = sorted(set(selected or ()) - {m.name for m in spec.methods})
        if unknown:
            known = ", ".join(m.name for m in spec.methods)
            raise click.UsageError(
                f"unknown methods {', '.join(unknown)}; the campaign has {known}"
            )

        print_campaign_estimate(spec, methods=selected, workers=workers)
        return
    if out_dir is None:
        raise click.UsageError("Missing option '--out' (the campaign directory).")
    options = {"workers": workers, "executor": executor, "address": address}
    options |= {"methods": selected, "analyse": not no_analysis, "progress": not quiet}
    _run(spec, file, out_dir, options, started)


def _run(spec, file: Path, out_dir: Path, options: dict, started: float) -> None:
    """Run the campaign, write its report, print the totals; Ctrl-C says how to resume."""
    import time

    from currigen.cli._errors import INTERRUPTED, USAGE, CommandError
    from currigen.experiments import run_campaign

    try:
        outcome = run_campaign(spec, out_dir, **options)
    except (ValueError, ImportError) as error:
        # Raised before any run starts (a run's own failure is recorded in the state, and
        # counted below): a directory of another campaign, a missing extra, a bad option.
        raise CommandError(str(error), USAGE) from None
    except KeyboardInterrupt:
        click.echo(
            f"\ninterrupted; finished runs and the finished stages of the others are kept. "
            f"Rerun the same command to resume: currigen campaign {file} --out {out_dir}",
            err=True,
        )
        raise SystemExit(INTERRUPTED) from None
    report_s = 0.0
    if options["analyse"]:
        report_s = _write_report(out_dir, quiet=not options["progress"])
    click.echo(_totals_line(outcome, out_dir, time.monotonic() - started, report_s))
    if outcome.failed:
        raise CommandError(
            f"{len(outcome.failed)} run(s) failed: {', '.join(outcome.failed)}; errors are in "
            f"{out_dir / 'campaign_state.json'}; rerun the same command to retry them"
        )


def _write_report(out_dir: Path, *, quiet: bool) -> float:
    """Write the campaign's report (the analysis just ran; it reuses its tables and
    figures) and return the seconds it took."""
    import time

    from currigen import _interrupt
    from currigen.report import ReportError, write_report

    started = time.monotonic()
    if not quiet:
        click.echo("writing the report ...", err=True)
    try:
        _interrupt.check()
        click.echo(f"report: {write_report(out_dir, analyse=False)}")
    except ReportError as error:
        click.echo(f"no report: {error}", err=True)
    except KeyboardInterrupt:
        click.echo(
            f"\ninterrupted while writing the report; every run is complete. Write it with: "
            f"currigen report {out_dir} --no-analysis",
            err=True,
        )
        raise SystemExit(130) from None
    return time.monotonic() - started


def _print_plan(spec, pilot: Path, workers: int) -> None:
    from currigen.cli._errors import USAGE, CommandError
    from currigen.experiments._plan import PlanError, format_plan, plan_campaign

    try:
        plans = plan_campaign(spec, pilot, workers=workers)
    except PlanError as error:
        raise CommandError(str(error), USAGE) from None
    click.echo(format_plan(plans, workers=workers, repetitions=spec.campaign.repetitions))


def _totals_line(outcome, out_dir: Path, total_s: float, report_s: float = 0.0) -> str:
    """``total: 60 runs, 58 complete (12 already were), 2 failed · runs 0:52:10, analysis
    0:00:20, report 0:00:09 · 0:52:39 in all · in DIR``: the times add up to the command's."""
    from currigen._clock import clock

    statuses = [r.status for r in outcome.results.values()]
    skipped, failed = statuses.count("skipped"), statuses.count("failed")
    complete = len(statuses) - failed
    before = f" ({skipped} already were)" if skipped else ""
    failures = f", {failed} failed" if failed else ""
    parts = [f"runs {clock(outcome.wall_time_s)}"]
    if outcome.analysis_s:
        parts.append(f"analysis {clock(outcome.analysis_s)}")
    if report_s:
        parts.append(f"report {clock(report_s)}")
    return (
        f"total: {len(statuses)} runs, {complete} complete{before}{failures} · "
        f"{', '.join(parts)} · {clock(total_s)} in all · in {out_dir}"
    )
