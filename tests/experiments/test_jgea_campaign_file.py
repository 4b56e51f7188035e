"""campaigns/jgea.toml: the reproduction on the authors' ground loads, checks and dry-runs."""

from __future__ import annotations

from pathlib import Path

from click.testing import CliRunner

from currigen.cli.main import cli
from currigen.curriculum import RunConfig
from currigen.estimate import Calibration
from currigen.experiments import load_campaign

CAMPAIGN = Path(__file__).resolve().parents[2] / "campaigns" / "jgea.toml"
CURRICULA = {
    "authors": "file:builtin:jgea-train",
    "expert": "expert",
    "random": "random",
    "procedural": "procedural",
    "appendix": "file:",  # campaigns/paper-appendix.txt, made absolute
}


def test_every_curriculum_runs_under_both_profiles_on_the_authors_test_arenas():
    campaign = load_campaign(CAMPAIGN)  # resolves every teacher, file, arena set and option
    settings = campaign.campaign
    assert (settings.repetitions, settings.stages, settings.evaluations) == (10, 8, 10_000)
    assert settings.test_arenas == "builtin:jgea-test"
    assert not campaign.batch.enabled
    assert campaign.profiles() == {
        "paper": [f"{c}-paper" for c in CURRICULA],
        "jgea": [f"{c}-jgea" for c in CURRICULA],
    }
    seed = settings.rep_seeds()[0]
    for method in campaign.methods:
        curriculum, profile = method.name.rsplit("-", 1)
        config = RunConfig.model_validate(campaign.run_config(method, seed))
        assert config.teacher.startswith(CURRICULA[curriculum])
        assert config.optimizer == {"profile": profile}
        assert config.test_cases == "builtin:jgea-test"
    appendix = campaign.run_config(campaign.method("appendix-jgea"), seed)["teacher"]
    assert appendix.endswith("campaigns/paper-appendix.txt") and Path(appendix[5:]).is_file()


def test_the_dry_run_prices_every_method_and_calls_nothing(monkeypatch):
    fixed = Calibration(seconds_per_episode=0.001, episodes=800, seconds=0.8)
    monkeypatch.setattr("currigen.estimate._table.calibrate", lambda *_args, **_kw: fixed)
    result = CliRunner().invoke(cli, ["campaign", str(CAMPAIGN), "--dry-run", "--workers", "2"])
    assert result.exit_code == 0, result.output
    for curriculum in CURRICULA:
        assert f"{curriculum}-paper" in result.output and f"{curriculum}-jgea" in result.output
    assert "36.00M" in result.output  # 100 runs x 360,000 episodes
