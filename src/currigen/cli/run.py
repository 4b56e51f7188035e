"""``currigen run`` and ``currigen resume``: a curriculum run with live progress.

Every expected failure (a bad flag, an unusable directory, a teacher that cannot start) ends
with a one-line message and a non-zero exit code, never a traceback. An interrupted run keeps
every finished stage; ``currigen resume DIR`` continues it.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from pathlib import Path

import click
from pydantic import ValidationError

from currigen.cli import _columns as col
from currigen.cli._common import console
from currigen.cli._errors import RUNTIME, USAGE, CommandError
from currigen.cli._progress import RunProgress
from currigen.cli._run_summary import complete_message, summary_table, totals_line
from currigen.curriculum import (
    CurriculumStopped,
    RunConfig,
    RunDirectoryError,
    TeacherError,
    resume_run,
    run_curriculum,
)
from currigen.curriculum._protocols import FEEDBACK_HELP, FEEDBACK_MODALITIES
from currigen.curriculum._rundir import RunDirectory


def _config_error(exc: ValidationError) -> click.ClickException:
    parts = []
    for err in exc.errors():
        field = ".".join(str(p) for p in err["loc"]) or "config"
        parts.append(f"{field}: {err['msg']}")
    return CommandError("invalid run settings: " + "; ".join(parts), USAGE)


def _provider(provider, model, base_url, api_key_env, options: dict) -> dict | None:
    """``RunConfig.provider`` from the provider flags (None when no provider flag is given).

    --model, --base-url and --api-key-env belong to a named provider; the options
    (--thinking-budget, ...) alone mean the default provider and the paper's model.
    """
    if provider is None:
        if model or base_url or api_key_env:
            raise click.UsageError("--model, --base-url and --api-key-env need --provider")
        given = {k: v for k, v in options.items() if v is not None}
        return given or None  # completed by _llm_settings once the teacher is known
    if not model:
        raise click.UsageError(f"--provider {provider} needs --model NAME")
    return {"provider": provider, "model": model, "base_url": base_url,
            "api_key_env": api_key_env, **options}  # fmt: skip


def _llm_settings(raw: dict | None, spec: str) -> dict | None:
    """The provider settings of an LLM teacher (anthropic and the paper's model by default);
    provider flags for a teacher that calls no model are an error."""
    from currigen.llm import DEFAULT_PROVIDER, PAPER_MODEL, option_fields
    from currigen.teachers import teacher_uses_llm

    if not teacher_uses_llm(spec):
        if raw is not None:
            raise click.UsageError(
                f"the provider flags (--provider, --model, --base-url, --thinking-budget, ...) "
                f"apply to the teachers that call a language model, not to {spec!r}"
            )
        return None
    raw = dict(raw or {})
    if raw.get("provider") is None:
        raw["provider"], raw["model"] = DEFAULT_PROVIDER, PAPER_MODEL
    fixed = {k: raw.pop(k, None) for k in ("provider", "model", "base_url", "api_key_env")}
    settings = {k: v for k, v in fixed.items() if v is not None}
    return {**settings, **option_fields(**raw)}


def _prices(value: str | None) -> dict | None:
    """``--prices IN,OUT`` as ``ProviderSettings.prices``."""
    if value is None:
        return None
    try:
        price_in, price_out = (float(x) for x in value.split(","))
    except ValueError:
        raise click.BadParameter(
            f"{value!r} is not IN,OUT (USD per million input and output tokens, e.g. 3,15)",
            param_hint="'--prices'",
        ) from None
    return {"input": price_in, "output": price_out}


def _validated(provider: dict):
    """``ProviderSettings`` of ``provider``, or an error naming every problem."""
    from currigen.llm import ProviderSettings

    try:
        return ProviderSettings(**provider)
    except ValidationError as exc:
        problems = "; ".join(e["msg"].removeprefix("Value error, ") for e in exc.errors())
        raise click.ClickException(f"invalid provider settings: {problems}") from None


def _check_key(provider: dict, spec: str) -> None:
    """Fail now, before any optimizer work, when the model cannot be reached for want of a key."""
    from currigen.llm import MissingAPIKey, ProviderSettings, resolve_api_key

    settings: ProviderSettings = _validated(provider)
    try:
        resolve_api_key(settings)
    except MissingAPIKey:
        var = settings.key_env_var
        raise click.ClickException(
            f"the {spec!r} teacher calls the {settings.provider} model {settings.model!r}, but "
            f"the environment variable {var} is unset or empty. Set it (export {var}=...), "
            "name another variable with --api-key-env, or talk to a local OpenAI-compatible "
            "server with --provider openai --base-url http://localhost:11434/v1 --model NAME. "
            "--dry-run estimates the cost without a key."
        ) from None


def _prompt(prompt: str | None, spec: str) -> str | None:
    """``RunConfig.prompt``: a preset name, or a template folder as an absolute path."""
    from currigen.teachers._presets import BUILTIN_PRESETS, PROMPTED_TEACHERS

    name = spec.split(":", 1)[0]
    if prompt is None:
        return None
    if name not in PROMPTED_TEACHERS:
        raise click.UsageError(
            f"--prompt applies to the teachers that talk to a language model "
            f"({', '.join(sorted(PROMPTED_TEACHERS))}), not to {name!r}"
        )

    if prompt in BUILTIN_PRESETS:
        return prompt
    # Absolute, so that `currigen resume` works from any directory.
    return str(Path(prompt).expanduser().resolve())


_COLUMNS_HELP = col.help_epilog(
    col.MEAN_FINAL_DISTANCE, col.F_TRAIN, col.F_TEST, col.ARCHIVE_BEST_TEST, col.F
)


class _RunCommand(click.Command):
    """``run --teacher manual --help`` adds the step-by-step guide of the manual teacher."""

    def format_epilog(self, ctx: click.Context, formatter: click.HelpFormatter) -> None:
        super().format_epilog(ctx, formatter)
        if str(ctx.params.get("teacher") or "").split(":", 1)[0] == "manual":
            from currigen.teachers.manual import GUIDE

            formatter.write_paragraph()
            formatter.write_text(GUIDE)


def _teacher_spec(teacher: str | None, provider: dict | None) -> str:
    if teacher is None:
        return "llm" if provider else "procedural"
    from currigen.teachers import check_spec, split_spec

    plugin = check_spec(teacher)
    name, arg = split_spec(teacher)
    if plugin.path_argument and arg:
        # Absolute, so that `currigen resume` works from any directory.
        return f"{name}:{_absolute(arg)}"
    return teacher


def _absolute(spec: str) -> str:
    """A path, or the folder of a ``run:DIR`` spec, made absolute."""
    from currigen.curriculum import RUN_PREFIX, run_dir_of

    prefix = RUN_PREFIX if spec.startswith(RUN_PREFIX) else ""
    return prefix + str(Path(run_dir_of(spec)).expanduser().resolve())


class _Registered(click.ParamType):
    """A name from one of the registries: checked when parsed, listed lazily in ``--help``."""

    def __init__(self, kind: str, names: Callable[[], list[str]]) -> None:
        self.kind, self._names = kind, names
        self.name = kind

    def get_metavar(self, param: click.Parameter, ctx: click.Context | None = None) -> str:
        return "[" + "|".join(self._names()) + "]"

    def convert(self, value, param, ctx):
        names = self._names()
        if value not in names:
            self.fail(
                f"unknown {self.kind} {value!r}; choose one of: {', '.join(names)}", param, ctx
            )
        return value


def _providers() -> list[str]:
    from currigen.llm import available_providers

    return available_providers()


def _domains() -> list[str]:
    from currigen.domains import available_domains

    return available_domains()


def _teacher_help() -> str:
    from currigen.teachers._registry import _names, teacher_plugin

    names = []
    for name in _names():
        plugin = teacher_plugin(name)
        names.append(f"{name}:ARG" if plugin and plugin.argument == "required" else name)
    return (
        f"Teacher: {', '.join(names)}. Default: llm if a provider flag is given, else "
        "procedural (offline)."
    )


def _check_before_start(config: RunConfig) -> None:
    """Teacher files, test cases and optimizer options are checked before the run directory
    is made, so a typo costs no run and gets one listing of every problem."""
    from currigen.experiments._campaign_check import listing, run_config_problems

    problems = run_config_problems(config)
    if problems:
        raise CommandError(listing("currigen run", problems, what="cannot start"), USAGE)


def _execute(action, out_dir: Path, progress: RunProgress, report: bool = True) -> None:
    try:
        summary = action()
    except RunDirectoryError as exc:
        raise CommandError(str(exc), USAGE) from None
    except (TeacherError, CurriculumStopped) as exc:
        raise CommandError(str(exc), RUNTIME) from None
    except KeyboardInterrupt:
        progress.stop()
        click.echo(f"\ninterrupted; continue with: currigen resume {out_dir}", err=True)
        raise SystemExit(130) from None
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
    out.print(totals_line(summary, elapsed_s=progress.elapsed_s))
    if report:
        _write_report(out_dir)
    click.echo(str(out_dir))


def _write_report(out_dir: Path) -> None:
    """Writes ``report.html``; a failure here must not hide the finished run."""
    try:
        from currigen.report import write_report

        click.echo(f"report: {write_report(out_dir)}")
    except Exception as exc:  # the run itself is complete and safe on disk
        click.echo(f"no report ({exc}); try: currigen report {out_dir}", err=True)


@click.command(cls=_RunCommand, epilog=_COLUMNS_HELP)
@click.option(
    "--teacher",
    "-t",
    default=None,
    metavar="SPEC",
    is_eager=True,  # read before --help, so `--teacher manual --help` shows the manual guide
    help=_teacher_help() + " `--teacher manual --help` explains the copy-and-paste loop.",
)
@click.option(
    "--feedback",
    type=click.Choice(FEEDBACK_MODALITIES),
    default="npb",
    show_default=True,
    help=FEEDBACK_HELP,
)
@click.option(
    "--prompt",
    default=None,
    metavar="paper|guided|DIR",
    help="Prompt preset of the llm, llm-static and manual teachers: paper (default: the "
    "paper's prompts, nothing added), guided (richer: curriculum length, robot details, "
    "advice), or a folder of your own templates (see docs/prompts.md).",
)
@click.option(
    "--provider",
    type=_Registered("provider", _providers),
    default=None,
    help="LLM provider (openai covers any OpenAI-compatible endpoint).",
)
@click.option(
    "--model",
    default=None,
    help="Model name (default for the anthropic provider: claude-sonnet-4-5, the paper's).",
)
@click.option(
    "--base-url",
    default=None,
    metavar="URL",
    help="Endpoint of the provider's API. Anthropic format: the server root WITHOUT /v1 "
    "(e.g. http://127.0.0.1:8000; the SDK adds /v1/messages). OpenAI-compatible (--provider "
    "openai): up to and including /v1 (Ollama: http://localhost:11434/v1; vLLM: "
    "http://localhost:8000/v1); such a local server needs no key.",
)
@click.option(
    "--api-key-env",
    default=None,
    metavar="VAR",
    help="Environment variable that holds the API key (default ANTHROPIC_API_KEY or "
    "OPENAI_API_KEY).",
)
@click.option(
    "--thinking-budget",
    default=None,
    type=click.IntRange(1024),
    metavar="TOKENS",
    help="Anthropic extended thinking with this budget (>= 1024, < --max-tokens; the paper "
    "used extended thinking). The thinking text is kept in the transcript and the report.",
)
@click.option(
    "--temperature",
    default=None,
    type=click.FloatRange(0, 2),
    help="Sampling temperature (default: the server's; extended thinking needs it unset or 1).",
)
@click.option(
    "--max-tokens",
    default=None,
    type=click.IntRange(1),
    metavar="TOKENS",
    help="Output token limit per answer, thinking included (default 4096).",
)
@click.option(
    "--token-limit-field",
    default=None,
    type=click.Choice(["max_tokens", "max_completion_tokens"]),
    help="openai: the request field that carries --max-tokens; OpenAI's reasoning models "
    "(o-series, gpt-5) need max_completion_tokens (default max_tokens, which every "
    "OpenAI-compatible server takes).",
)
@click.option(
    "--timeout",
    default=None,
    type=click.FloatRange(0, min_open=True),
    metavar="SECONDS",
    help="Per-request timeout of the LLM API (default 120).",
)
@click.option(
    "--prices",
    default=None,
    metavar="IN,OUT",
    callback=lambda ctx, param, value: _prices(value),
    help="USD per million input and output tokens, for a model the price table does not know "
    "or when prices changed (e.g. 3,15; the table: list prices as of 2025-10).",
)
@click.option(
    "--manual-timeout",
    default=None,
    type=click.FloatRange(0, min_open=True),
    metavar="SECONDS",
    help="manual teacher: how long to wait for one pasted or saved reply (default 6 h).",
)
@click.option(
    "--dry-run",
    is_flag=True,
    help="Print the estimated LLM requests, tokens, cost, optimizer episodes and wall time, "
    "then stop: nothing is called, no run directory is written, no key is needed.",
)
@click.option(
    "--image-size",
    default=None,
    type=click.IntRange(640, 8192),
    metavar="PX",
    help="Longest side of the feedback images in pixels, for providers that bill images by "
    "their pixels (panels shrink, text keeps its size). Default: 1200 px wide sheets.",
)
@click.option(
    "--pictures",
    type=click.Choice(["all", "sent"]),
    default="all",
    show_default=True,
    help="Stage pictures drawn during the run: all (progression, behaviour and test sheets "
    "of every stage), or only those the teacher is sent; the report draws the rest from the "
    "saved stages (with --no-report, `currigen report DIR` does it later). No number changes.",
)
@click.option(
    "--candidates",
    default=None,
    type=click.IntRange(2, 16),
    metavar="K",
    help="hybrid teacher: candidates the LLM proposes per answer, screened on the live "
    "archive (default 4).",
)
@click.option("--stages", default=8, show_default=True, type=int, help="Stages (= cases).")
@click.option(
    "--evals", default=10_000, show_default=True, type=int, help="Fitness evaluations per stage."
)
@click.option("--seed", default=0, show_default=True, type=int, help="Run seed.")
@click.option(
    "--domain",
    type=_Registered("domain", _domains),
    default="navigation",
    show_default=True,
    help="The problem the curriculum is for (installed packages may add domains).",
)
@click.option(
    "--test-arenas",
    "--test-cases",
    "test_arenas",
    default="builtin:test",
    show_default=True,
    metavar="FILE",
    help="Held-out cases for the test metrics (never shown to the teacher): an arena file, "
    "builtin:NAME or run:DIR (the curriculum of a finished run).",
)
@click.option(
    "--administration",
    type=click.Choice(["progressive", "batch"]),
    default="progressive",
    show_default=True,
    help="batch: one stage on the whole (fixed) curriculum.",
)
@click.option(
    "--batch-evals",
    default=None,
    type=int,
    help="Budget of the batch stage (default: as many episodes as progressive).",
)
@click.option(
    "--repair-tries",
    default=2,
    show_default=True,
    type=int,
    help="Times an invalid case goes back to the teacher.",
)
@click.option(
    "--on-invalid",
    type=click.Choice(["repair", "stop"]),
    default="repair",
    show_default=True,
    help="After the tries: repair the case minimally, or stop.",
)
@click.option(
    "--out",
    "-o",
    "out_dir",
    default=None,
    type=click.Path(path_type=Path),
    help="Run directory (new or empty); needed unless --dry-run.",
)
@click.option("--quiet", "-q", is_flag=True, help="No live progress; only the final table.")
@click.option("--no-report", is_flag=True, help="Do not write DIR/report.html at the end.")
def run(teacher, feedback, prompt, provider, model, base_url, api_key_env, thinking_budget,
        temperature, max_tokens, token_limit_field, timeout, prices, manual_timeout, dry_run,
        image_size, pictures, candidates, stages, evals, seed, domain, test_arenas,
        administration, batch_evals, repair_tries, on_invalid, out_dir, quiet,
        no_report) -> None:  # fmt: skip
    """Run a curriculum: a teacher proposes cases, MAP-Elites trains on them stage by stage.

    The cases are arenas of the navigation domain unless --domain names another. With only
    --out it runs the offline procedural teacher. The run directory gets the transcript, one
    folder per stage, summary.json, best.json and report.html.

    Progress goes to stderr: stage k of n, elapsed time and ETA, and for teachers that talk to
    a model the tokens, cost and latency of every reply. The table of results and a totals
    line go to stdout.
    """
    options = {"thinking_budget": thinking_budget, "temperature": temperature,
               "max_tokens": max_tokens, "token_limit_field": token_limit_field,
               "timeout": timeout, "prices": prices}  # fmt: skip
    raw = _provider(provider, model, base_url, api_key_env, options)
    try:
        spec = _teacher_spec(teacher, raw)
        settings = _llm_settings(raw, spec)
        preset = _prompt(prompt, spec)
        if manual_timeout is not None and spec.split(":", 1)[0] != "manual":
            raise click.UsageError("--manual-timeout applies to --teacher manual only")
        config = RunConfig(
            teacher=spec,
            feedback=feedback,
            provider=settings,
            manual_timeout_s=manual_timeout,
            **({"prompt": preset} if preset else {}),
            image_size=image_size,
            pictures=pictures,
            candidates=candidates,
            stages=stages,
            evaluations=evals,
            seed=seed,
            domain=domain,
            test_cases=_absolute(test_arenas) if test_arenas.startswith("run:") else test_arenas,
            administration=administration,
            batch_evaluations=batch_evals,
            repair_tries=repair_tries,
            repair_fallback=on_invalid,
        )
        if settings is not None:
            _validated(settings)  # a bad combination fails here, not in the teacher
        if dry_run:
            from currigen.estimate import print_run_estimate

            _check_before_start(config)  # a dry run reports what a real one would stop on

            print_run_estimate(config)
            return
        if out_dir is None:
            raise click.UsageError("Missing option '--out' / '-o' (the run directory).")
        RunDirectory(out_dir).check(config)
        if settings is not None:
            _check_key(settings, spec)
    except ValidationError as exc:
        raise _config_error(exc) from None
    except (TeacherError, RunDirectoryError) as exc:
        raise CommandError(str(exc), USAGE) from None
    _check_before_start(config)
    progress = RunProgress(config, quiet=quiet)
    estimate = _recorded_estimate(config)
    _execute(
        lambda: run_curriculum(config, out_dir, progress=progress, estimate=estimate),
        out_dir,
        progress,
        not no_report,
    )


def _recorded_estimate(config: RunConfig) -> dict | None:
    """The estimate kept in summary.json beside the actual usage (LLM teachers only)."""
    from currigen.estimate import estimate_for_summary

    return estimate_for_summary(config)


@click.command(epilog=_COLUMNS_HELP)
@click.argument("run_dir", type=click.Path(path_type=Path, exists=True, file_okay=False))
@click.option("--quiet", "-q", is_flag=True, help="No live progress; only the final table.")
@click.option("--no-report", is_flag=True, help="Do not write RUN_DIR/report.html at the end.")
def resume(run_dir: Path, quiet: bool, no_report: bool) -> None:
    """Continue the run in RUN_DIR after its last completed stage.

    Recorded teacher answers are reused. A complete run is left untouched: resume says so and
    what to run instead.
    """
    rd = RunDirectory(run_dir)
    try:
        config = rd.load_config()
        summary = rd.read_summary()
    except (RunDirectoryError, ValueError) as exc:
        raise CommandError(str(exc), USAGE) from None
    if summary is not None and summary.status == "complete":
        click.echo(complete_message(run_dir, summary))
        click.echo(totals_line(summary))
        return
    progress = RunProgress(config, quiet=quiet)
    _execute(lambda: resume_run(run_dir, progress=progress), run_dir, progress, not no_report)
