"""What ``currigen run`` shows while it runs: stage k of n, ETA, a model's tokens, cost, latency."""

from __future__ import annotations

import io
import json

from click.testing import CliRunner
from rich.console import Console

from currigen.cli._progress import RunProgress
from currigen.cli.main import cli
from currigen.curriculum import CaseProposal, RunConfig, Usage
from currigen.domains.navigation.arena import load_builtin
from fake_llm import Reply

KEY_ENV = "CURRIGEN_TEST_KEY"
GRIDS = [a.grid for a in load_builtin("expert")]


class FakeClock:
    def __init__(self) -> None:
        self.t = 100.0

    def __call__(self) -> float:
        return self.t


def _terminal() -> tuple[Console, io.StringIO]:
    buffer = io.StringIO()
    return Console(file=buffer, force_terminal=True, width=100, color_system=None), buffer


def test_an_llm_run_piped_to_a_log_shows_stages_replies_tokens_cost_and_totals_in_plain_lines(
    fake_llm, tmp_path, monkeypatch
):
    monkeypatch.setenv(KEY_ENV, "sk-test")
    answers = [{"grid": g, "understood": "Read.", "reasoning": "Next."} for g in GRIDS[:2]]
    fake_llm.script(*(Reply(json.dumps(a), input_tokens=1000, output_tokens=100) for a in answers))
    out = tmp_path / "run"
    args = ["run", "--teacher", "llm", "--provider", "openai", "--model", "gpt-4o",
            "--base-url", fake_llm.openai_base_url, "--api-key-env", KEY_ENV,
            "--stages", "2", "--evals", "60", "--no-report", "--out", str(out)]  # fmt: skip
    result = CliRunner().invoke(cli, args)
    assert result.exit_code == 0, result.output
    log = result.stderr
    assert "\x1b" not in log and "\r" not in log  # no terminal codes in a pipe
    lines = log.splitlines()
    assert lines[0].startswith(f"currigen run {out}: 2 stages x 60 evaluations, teacher llm")
    # gpt-4o is priced at $2.5 / $10 per million input / output tokens.
    assert "  reply 1 (for s0) after " in log
    assert ": 1,000 input + 100 output tokens, $0.0035" in log
    assert "(run so far: 2,000 input + 200 output tokens, $0.0070)" in log
    assert any(line.startswith("stage 1 of 2 · s0 from llm in ") for line in lines)
    done = [line for line in lines if " done in " in line]
    assert [line.split(" done in ")[0] for line in done] == ["stage 1 of 2", "stage 2 of 2"]
    assert all("· f(s*; C_train) " in line and "· f(s*; C_test) " in line for line in done)
    clocks = [line for line in lines if line.startswith("  d(600) mean ")]
    assert len(clocks) == 2 and all(" elapsed · ETA " in line for line in clocks)
    assert clocks[-1].endswith("ETA 0:00:00")
    assert "teacher 2,000 input + 200 output tokens, $0.0070" in result.stdout
    assert result.stdout.strip().endswith(str(out))


def test_a_terminal_gets_a_live_line_that_disappears_and_the_event_lines_stay(tmp_path):
    console, buffer = _terminal()
    clock = FakeClock()
    progress = RunProgress(RunConfig(stages=2, evaluations=10), console=console, now=clock)
    progress.run_started(tmp_path, 2, 1)
    progress.teacher_asked(1)
    assert progress._showing  # the spinner runs while the teacher thinks
    clock.t += 2.5
    assert progress._detail_text() == "asking procedural, 2 s"
    progress.teacher_replied(1, Usage(10, 5), 2.5)
    assert progress._detail_text() == "asking procedural, 2 s · 15 tokens"
    progress.case_accepted(1, "s0", CaseProposal("g", "u", "why", "procedural"), "teacher")
    progress.stage_started(1, ["s0"], 10)
    progress.optimizer_progress(1, 5, 10, [0.25])
    assert progress._detail_text() == "5/10 evals · d(600) 0.250"
    progress.stop()
    assert not progress._showing
    text = buffer.getvalue()
    assert "stage 1 of 2 · s0 from procedural in 2.5 s" in text
    assert "reply 1 (for s0) after 2.5 s: 10 input + 5 output tokens" in text


def test_the_manual_teacher_gets_no_spinner_over_the_prompt_it_prints():
    console, buffer = _terminal()
    progress = RunProgress(RunConfig(teacher="manual"), console=console)
    progress.run_started("run", 8, 1)
    progress.teacher_asked(1)
    assert not progress._showing
    progress.stop()


def test_quiet_prints_nothing_even_in_a_terminal():
    console, buffer = _terminal()
    progress = RunProgress(RunConfig(), console=console, quiet=True)
    progress.run_started("run", 8, 1)
    progress.teacher_asked(1)
    progress.teacher_replied(1, Usage(10, 5), 1.0)
    progress.case_accepted(1, "s0", CaseProposal("g", "u", "why", "llm"), "teacher")
    progress.stop()
    assert buffer.getvalue() == ""


class _CompilingView:
    """A domain view whose first stage compiles its kernels, as a first run's does."""

    quality_label = "d(600)"

    def one_time_setup_s(self) -> float:
        return 90.0


def _piped() -> tuple[Console, io.StringIO]:
    buffer = io.StringIO()
    return Console(file=buffer, force_terminal=False, width=80, color_system=None), buffer


def _record(stage: int, seconds: float):
    from types import SimpleNamespace

    case = SimpleNamespace(name=f"s{stage - 1}", quality=0.2)
    metrics = SimpleNamespace(f_train=0.3, f_test=0.4, train=[case], quality_mean=0.2)
    return SimpleNamespace(stage=stage, wall_time_s=seconds, metrics=metrics)


def _first_run(clock, console):
    progress = RunProgress(
        RunConfig(stages=3, evaluations=100), console=console, now=clock, heartbeat_s=None
    )
    progress._view = _CompilingView()
    progress.run_started("run", 3, 1)
    return progress


def test_a_first_runs_first_stage_says_it_compiles_and_no_eta_comes_before_a_compiled_stage():
    console, buffer = _piped()
    clock = FakeClock()
    progress = _first_run(clock, console)
    progress.stage_started(1, ["s0"], 100)
    clock.t += 40
    progress.optimizer_progress(1, 50, 100, [0.3])
    assert progress.eta_s() is None  # the compiling stage's pace predicts nothing
    clock.t += 40
    progress.stage_finished(_record(1, 80.0))
    assert progress.eta_s() is None
    text = buffer.getvalue()
    assert "stage 1 of 3 includes a one-time compilation of the simulator (about 90 s" in text
    assert "ETA after the next stage (this one compiled the simulator)" in text
    progress.stage_started(2, ["s0", "s1"], 100)
    clock.t += 2
    progress.optimizer_progress(2, 50, 100, [0.3])
    assert progress.eta_s() is not None and progress.eta_s() < 20  # from stage 2's pace
    progress.stop()


def test_piped_progress_prints_a_line_at_least_every_30_s_during_a_silent_stage():
    console, buffer = _piped()
    clock = FakeClock()
    progress = _first_run(clock, console)
    progress.stage_started(1, ["s0"], 100)
    before = len(buffer.getvalue().splitlines())
    for _ in range(10):  # 100 s of compiling: no optimizer callback at all
        clock.t += 10
        progress.beat()
    lines = buffer.getvalue().splitlines()[before:]
    assert len(lines) == 3, lines  # at 30, 60 and 90 s
    assert all(
        "stage 1 of 3: 0 of 100 evaluations (compiling the kernels, once)" in x for x in lines
    )
    progress.stage_finished(_record(1, 100.0))
    progress.teacher_asked(2)
    clock.t += 31
    progress.beat()
    assert "asking procedural, 31 s" in buffer.getvalue().splitlines()[-1]
    progress.stop()


def test_a_terminal_gets_no_heartbeat_lines_its_live_line_ticks_instead():
    console, buffer = _terminal()
    clock = FakeClock()
    progress = RunProgress(RunConfig(stages=2), console=console, now=clock, heartbeat_s=None)
    progress.run_started("run", 2, 1)
    progress.stage_started(1, ["s0"], 100)
    clock.t += 100
    progress.beat()
    progress.stop()
    assert "..." not in buffer.getvalue()


def test_a_teachers_explanation_is_shown_whole_up_to_what_it_picked_and_why():
    console, buffer = _piped()
    reasoning = "Screened 40 candidates on s* and the top 8 elites. " * 6 + (
        "Picked an edit of candidate 12 because s* fails it by 0.3 m."
    )
    progress = RunProgress(RunConfig(), console=console, heartbeat_s=None)
    progress.run_started("run", 8, 1)
    progress.case_accepted(2, "s1", CaseProposal("g", "u", reasoning, "procedural"), "teacher")
    progress.stop()
    assert "Picked an edit of candidate 12 because s* fails it by 0.3 m." in buffer.getvalue()
