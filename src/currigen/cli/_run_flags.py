"""The options of ``currigen run``, in four groups (see :mod:`currigen.cli._groups`).

:class:`TeacherFlags` says who designs the curriculum, :class:`ProviderFlags` how an LLM
teacher reaches its model, :class:`ScheduleFlags` what the run trains and how, and
:class:`OutputFlags` where the results go. A new option is one field in one of them.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import click

from currigen.cli._common import PROFILE_HELP
from currigen.cli._groups import flag
from currigen.curriculum._config import (
    MAX_BATCH_EVALUATIONS,
    MAX_EVALUATIONS,
    MAX_SEED,
    MAX_STAGES,
)
from currigen.curriculum._protocols import FEEDBACK_HELP, FEEDBACK_MODALITIES

SELECT_HELP = (
    "Which policy DIR/best.json holds: train, s* (best on the training cases, the paper's), "
    "or validation, s_v (best on a selection bag the domain draws, never a test case). Both "
    "are kept: s_v is always in best_validated.json."
)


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
        "procedural (offline). `--teacher manual --help` explains the copy-and-paste loop."
    )


def _prices(ctx: click.Context, param: click.Parameter, value: str | None) -> dict | None:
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


@dataclass(frozen=True)
class TeacherFlags:
    """Who designs the curriculum, and what it is sent."""

    teacher: str | None = flag(
        "--teacher",
        "-t",
        default=None,
        metavar="SPEC",
        is_eager=True,  # read before --help, so `--teacher manual --help` shows the guide
        help=_teacher_help(),
    )
    feedback: str = flag(
        "--feedback",
        type=click.Choice(FEEDBACK_MODALITIES),
        default="npb",
        show_default=True,
        help=FEEDBACK_HELP,
    )
    teacher_option: tuple[str, ...] = flag(
        "--teacher-option",
        multiple=True,
        metavar="KEY=VALUE",
        help="An option of the teacher, e.g. candidates=6 for hybrid, validation_size=0 for "
        "procedural (repeatable; a value starting with { or [ is JSON). Unknown options are "
        "refused with the list of the teacher's own.",
    )
    prompt: str | None = flag(
        "--prompt",
        default=None,
        metavar="paper|guided|DIR",
        help="Prompt preset of the llm, llm-static, hybrid and manual teachers: paper (default: "
        "the paper's prompts, nothing added), guided (richer: curriculum length, robot details, "
        "advice), or a folder of your own templates (see docs/prompts.md). Teacher option "
        "prompt.",
    )
    manual_timeout: float | None = flag(
        "--manual-timeout",
        default=None,
        type=click.FloatRange(0, min_open=True),
        metavar="SECONDS",
        help="manual teacher: how long to wait for one pasted or saved reply (default 6 h). "
        "Teacher option timeout_s.",
    )
    candidates: int | None = flag(
        "--candidates",
        default=None,
        type=click.IntRange(2, 16),
        metavar="K",
        help="hybrid teacher: candidates the LLM proposes per answer, screened on the live "
        "archive (default 4). Teacher option candidates.",
    )

    #: The flags that are sugar for a teacher option: option -> flag.
    SUGAR = {"prompt": "--prompt", "timeout_s": "--manual-timeout", "candidates": "--candidates"}

    def sugar(self) -> dict:
        """The teacher options the sugar flags give."""
        given = {
            "prompt": self.prompt,
            "timeout_s": self.manual_timeout,
            "candidates": self.candidates,
        }
        return {k: v for k, v in given.items() if v is not None}


@dataclass(frozen=True)
class ProviderFlags:
    """How a teacher that talks to a language model reaches it."""

    provider: str | None = flag(
        "--provider",
        type=_Registered("provider", _providers),
        default=None,
        help="LLM provider (openai covers any OpenAI-compatible endpoint).",
    )
    model: str | None = flag(
        "--model",
        default=None,
        help="Model name (default for the anthropic provider: claude-sonnet-4-5, the paper's).",
    )
    base_url: str | None = flag(
        "--base-url",
        default=None,
        metavar="URL",
        help="Endpoint of the provider's API. Anthropic format: the server root WITHOUT /v1 "
        "(e.g. http://127.0.0.1:8000; the SDK adds /v1/messages). OpenAI-compatible "
        "(--provider openai): up to and including /v1 (Ollama: http://localhost:11434/v1; "
        "vLLM: http://localhost:8000/v1); such a local server needs no key.",
    )
    api_key_env: str | None = flag(
        "--api-key-env",
        default=None,
        metavar="VAR",
        help="Environment variable that holds the API key (default ANTHROPIC_API_KEY or "
        "OPENAI_API_KEY).",
    )
    thinking_budget: int | None = flag(
        "--thinking-budget",
        default=None,
        type=click.IntRange(1024),
        metavar="TOKENS",
        help="Anthropic extended thinking with this budget (>= 1024, < --max-tokens; the "
        "paper used extended thinking). The thinking text is kept in the transcript and the "
        "report.",
    )
    temperature: float | None = flag(
        "--temperature",
        default=None,
        type=click.FloatRange(0, 2),
        help="Sampling temperature (default: the server's; extended thinking needs it unset or 1).",
    )
    max_tokens: int | None = flag(
        "--max-tokens",
        default=None,
        type=click.IntRange(1),
        metavar="TOKENS",
        help="Output token limit per answer, thinking included (default 4096).",
    )
    token_limit_field: str | None = flag(
        "--token-limit-field",
        default=None,
        type=click.Choice(["max_tokens", "max_completion_tokens"]),
        help="openai: the request field that carries --max-tokens; OpenAI's reasoning models "
        "(o-series, gpt-5) need max_completion_tokens (default max_tokens, which every "
        "OpenAI-compatible server takes).",
    )
    timeout: float | None = flag(
        "--timeout",
        default=None,
        type=click.FloatRange(0, min_open=True),
        metavar="SECONDS",
        help="Per-request timeout of the LLM API (default 120).",
    )
    prices: dict | None = flag(
        "--prices",
        default=None,
        metavar="IN,OUT",
        callback=_prices,
        help="USD per million input and output tokens, for a model the price table does not "
        "know or when prices changed (e.g. 3,15; the table: list prices as of 2025-10).",
    )

    provider_option: tuple[str, ...] = flag(
        "--provider-option",
        multiple=True,
        metavar="KEY=VALUE",
        help="Any other provider setting, e.g. max_retries=2 or a provider's own option "
        "(repeatable; docs/options.md lists them).",
    )

    def options(self) -> dict:
        """The provider's options given on the command line (None where not given)."""
        return {
            "thinking_budget": self.thinking_budget,
            "temperature": self.temperature,
            "max_tokens": self.max_tokens,
            "token_limit_field": self.token_limit_field,
            "timeout": self.timeout,
            "prices": self.prices,
        }


@dataclass(frozen=True)
class ScheduleFlags:
    """What the run trains on, for how long, and how it treats invalid cases."""

    image_size: int | None = flag(
        "--image-size",
        default=None,
        type=click.IntRange(640, 8192),
        metavar="PX",
        help="Longest side of the feedback images in pixels, for providers that bill images by "
        "their pixels (panels shrink, text keeps its size). Default: 1200 px wide sheets.",
    )
    pictures: str = flag(
        "--pictures",
        type=click.Choice(["all", "sent"]),
        default="all",
        show_default=True,
        help="Stage pictures drawn during the run: all (progression, behaviour and test "
        "sheets of every stage), or only those the teacher is sent; the report draws the rest "
        "from the saved stages (with --no-report, `currigen report DIR` does it later). No "
        "number changes.",
    )
    stages: int = flag(
        "--stages",
        default=8,
        show_default=True,
        type=click.IntRange(1, MAX_STAGES),
        help="Stages (= cases).",
    )
    evals: int = flag(
        "--evals",
        default=10_000,
        show_default=True,
        type=click.IntRange(1, MAX_EVALUATIONS),
        help="Fitness evaluations per stage.",
    )
    seed: int = flag(
        "--seed", default=0, show_default=True, type=click.IntRange(0, MAX_SEED), help="Run seed."
    )
    domain: str = flag(
        "--domain",
        type=_Registered("domain", _domains),
        default="navigation",
        show_default=True,
        help="The problem the curriculum is for (installed packages may add domains).",
    )
    profile: str | None = flag(
        "--profile",
        default=None,
        metavar="NAME",
        help=PROFILE_HELP + " Recorded as the optimizer option 'profile' when given.",
    )
    test_arenas: tuple[str, ...] = flag(
        "--test-arenas",
        "--test-cases",
        multiple=True,
        default=("builtin:test",),
        show_default=True,
        metavar="FILE",
        help="Held-out cases for the test metrics (never shown to the teacher): an arena file, "
        "builtin:NAME or run:DIR (the curriculum of a finished run). Repeat it for several "
        "sets: each is scored on its own, then all are pooled.",
    )
    administration: str = flag(
        "--administration",
        type=click.Choice(["progressive", "batch"]),
        default="progressive",
        show_default=True,
        help="batch: one stage on the whole (fixed) curriculum.",
    )
    batch_evals: int | None = flag(
        "--batch-evals",
        default=None,
        type=click.IntRange(1, MAX_BATCH_EVALUATIONS),
        help="Budget of the batch stage (default: as many episodes as progressive).",
    )
    repair_tries: int = flag(
        "--repair-tries",
        default=2,
        show_default=True,
        type=click.IntRange(0, 10),
        help="Times an invalid case goes back to the teacher.",
    )
    on_invalid: str = flag(
        "--on-invalid",
        type=click.Choice(["repair", "stop"]),
        default="repair",
        show_default=True,
        help="After the tries: repair the case minimally, or stop.",
    )


@dataclass(frozen=True)
class OutputFlags:
    """Where the run goes, and what is shown and written besides the records."""

    dry_run: bool = flag(
        "--dry-run",
        is_flag=True,
        help="Print the estimated LLM requests, tokens, cost, optimizer episodes and wall "
        "time, then stop: nothing is called, no run directory is written, no key is needed.",
    )
    out_dir: Path | None = flag(
        "--out",
        "-o",
        default=None,
        type=click.Path(path_type=Path),
        help="Run directory (new or empty); needed unless --dry-run.",
    )
    quiet: bool = flag(
        "--quiet", "-q", is_flag=True, help="No live progress; only the final table."
    )
    no_report: bool = flag(
        "--no-report", is_flag=True, help="Do not write DIR/report.html at the end."
    )
    select: str = flag(
        "--select",
        type=click.Choice(["train", "validation"]),
        default="train",
        show_default=True,
        help=SELECT_HELP,
    )
