"""``currigen run`` and ``currigen resume``: a curriculum run with live progress.

Every expected failure (a bad flag, an unusable directory, a teacher that cannot start) ends
with a one-line message and a non-zero exit code, never a traceback. An interrupted run keeps
every finished stage; ``currigen resume DIR`` continues it.
"""

from __future__ import annotations

import os
from pathlib import Path

import click
from pydantic import ValidationError

from currigen.cli import _columns as col
from currigen.cli._common import console
from currigen.cli._errors import INTERRUPTED, RUNTIME, USAGE, CommandError
from currigen.cli._groups import option_groups
from currigen.cli._progress import RunProgress
from currigen.cli._run_flags import (
    SELECT_HELP,
    OutputFlags,
    ProviderFlags,
    ScheduleFlags,
    TeacherFlags,
)
from currigen.cli._run_summary import complete_message, summary_table, totals_line
from currigen.cli._run_teacher import absolute, teacher_config, validated
from currigen.curriculum import (
    CurriculumStopped,
    RunConfig,
    RunDirectoryError,
    TeacherError,
    resume_run,
    run_curriculum,
)
from currigen.curriculum._rundir import RunDirectory


def _config_error(exc: ValidationError) -> click.ClickException:
    parts = []
    for err in exc.errors():
        field = ".".join(str(p) for p in err["loc"]) or "config"
        parts.append(f"{field}: {err['msg']}")
    return CommandError("invalid run settings: " + "; ".join(parts), USAGE)


def _check_key(provider: dict, spec: str) -> None:
    """Fail now, before any optimizer work, when the model cannot be reached for want of a key."""
    from currigen.llm import MissingAPIKey, ProviderSettings, resolve_api_key

    settings: ProviderSettings = validated(provider)
    try:
        resolve_api_key(settings)
    except MissingAPIKey:
        var = settings.key_env_var
        raise CommandError(
            f"the {spec!r} teacher calls the {settings.provider} model {settings.model!r}, but "
            f"the environment variable {var} is unset or empty. Set it (export {var}=...), "
            "name another variable with --api-key-env, or talk to a local OpenAI-compatible "
            "server with --provider openai --base-url http://localhost:11434/v1 --model NAME. "
            "--dry-run estimates the cost without a key.",
            USAGE,  # the environment, not the work, is at fault: fixed before anything runs
        ) from None


_COLUMNS_HELP = col.help_epilog(
    col.MEAN_QUALITY, col.F_TRAIN, col.F_TEST, col.ARCHIVE_BEST_TEST, col.F
)


class _RunCommand(click.Command):
    """``run --teacher NAME --help`` adds the teacher's guide, if it has one (the manual
    teacher's copy-and-paste loop), and the teacher's options."""

    def format_epilog(self, ctx: click.Context, formatter: click.HelpFormatter) -> None:
        super().format_epilog(ctx, formatter)
        spec = ctx.params.get("teacher")
        if not spec:
            return
        from currigen.teachers import split_spec, teacher_guide

        guide = teacher_guide(split_spec(str(spec))[0])
        if guide:
            formatter.write_paragraph()
            formatter.write_text(guide)
        options = _options_help(str(spec))
        if options:
            formatter.write_paragraph()
            formatter.write_text(options)


def _options_help(spec: str) -> str:
    """``Options of teacher 'hybrid' (--teacher-option KEY=VALUE): candidates (int, 4): ...``"""
    from currigen.teachers import check_spec, options_model, split_spec

    try:
        fields = options_model(check_spec(spec)).model_fields
    except (TeacherError, ImportError):
        return ""  # an unknown teacher is reported when the command runs
    if not fields:
        return ""
    items = []
    for name, field in fields.items():
        default = field.get_default(call_default_factory=True)
        about = f": {field.description}" if field.description else ""
        items.append(f"{name} (default {default!r}){about}")
    name = split_spec(spec)[0]
    return f"Options of teacher {name!r} (--teacher-option KEY=VALUE): " + "; ".join(items) + "."


def _check_before_start(config: RunConfig) -> None:
    """Teacher files, test cases and optimizer options are checked before the run directory
    is made, so a typo costs no run and gets one listing of every problem."""
    from currigen.experiments._campaign_check import listing, run_config_problems

    problems = run_config_problems(config)
    if problems:
        raise CommandError(listing("currigen run", problems, what="cannot start"), USAGE)


def _execute(action, out_dir: Path, progress: RunProgress, report: bool = True) -> None:
    from currigen import _interrupt

    try:
        summary = action()
        _interrupt.check()  # a Ctrl-C swallowed by a finaliser during the last stage
    except RunDirectoryError as exc:
        raise CommandError(str(exc), USAGE) from None
    except (TeacherError, CurriculumStopped) as exc:
        raise CommandError(str(exc), RUNTIME) from None
    except KeyboardInterrupt:
        progress.stop()
        click.echo(f"\n{_interrupted_message(out_dir)}", err=True)
        raise SystemExit(INTERRUPTED) from None
    except Exception as exc:
        if os.environ.get("CURRIGEN_DEBUG"):
            raise
        hint = ""
        if (out_dir / "summary.json").exists():
            hint = f"\nfinished stages are kept; continue with: currigen resume {out_dir}"
        kind = "" if isinstance(exc, (OSError, ValueError)) else f"{type(exc).__name__}: "
        more = "" if kind == "" else "\n(set CURRIGEN_DEBUG=1 to see the traceback)"
        raise click.ClickException(f"{kind}{exc}{hint}{more}") from None
    finally:
        progress.stop()
    # The results go to stdout; the progress lines went to stderr.
    out = console()
    out.print(summary_table(summary))
    out.print(totals_line(summary, elapsed_s=progress.elapsed_s, first_stage=progress.first_stage))
    if report:
        _write_report(out_dir, quiet=progress.quiet)
    click.echo(str(out_dir))


def _already_complete(out_dir: Path) -> bool:
    """Whether ``out_dir`` holds this very run, complete; if so, say that nothing runs."""
    summary = RunDirectory(out_dir).read_summary()
    if summary is None or summary.status != "complete":
        return False
    click.echo(complete_message(out_dir, summary, verb="run"))
    click.echo(totals_line(summary))
    return True


def _interrupted_message(out_dir: Path) -> str:
    summary = RunDirectory(out_dir).summary_path
    try:
        complete = summary.exists() and '"complete"' in summary.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError):
        complete = False
    if complete:  # it came after the last stage: nothing to resume
        return (
            f"interrupted; the run in {out_dir} is complete. Write its report with: "
            f"currigen report {out_dir}"
        )
    return f"interrupted; finished stages are kept. Continue with: currigen resume {out_dir}"


def _write_report(out_dir: Path, *, quiet: bool = False) -> None:
    """Writes ``report.html``; a failure here must not hide the finished run."""
    from currigen import _interrupt

    try:
        _interrupt.check()
        from currigen.report import write_report

        if not quiet:
            click.echo("writing the report ...", err=True)
        click.echo(f"report: {write_report(out_dir)}")
        _interrupt.check()
    except KeyboardInterrupt:
        click.echo(f"\n{_interrupted_message(out_dir)}", err=True)
        raise SystemExit(INTERRUPTED) from None
    except Exception as exc:  # the run itself is complete and safe on disk
        click.echo(f"no report ({exc}); try: currigen report {out_dir}", err=True)


@click.command(cls=_RunCommand, epilog=_COLUMNS_HELP)
@option_groups(teaching=TeacherFlags, llm=ProviderFlags, schedule=ScheduleFlags, output=OutputFlags)
def run(
    teaching: TeacherFlags, llm: ProviderFlags, schedule: ScheduleFlags, output: OutputFlags
) -> None:
    """Run a curriculum: a teacher proposes cases, MAP-Elites trains on them stage by stage.

    The cases are arenas of the navigation domain unless --domain names another. With only
    --out it runs the offline procedural teacher. The run directory gets the transcript, one
    folder per stage, summary.json, best.json and report.html.

    Progress goes to stderr: stage k of n, elapsed time and ETA, and for teachers that talk to
    a model the tokens, cost and latency of every reply. The table of results and a totals
    line go to stdout.
    """
    out_dir = output.out_dir
    try:
        config, settings = _run_config(teaching, llm, schedule)
        config = config.model_copy(update={"select": output.select})
        if output.dry_run:
            from currigen.estimate import print_run_estimate

            _check_before_start(config)  # a dry run reports what a real one would stop on

            print_run_estimate(config)
            return
        if out_dir is None:
            raise click.UsageError("Missing option '--out' / '-o' (the run directory).")
        if RunDirectory(out_dir).check(config) and _already_complete(out_dir):
            return
        if settings is not None:
            _check_key(settings, config.teacher)
    except ValidationError as exc:
        raise _config_error(exc) from None
    except (TeacherError, RunDirectoryError) as exc:
        raise CommandError(str(exc), USAGE) from None
    _check_before_start(config)
    progress = RunProgress(config, quiet=output.quiet)
    estimate = _recorded_estimate(config)
    _execute(
        lambda: run_curriculum(config, out_dir, progress=progress, estimate=estimate),
        out_dir,
        progress,
        not output.no_report,
    )


def _run_config(
    teaching: TeacherFlags, llm: ProviderFlags, schedule: ScheduleFlags
) -> tuple[RunConfig, dict | None]:
    """The run's configuration from the flags, and the provider settings it holds (if any)."""
    spec, options, settings = teacher_config(teaching, llm)
    test_cases = [absolute(t) if t.startswith("run:") else t for t in schedule.test_arenas]
    config = RunConfig(
        teacher=spec,
        teacher_options=options,
        feedback=teaching.feedback,
        image_size=schedule.image_size,
        pictures=schedule.pictures,
        stages=schedule.stages,
        evaluations=schedule.evals,
        seed=schedule.seed,
        domain=schedule.domain,
        test_cases=test_cases,
        administration=schedule.administration,
        batch_evaluations=schedule.batch_evals,
        repair_tries=schedule.repair_tries,
        repair_fallback=schedule.on_invalid,
        optimizer={} if schedule.profile is None else {"profile": schedule.profile},
    )
    return config, settings


def _recorded_estimate(config: RunConfig) -> dict | None:
    """The estimate kept in summary.json beside the actual usage (LLM teachers only)."""
    from currigen.estimate import estimate_for_summary

    return estimate_for_summary(config)


@click.command(epilog=_COLUMNS_HELP)
@click.argument("run_dir", type=click.Path(path_type=Path, exists=True, file_okay=False))
@click.option("--quiet", "-q", is_flag=True, help="No live progress; only the final table.")
@click.option("--no-report", is_flag=True, help="Do not write RUN_DIR/report.html at the end.")
@click.option(
    "--select",
    type=click.Choice(["train", "validation"]),
    default=None,
    help=SELECT_HELP + " Default: the run's recorded choice; a complete run switches at once.",
)
def resume(run_dir: Path, quiet: bool, no_report: bool, select: str | None) -> None:
    """Continue the run in RUN_DIR after its last completed stage.

    Recorded teacher answers are reused. A complete run is left untouched: resume says so and
    what to run instead (with --select, its best.json is rewritten to hold that policy).
    """
    from currigen.curriculum._reselect import change_selection

    rd = RunDirectory(run_dir)
    try:
        config = rd.load_config()
        summary = rd.read_summary()
        if select is not None:
            config = change_selection(rd, select)
    except (RunDirectoryError, ValueError) as exc:
        raise CommandError(str(exc), USAGE) from None
    if summary is not None and summary.status == "complete":
        if select is not None:
            which = "s_v (best_validated.json)" if select == "validation" else "s*"
            click.echo(f"{rd.best_path} now holds {which}")
            return
        click.echo(complete_message(run_dir, summary))
        click.echo(totals_line(summary))
        return
    progress = RunProgress(config, quiet=quiet)
    _execute(lambda: resume_run(run_dir, progress=progress), run_dir, progress, not no_report)
