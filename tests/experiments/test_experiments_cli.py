import json
from pathlib import Path

import pytest
from click.testing import CliRunner
from experiments_helpers import SYNTHETIC

from currigen.cli.main import cli

SMOKE = Path(__file__).parents[2] / "campaigns" / "smoke.toml"


@pytest.fixture
def synthetic_default(monkeypatch):
    """The test-only hook: the command runs the synthetic backend (there is no flag for it)."""
    monkeypatch.setattr("currigen.experiments._jobs.DEFAULT_BACKEND", SYNTHETIC)


def test_campaign_command_runs_the_smoke_file_and_resumes(tmp_path, synthetic_default):
    out = tmp_path / "smoke"
    args = ["campaign", str(SMOKE), "--out", str(out), "--executor", "serial", "--no-analysis"]
    result = CliRunner().invoke(cli, args)
    assert result.exit_code == 0, result.output
    assert "total: 8 runs, 8 complete ·" in result.stdout
    # One plain line per run on stderr, numbered, with its test score; no terminal codes.
    lines = [line for line in result.stderr.splitlines() if line.startswith("run ")]
    assert [line.split(" done:")[0] for line in lines] == [f"run {k} of 8" for k in range(1, 9)]
    assert all("f(s*; C_test) " in line for line in lines)
    assert "\x1b" not in result.output
    result = CliRunner().invoke(cli, args)
    assert result.exit_code == 0
    assert "total: 8 runs, 8 complete (8 already were)" in result.stdout
    quiet = CliRunner().invoke(cli, [*args, "--quiet"])
    assert quiet.exit_code == 0 and quiet.stderr == ""
    state = json.loads((out / "campaign_state.json").read_text())
    assert state["batch"] == {"mode": "equal-episodes", "evaluations": 600}


def test_campaign_command_reports_schema_errors_with_file_and_field(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text(
        '[campaign]\nname = "x"\nseed = 1\nstages = 0\n'
        '[[methods]]\nname = "e"\nteacher = "expert"\n'
    )
    result = CliRunner().invoke(cli, ["campaign", str(bad), "--out", str(tmp_path / "o")])
    assert result.exit_code != 0
    assert "bad.toml" in result.output and "campaign.stages" in result.output


def test_campaign_command_exits_nonzero_when_a_run_fails(tmp_path):
    out = tmp_path / "o"
    for rep in ("rep_01", "rep_02"):  # every run of the method, so nothing really trains
        broken = out / "runs" / "expert" / rep
        broken.mkdir(parents=True)
        (broken / "config.json").write_text('{"not": "a run config"}')  # the loop refuses it
    args = ["campaign", str(SMOKE), "--out", str(out), "--executor", "serial"]
    result = CliRunner().invoke(cli, [*args, "--methods", "expert", "--no-analysis"])
    assert result.exit_code == 1
    assert "run(s) failed" in result.output and "campaign_state.json" in result.output
    state = json.loads((out / "campaign_state.json").read_text())["runs"]
    assert "not a valid run config" in state["expert/rep_01"]["error"]


def test_a_campaign_directory_of_another_backend_is_refused(tmp_path, monkeypatch):
    out = tmp_path / "o"
    args = ["campaign", str(SMOKE), "--out", str(out), "--executor", "serial", "--no-analysis"]
    monkeypatch.setattr("currigen.experiments._jobs.DEFAULT_BACKEND", SYNTHETIC)
    assert CliRunner().invoke(cli, [*args, "--methods", "expert"]).exit_code == 0
    assert json.loads((out / "campaign.json").read_text())["backend"] == "synthetic (tests)"
    monkeypatch.undo()  # the real backend now
    result = CliRunner().invoke(cli, [*args, "--methods", "expert"])
    assert result.exit_code == 2
    assert "'synthetic (tests)' backend" in result.output and "new --out" in result.output


def test_the_synthetic_backend_is_unreachable_from_the_command_line(tmp_path):
    result = CliRunner().invoke(
        cli, ["campaign", str(SMOKE), "--out", str(tmp_path / "o"), "--backend", SYNTHETIC]
    )
    assert result.exit_code == 2 and "No such option '--backend'" in result.output
    import currigen.experiments as experiments

    package = Path(experiments.__file__).parent
    assert not list(package.rglob("*synthetic*"))


def test_campaign_help_documents_the_command_forms():
    result = CliRunner().invoke(cli, ["campaign", "--help"])
    for option in ("--out", "--workers", "--executor", "--address", "--methods"):
        assert option in result.output
    assert "--backend" not in result.output


def test_campaign_select_tells_every_run_which_policy_best_json_holds(tmp_path, synthetic_default):
    out = tmp_path / "smoke"
    args = ["campaign", str(SMOKE), "--out", str(out), "--executor", "serial", "--no-analysis"]
    result = CliRunner().invoke(cli, [*args, "--methods", "expert", "--select", "validation"])
    assert result.exit_code == 0, result.output
    configs = [json.loads(p.read_text()) for p in out.glob("runs/expert/rep_*/config.json")]
    assert configs and all(c["select"] == "validation" for c in configs)


def test_campaign_plan_reads_a_finished_campaign_and_prints_repetitions_and_time(
    tmp_path, analysed_campaign
):
    # The pilot: 3 methods x 4 reps of made-up runs (conftest). Plan the smoke file's
    # expert/random against it: random is far worse, so few repetitions settle it.
    result = CliRunner().invoke(
        cli, ["campaign", str(SMOKE), "--plan", str(analysed_campaign), "--workers", "2"]
    )
    assert result.exit_code == 0, result.output
    row = next(line.split() for line in result.stdout.splitlines() if line.startswith("f_test "))
    metric, a, b, pilot_n, diff, needed, time = row
    assert (a, b, pilot_n) == ("expert", "random", "4") and float(diff) < 0
    assert 2 <= int(needed) <= 10 and time.count(":") == 2
    assert "repetitions" in result.stdout and "worker(s)" in result.stdout


def test_campaign_plan_of_an_empty_directory_is_a_usage_error(tmp_path):
    result = CliRunner().invoke(cli, ["campaign", str(SMOKE), "--plan", str(tmp_path)])
    assert result.exit_code == 2 and "no complete progressive run" in result.output
