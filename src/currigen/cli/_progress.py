"""Live progress of a curriculum run in the terminal: stage k of n, elapsed time, ETA, tokens.

Two audiences, one stream of lines. Every event worth keeping (a case chosen, a model's reply,
a stage finished) is printed as a plain line, so a CI log or a pipe reads like a diary. In a
terminal a live line at the bottom adds a spinner and a bar: the optimizer's evaluations, or
the wait for the teacher's answer, with the run's elapsed time and ETA. ``quiet`` prints
nothing. Everything goes to stderr; the results (the table) go to stdout.

The ETA comes from the stages timed in this process (:mod:`currigen.cli._eta`), so a resumed
run is not credited with the stages it already had.
"""

from __future__ import annotations

import textwrap
import time
from collections.abc import Callable, Sequence
from pathlib import Path

from rich.console import Console
from rich.markup import escape
from rich.progress import BarColumn, Progress, ProgressColumn, SpinnerColumn, Task, TextColumn
from rich.table import Column
from rich.text import Text

from currigen._clock import clock
from currigen.cli import _columns as col
from currigen.cli._eta import RunEta
from currigen.curriculum import CaseProposal, NullProgress, RunConfig, StageRecord, Usage, set_specs

_REASONING_CHARS = 240


def _asks_a_person(name: str) -> bool:
    from currigen.teachers import teacher_plugin

    plugin = teacher_plugin(name)
    return plugin is not None and plugin.asks_a_person


def usage_text(usage: Usage) -> str:
    """``1,234 input + 56 output tokens, $0.0123`` (the cost only when it is known)."""
    text = f"{usage.input_tokens:,} input + {usage.output_tokens:,} output tokens"
    return text if usage.cost_usd is None else f"{text}, ${usage.cost_usd:.4f}"


def short_usage(usage: Usage) -> str:
    """``12.3k tokens, $0.041``: the live line's form of :func:`usage_text`."""
    n = usage.input_tokens + usage.output_tokens
    tokens = f"{n / 1000:.1f}k tokens" if n >= 1000 else f"{n} tokens"
    return tokens if usage.cost_usd is None else f"{tokens}, ${usage.cost_usd:.3f}"


class _LiveColumn(ProgressColumn):
    """Text computed when the line is drawn, so waits and clocks tick between events."""

    def __init__(self, render: Callable[[], str], style: str = ""):
        super().__init__()
        self._render, self._style = render, style

    def render(self, task: Task) -> Text:
        return Text(self._render(), style=self._style, no_wrap=True, overflow="ellipsis")


class RunProgress(NullProgress):
    """The progress sink of ``currigen run`` and ``currigen resume``.

    Args:
        config: The run's configuration (stages, budget, teacher).
        console: Where to write (stderr by default).
        quiet: Print nothing at all.
        live: Draw the live line; default: only when ``console`` is a terminal.
        now: Clock in seconds (tests pass a fake one).
    """

    def __init__(
        self,
        config: RunConfig,
        *,
        console: Console | None = None,
        quiet: bool = False,
        live: bool | None = None,
        now: Callable[[], float] = time.monotonic,
    ):
        self.config = config
        self._quality_label: str | None = None  # the domain's, asked for when first shown
        self.console = console or Console(stderr=True, highlight=False)
        self.quiet = quiet
        self.live = (self.console.is_terminal if live is None else live) and not quiet
        self.now = now
        self.n = config.stage_count
        batch = config.administration == "batch"
        self._bags = [config.stages] if batch else list(range(1, self.n + 1))
        self.eta = RunEta(self._bags)
        self.usage = Usage()
        self.replies = 0
        self._started_at: float | None = None
        self._asked_at: float | None = None
        self._bar = Progress(
            SpinnerColumn(),
            TextColumn("{task.description}"),
            # The bar takes what the texts leave of the terminal's width.
            BarColumn(bar_width=None, table_column=Column(ratio=1, min_width=8)),
            _LiveColumn(self._detail_text),
            _LiveColumn(self._clock_text, "progress.elapsed"),
            console=self.console,
            transient=True,
            expand=True,
            refresh_per_second=4,
        )
        self._task = self._bar.add_task("", total=None)
        self._detail = ""
        self._waiting_for = "teacher"
        self._showing = False

    # what is shown ------------------------------------------------------------------------
    @property
    def elapsed_s(self) -> float:
        return 0.0 if self._started_at is None else self.now() - self._started_at

    def eta_s(self) -> float | None:
        """Seconds left (see :mod:`currigen.cli._eta`); None before anything was timed."""
        return self.eta.seconds_left()

    def _clock_text(self) -> str:
        return f"· {clock(self.elapsed_s)} · ETA {clock(self.eta_s())}"

    def _detail_text(self) -> str:
        if self._asked_at is not None:
            waited = f"{self._waiting_for}, {self.now() - self._asked_at:.0f} s"
            return f"{waited} · {short_usage(self.usage)}" if self.replies else waited
        return self._detail

    def _stage(self, k: int) -> str:
        return f"stage {k} of {self.n}"

    def _say(self, text: str, *, style: str | None = None) -> None:
        if not self.quiet:
            self.console.print(text, style=style, highlight=False, soft_wrap=not self.live)

    def _show(self, description: str, *, total: int | None) -> None:
        if not self.live:
            return
        self._detail = ""
        self._bar.reset(self._task, description=description, total=total)
        if not self._showing:
            self._bar.start()
            self._showing = True

    def _hide(self) -> None:
        if self._showing:
            self._bar.stop()
            self._showing = False

    # events -------------------------------------------------------------------------------
    def run_started(self, out_dir: Path, n_stages: int, first_stage: int) -> None:
        self._started_at = self.now()
        self.eta = RunEta(self._bags, first_stage)
        c = self.config
        where = "" if first_stage == 1 else f"; continuing at stage {first_stage}"
        schedule = (
            f"{self.n} stages x {c.stage_budget():,} evaluations"
            if c.administration == "progressive"
            else f"1 batch stage of {c.stage_budget():,} evaluations on {c.stages} cases"
        )
        self._say(
            f"[bold]currigen run[/] {escape(str(out_dir))}: {schedule}, teacher "
            f"{escape(c.teacher)}, test arenas {escape(', '.join(set_specs(c.test_cases)))}{where}"
        )

    def teacher_asked(self, stage: int) -> None:
        self._asked_at = self.now()
        name = self.config.teacher.split(":", 1)[0]
        if _asks_a_person(name):  # a person is typing: no spinner may redraw over the prompt
            return
        self._waiting_for = f"asking {name}"
        self._show(self._stage(min(stage, self.n)), total=None)

    def teacher_replied(self, stage: int, usage: Usage, latency_s: float) -> None:
        self.replies += 1
        self.usage = self.usage + usage
        paid = usage.input_tokens or usage.output_tokens
        cost = f": {usage_text(usage)}" if paid else ""
        total = f" (run so far: {usage_text(self.usage)})" if paid and self.replies > 1 else ""
        self._say(f"  reply {self.replies} (for s{stage - 1}) after {latency_s:.1f} s{cost}{total}")

    def case_accepted(
        self, stage: int, case_name: str, proposal: CaseProposal, source: str
    ) -> None:
        took = ""
        if self._asked_at is not None:
            seconds = self.now() - self._asked_at
            took = f" in {seconds:.1f} s"
            self.eta.teacher_answered(seconds)
        self._asked_at = None
        note = "" if source == "teacher" else f" [yellow]({source})[/]"
        where = "" if self.config.administration == "batch" else f"{self._stage(stage)} · "
        self._say(f"{where}[cyan]{case_name}[/]{note} from {escape(proposal.source)}{took}")
        if proposal.reasoning:
            short = textwrap.shorten(proposal.reasoning, _REASONING_CHARS, placeholder=" ...")
            self._say(f"  {escape(short)}", style="dim")
        self._hide()

    def stage_started(self, stage: int, case_names: Sequence[str], budget: int) -> None:
        self.eta.stage_started(stage, self.now())
        self._show(self._stage(stage), total=budget)

    def optimizer_progress(
        self, stage: int, evaluations: int, budget: int, quality: Sequence[float]
    ) -> None:
        self.eta.stage_progress(evaluations, budget, self.now())
        if not self._showing or not quality:
            return
        mean = sum(quality) / len(quality)
        self._detail = f"{evaluations:,}/{budget:,} evals · {self._quality_name()} {mean:.3f}"
        if evaluations >= budget:
            # The loop now draws the feedback and scores s* on the test cases: still busy.
            self._detail = f"{budget:,} evals · scoring s*"
            self._bar.update(self._task, total=None)
            return
        self._bar.update(self._task, completed=evaluations)

    def stage_finished(self, record: StageRecord) -> None:
        self._hide()
        self.eta.stage_finished(record.stage, record.wall_time_s)
        m = record.metrics
        test = "-" if m.f_test is None else f"{m.f_test:.3f}"
        self._say(
            f"{self._stage(record.stage)} done in {record.wall_time_s:.1f} s · "
            f"{col.F_TRAIN} {m.f_train:.3f} · {col.F_TEST} {test}"
        )
        worst = max(m.train, key=lambda c: c.quality, default=None)
        hardest = "" if worst is None else f", worst {worst.name} {worst.quality:.3f}"
        self._say(
            f"  {self._quality_name()} mean {m.quality_mean:.3f}{hardest} · "
            f"{clock(self.elapsed_s)} elapsed · ETA {clock(self.eta_s())}"
        )

    def run_finished(self, summary) -> None:
        self.stop()

    def stop(self) -> None:
        """Remove the live line (safe to call twice, and after an error)."""
        self._hide()

    def _quality_name(self) -> str:
        if self._quality_label is None:
            from currigen.domains import domain_view

            view = domain_view(self.config.domain, self.config.optimizer)
            self._quality_label = view.quality_label
        return self._quality_label
