"""Every provider option from the command line: the same settings as a campaign's
provider_options, clear errors for bad combinations, and a missing key caught before any
optimizer work."""

from __future__ import annotations

import pytest
from click.testing import CliRunner

from currigen.cli.main import cli
from currigen.experiments import parse_campaign
from currigen.llm import ProviderSettings


@pytest.fixture
def built(monkeypatch):
    """The RunConfig the command line builds (captured at --dry-run, nothing printed)."""
    seen = []
    monkeypatch.setattr("currigen.estimate.print_run_estimate", seen.append)
    return seen


def _campaign_settings(method: dict) -> ProviderSettings:
    campaign = parse_campaign(
        {"campaign": {"name": "c", "repetitions": 1, "seed": 1}, "methods": [method]}
    )
    return ProviderSettings(
        **campaign.run_config(campaign.methods[0], 1)["teacher_options"]["provider"]
    )


def test_provider_flags_give_the_same_settings_as_a_campaigns_provider_options(built):
    anthropic = ["--thinking-budget", "2000", "--max-tokens", "6000", "--timeout", "45",
                 "--prices", "2.5,12"]  # fmt: skip
    openai = ["--provider", "openai", "--model", "o4-mini", "--temperature", "0.2",
              "--max-tokens", "3000", "--token-limit-field", "max_completion_tokens"]  # fmt: skip
    for flags in (anthropic, openai):
        result = CliRunner().invoke(cli, ["run", "--teacher", "llm", *flags, "--dry-run"])
        assert result.exit_code == 0, result.output
    from_cli = [ProviderSettings(**config.teacher_options["provider"]) for config in built]
    from_file = [
        _campaign_settings({"name": "a", "teacher": "llm", "model": "claude-sonnet-4-5",
                            "provider_options": {"thinking_budget": 2000, "max_tokens": 6000,
                                                 "timeout_s": 45,
                                                 "prices": {"input": 2.5, "output": 12}}}),
        _campaign_settings({"name": "o", "teacher": "llm", "provider": "openai",
                            "model": "o4-mini", "provider_options": {
                                "temperature": 0.2, "max_tokens": 3000,
                                "token_limit_field": "max_completion_tokens"}}),
    ]  # fmt: skip
    assert from_cli == from_file
    assert from_cli[0].options.thinking_budget == 2000 and from_cli[0].timeout_s == 45


def test_an_llm_teacher_defaults_to_the_papers_model(built):
    result = CliRunner().invoke(cli, ["run", "--teacher", "llm-static", "--dry-run"])
    assert result.exit_code == 0, result.output
    assert built[0].teacher_options == {
        "provider": {"provider": "anthropic", "model": "claude-sonnet-4-5"}
    }


@pytest.mark.parametrize("teacher", ["llm", "llm-static", "hybrid"])
def test_no_key_and_no_base_url_fails_before_any_optimizer_work_naming_the_variable(
    teacher, monkeypatch, tmp_path
):
    monkeypatch.delenv("ANTHROPIC_API_KEY", raising=False)

    def no_optimizer(config):
        raise AssertionError("the optimizer was started")

    monkeypatch.setattr("currigen.curriculum._runner.resolve_plugin", no_optimizer)
    out = tmp_path / "run"
    result = CliRunner().invoke(cli, ["run", "--teacher", teacher, "--out", str(out)])
    assert result.exit_code == 2, result.output
    assert "ANTHROPIC_API_KEY" in result.output and "--base-url" in result.output
    assert "Traceback" not in result.output and not out.exists()


@pytest.mark.parametrize(
    ("flags", "message"),
    [
        (["--thinking-budget", "8000"], "raise max_tokens or lower the budget"),
        (["--thinking-budget", "2000", "--temperature", "0.5"], "requires temperature 1"),
        (["--base-url", "http://127.0.0.1:9/v1", "--provider", "anthropic", "--model", "m"],
         "without /v1"),
        (["--token-limit-field", "max_completion_tokens"], "only supported by provider 'openai'"),
    ],
)  # fmt: skip
def test_a_bad_combination_of_provider_options_is_a_clear_error(flags, message):
    result = CliRunner().invoke(cli, ["run", "--teacher", "llm", *flags, "--dry-run"])
    assert result.exit_code == 2, result.output
    assert "invalid provider settings" in result.output and message in result.output
    assert "Traceback" not in result.output


def test_provider_flags_are_refused_for_an_offline_teacher():
    result = CliRunner().invoke(cli, ["run", "--teacher", "random", "--temperature", "0.5"])
    assert result.exit_code == 2 and "language model" in result.output


def test_manual_timeout_reaches_the_manual_teacher_and_only_it(tmp_path):
    from currigen.curriculum import TeacherOptions
    from currigen.teachers.manual import make

    options = TeacherOptions(feedback="n", n_stages=2, seed=1, run_dir=tmp_path,
                             teacher_options={"timeout_s": 5.0})  # fmt: skip
    assert make(None, options).answerer.timeout_s == 5.0
    result = CliRunner().invoke(cli, ["run", "--teacher", "random", "--manual-timeout", "5",
                                      "--out", str(tmp_path / "r")])  # fmt: skip
    assert result.exit_code == 2 and "teacher 'random' has no option 'timeout_s'" in result.output
    assert "--manual-timeout sets option 'timeout_s'" in result.output


def test_base_url_help_explains_both_formats():
    result = CliRunner().invoke(cli, ["run", "--help"])
    text = " ".join(result.output.split())
    assert "WITHOUT /v1" in text and "including /v1" in text
