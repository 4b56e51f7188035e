"""Live progress of a curriculum run in the terminal: stage k of n, elapsed time, ETA, tokens.

Two audiences, one stream of lines. Every event worth keeping (a case chosen, a model's reply,
a stage finished) is printed as a plain line, so a CI log or a pipe reads like a diary. In a
terminal a live line at the bottom adds a spinner and a bar: the optimizer's evaluations, or
the wait for the teacher's answer, with the run's elapsed time and ETA. ``quiet`` prints
nothing. Everything goes to stderr; the results (the table) go to stdout.

The ETA comes from the stages timed in this process (:mod:`currigen.cli._eta`), so a resumed
run is not credited with the stages it already had. The first stage of a first run includes a
one-time compilation of the domain's kernels (the domain view's ``one_time_setup_s``): it is
announced with its rough length, and no ETA is given until a compiled stage has been timed.
Without a terminal, a status line is printed at least every :data:`PIPED_EVERY_S` seconds, so a
log never goes silent during a long stage or a slow teacher.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from pathlib import Path

from rich.console import Console
from rich.markup import escape
from rich.progress import BarColumn, Progress, ProgressColumn, SpinnerColumn, Task, TextColumn
from rich.table import Column
from rich.text import Text

from currigen import _interrupt
from currigen._clock import clock
from currigen.cli import _columns as col
from currigen.cli._eta import RunEta
from currigen.cli._heartbeat import Heartbeat
from currigen.curriculum import CaseProposal, NullProgress, RunConfig, StageRecord, Usage, set_specs

#: A teacher's explanation is shown whole up to this many characters; a longer one keeps its
#: start and its end, where teachers say what they picked and why.
_REASONING_CHARS = 1200
_REASONING_TAIL = 400
#: Longest silence of piped progress during a stage or a wait, seconds.
PIPED_EVERY_S = 30.0


def reasoning_text(text: str) -> str:
    """``text`` on one line, whole unless it is very long (then its start and its end)."""
    flat = " ".join(text.split())
    if len(flat) <= _REASONING_CHARS:
        return flat
    head = flat[: _REASONING_CHARS - _REASONING_TAIL].rsplit(" ", 1)[0]
    tail = flat[-_REASONING_TAIL:].split(" ", 1)[-1]
    return f"{head} ... {tail} (whole text in the transcript and the report)"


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
        heartbeat_s: How often a background thread checks whether piped output is due a
            status line (:meth:`beat`); None starts no thread (tests call ``beat`` directly).
    """

    def __init__(
        self,
        config: RunConfig,
        *,
        console: Console | None = None,
        quiet: bool = False,
        live: bool | None = None,
        now: Callable[[], float] = time.monotonic,
        heartbeat_s: float | None = 1.0,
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
        self._view = None  # the domain's view, built when first needed
        self._heartbeat_s = heartbeat_s
        self._heartbeat: Heartbeat | None = None
        self._last_line_at: float | None = None
        self._running: tuple[int, int, int] | None = None  # stage, evaluations, budget
        self._first_stage = True
        self._setup_stage: int | None = None
        self.first_stage = 1  # the first stage this process runs (later on resume)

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
            self._last_line_at = self.now()
            self.console.print(text, style=style, highlight=False, soft_wrap=not self.live)

    def beat(self) -> None:
        """Print a status line if piped output has been silent for :data:`PIPED_EVERY_S`
        during a stage or a wait for the teacher (a terminal has its live line instead)."""
        if self.live or self.quiet or self._last_line_at is None:
            return
        if self.now() - self._last_line_at < PIPED_EVERY_S:
            return
        if self._running is not None:
            stage, evals, budget = self._running
            what = f"{self._stage(stage)}: {evals:,} of {budget:,} evaluations"
            if stage == self._setup_stage and evals == 0:
                what += " (compiling the kernels, once)"
        elif self._asked_at is not None:
            what = f"{self._waiting_for}, {self.now() - self._asked_at:.0f} s"
        else:
            return
        eta = self.eta_s()
        known = "" if eta is None else f" · ETA {clock(eta)}"
        self._say(f"  ... {what} · {clock(self.elapsed_s)} elapsed{known}", style="dim")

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
        _interrupt.check()
        self._started_at = self.now()
        self.first_stage = first_stage
        if not self.live and not self.quiet and self._heartbeat_s and self._heartbeat is None:
            self._heartbeat = Heartbeat(self.beat, self._heartbeat_s).start()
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
        _interrupt.check()
        self._asked_at = self.now()
        name = self.config.teacher.split(":", 1)[0]
        if _asks_a_person(name):  # a person is typing: no spinner may redraw over the prompt
            return
        self._waiting_for = f"asking {name}"
        self._show(self._stage(min(stage, self.n)), total=None)

    def teacher_replied(self, stage: int, usage: Usage, latency_s: float) -> None:
        _interrupt.check()
        self.replies += 1
        self.usage = self.usage + usage
        paid = usage.input_tokens or usage.output_tokens
        cost = f": {usage_text(usage)}" if paid else ""
        total = f" (run so far: {usage_text(self.usage)})" if paid and self.replies > 1 else ""
        self._say(f"  reply {self.replies} (for s{stage - 1}) after {latency_s:.1f} s{cost}{total}")

    def case_accepted(
        self, stage: int, case_name: str, proposal: CaseProposal, source: str
    ) -> None:
        _interrupt.check()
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
            self._say(f"  {escape(reasoning_text(proposal.reasoning))}", style="dim")
        self._hide()

    def stage_started(self, stage: int, case_names: Sequence[str], budget: int) -> None:
        _interrupt.check()
        if self._first_stage:
            self._first_stage = False
            setup = getattr(self._domain_view(), "one_time_setup_s", lambda: None)()
            if setup:
                self._setup_stage = stage
                self.eta.stage_includes_setup(stage)
                self._say(
                    f"  {self._stage(stage)} includes a one-time compilation of the simulator "
                    f"(about {_rough(setup)} on a 2-core machine; later runs reuse it), so the "
                    "ETA starts with the next stage",
                    style="dim",
                )
        self._running = (stage, 0, budget)
        self.eta.stage_started(stage, self.now())
        self._show(self._stage(stage), total=budget)

    def optimizer_progress(
        self, stage: int, evaluations: int, budget: int, quality: Sequence[float]
    ) -> None:
        _interrupt.check()
        self.eta.stage_progress(evaluations, budget, self.now())
        self._running = (stage, evaluations, budget)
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
        _interrupt.check()
        self._hide()
        self._running = None
        self.eta.stage_finished(record.stage, record.wall_time_s)
        m = record.metrics
        test = "-" if m.f_test is None else f"{m.f_test:.3f}"
        self._say(
            f"{self._stage(record.stage)} done in {record.wall_time_s:.1f} s · "
            f"{col.F_TRAIN} {m.f_train:.3f} · {col.F_TEST} {test}"
        )
        worst = max(m.train, key=lambda c: c.quality, default=None)
        hardest = "" if worst is None else f", worst {worst.name} {worst.quality:.3f}"
        eta = self.eta_s()
        when = clock(eta)
        if eta is None and record.stage == self._setup_stage and record.stage < self.n:
            when = "after the next stage (this one compiled the simulator)"
        self._say(
            f"  {self._quality_name()} mean {m.quality_mean:.3f}{hardest} · "
            f"{clock(self.elapsed_s)} elapsed · ETA {when}"
        )

    def run_finished(self, summary) -> None:
        self.stop()
        _interrupt.check()

    def stop(self) -> None:
        """Remove the live line and stop the heartbeat (safe to call twice, after an error)."""
        if self._heartbeat is not None:
            self._heartbeat.stop()
            self._heartbeat = None
        self._hide()

    def _domain_view(self):
        if self._view is None:
            from currigen.domains import domain_view

            self._view = domain_view(self.config.domain, self.config.optimizer)
        return self._view

    def _quality_name(self) -> str:
        if self._quality_label is None:
            self._quality_label = self._domain_view().quality_label
        return self._quality_label


def _rough(seconds: float) -> str:
    """``90 s`` as ``1.5 min``: a rough length, as people say it."""
    return f"{seconds:.0f} s" if seconds < 100 else f"{seconds / 60:.0f} min"
