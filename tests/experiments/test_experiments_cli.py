import json
from pathlib import Path

from click.testing import CliRunner

from currigen.cli.main import cli

SMOKE = Path(__file__).parents[2] / "campaigns" / "smoke.toml"
SYNTHETIC = "currigen.experiments._synthetic"


def test_campaign_command_runs_the_smoke_file_and_resumes(tmp_path):
    out = tmp_path / "smoke"
    args = [
        "campaign",
        str(SMOKE),
        "--out",
        str(out),
        "--executor",
        "serial",
        "--backend",
        SYNTHETIC,
        "--no-analysis",
    ]
    result = CliRunner().invoke(cli, args)
    assert result.exit_code == 0, result.output
    assert "8/8 runs complete" in result.output
    result = CliRunner().invoke(cli, args)
    assert result.exit_code == 0 and "8/8 runs complete" in result.output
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
    result = CliRunner().invoke(
        cli,
        [
            "campaign",
            str(SMOKE),
            "--out",
            str(out),
            "--executor",
            "serial",
            "--backend",
            "currigen.no_such_backend",
            "--methods",
            "expert",
            "--no-analysis",
        ],
    )
    assert result.exit_code == 1
    assert "run(s) failed" in result.output and "campaign_state.json" in result.output


def test_campaign_help_documents_the_command_forms():
    result = CliRunner().invoke(cli, ["campaign", "--help"])
    for option in ("--out", "--workers", "--executor", "--address", "--methods"):
        assert option in result.output
    assert "--backend" not in result.output
