"""``currigen run`` and ``currigen resume``: clear errors, never a traceback."""

from __future__ import annotations

import json

import pytest
from click.testing import CliRunner

from currigen.cli.main import cli


def _invoke(*args):
    return CliRunner().invoke(cli, list(args))


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--stages", "0"], "Invalid value for '--stages': 0 is not in the range 1<=x<=100"),
        (["--teacher", "oracle"], "unknown teacher 'oracle'"),
        (["--teacher", "file"], "'file:VALUE'"),
        (["--teacher", "file:/no/such.txt"], "no case file"),
        (["--model", "gpt"], "--model, --base-url and --api-key-env need --provider"),
        (["--provider", "openai"], "needs --model"),
        (["--feedback", "x"], "Invalid value for '--feedback'"),
        (["--test-arenas", "/no/such/arenas.txt"], "does not exist"),
    ],
)
def test_bad_flags_get_a_one_line_reason_and_no_traceback(tmp_path, args, message):
    result = _invoke("run", *args, "--out", str(tmp_path / "r"))
    assert result.exit_code != 0
    assert message in result.output
    assert "Traceback" not in result.output
    assert not (tmp_path / "r").exists()


def test_run_refuses_a_directory_that_holds_something_else(tmp_path):
    (tmp_path / "notes.txt").write_text("mine")
    result = _invoke("run", "--out", str(tmp_path))
    assert result.exit_code != 0
    assert "choose a new directory" in result.output


def test_resume_of_a_directory_that_is_not_a_run_explains_how_to_start_one(tmp_path):
    result = _invoke("resume", str(tmp_path))
    assert result.exit_code != 0
    assert "currigen run --out DIR" in result.output


def test_a_quiet_tiny_run_prints_only_the_results_and_resume_says_it_is_complete(tmp_path):
    out = tmp_path / "run"
    args = ["run", "--teacher", "random", "--stages", "2", "--evals", "100", "--quiet"]
    result = _invoke(*args, "--out", str(out))
    assert result.exit_code == 0, result.output
    assert result.stderr == ""  # --quiet: no progress at all
    assert result.output.strip().endswith(str(out))
    header = next(line for line in result.stdout.splitlines() if "stage" in line)
    assert header.split() == ["stage", "case", "mean", "d(600)", "f(s*;", "C_train)",
                              "f(s*;", "C_test)", "min_s", "f(s;", "C_test)"]  # fmt: skip
    assert "total: 2 stages · 200 evaluations (300 episodes)" in result.stdout
    assert " of 8 reached" in result.stdout
    report = (out / "report.html").read_text()
    assert "<img" in report and "Stage 2" in report
    before = (out / "summary.json").read_bytes()
    report_before = (out / "report.html").stat().st_mtime_ns
    again = _invoke("resume", str(out), "--quiet")
    assert again.exit_code == 0
    assert f"{out} is already complete (2 of 2 stages); there is nothing to resume" in again.output
    assert f"currigen run --teacher file:run:{out}" in again.output
    assert "total: 2 stages" in again.output
    assert (out / "summary.json").read_bytes() == before
    assert (out / "report.html").stat().st_mtime_ns == report_before
    assert json.loads(before)["status"] == "complete"
    same = _invoke(*args, "--out", str(out))  # the very same run, already complete
    assert same.exit_code == 0, same.output
    assert "nothing ran" in same.output and "wall time" not in same.output
    assert (out / "summary.json").read_bytes() == before
    different = _invoke(*args, "--seed", "9", "--out", str(out))
    assert "currigen resume" in different.output


def test_the_totals_of_a_resumed_run_say_which_stages_this_session_ran():
    from currigen.cli._run_summary import totals_line
    from currigen.curriculum import RunSummary

    summary = RunSummary(status="complete", config={"stages": 8})
    line = totals_line(summary, elapsed_s=39.0, first_stage=5)
    assert "over all stages; this session ran stages 5-" in line and "0:00:39" in line
    assert "wall time (" not in line  # no session time next to the run's optimizer time


def test_pictures_sent_with_no_report_draws_nothing_and_the_report_draws_them_later(tmp_path):
    out = tmp_path / "run"
    args = ["run", "--teacher", "random", "--stages", "2", "--evals", "100", "--quiet"]
    result = _invoke(*args, "--pictures", "sent", "--no-report", "--out", str(out))
    assert result.exit_code == 0, result.output
    assert not list(out.rglob("*.png"))  # the random teacher is sent no picture
    assert json.loads((out / "config.json").read_text())["pictures"] == "sent"
    result = _invoke("report", str(out))
    assert result.exit_code == 0, result.output
    assert sorted(p.name for p in (out / "stages" / "stage_02").glob("*.png")) == [
        "behaviour.png", "progression.png", "test.png"]  # fmt: skip


def test_the_run_table_keeps_every_number_whole_at_80_columns(tmp_path):
    from rich.console import Console

    from currigen.cli._run_summary import summary_table
    from currigen.curriculum._rundir import RunDirectory

    out = tmp_path / "run"
    args = ["run", "--teacher", "random", "--stages", "2", "--evals", "20", "--quiet"]
    assert _invoke(*args, "--no-report", "--out", str(out)).exit_code == 0
    summary = RunDirectory(out).read_summary()
    long = summary.stages[0].model_copy(update={"case_name": "c" * 70, "source": "repaired"})
    summary = summary.model_copy(update={"stages": [long, *summary.stages[1:]]})
    console = Console(width=80, record=True)
    console.print(summary_table(summary))
    text = console.export_text()
    assert "…" not in text
    assert f"{summary.stages[1].metrics.f_test:.3f}" in text
