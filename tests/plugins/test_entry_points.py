"""A separately installed package adds a teacher, a provider and a domain through entry points."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest
from click.testing import CliRunner

from currigen.cli.main import cli
from currigen.curriculum import RunConfig, run_curriculum
from currigen.domains import available_domains, make_plugin
from currigen.experiments import parse_campaign
from currigen.llm import PROVIDERS, ProviderSettings, available_providers, resolve_api_key
from currigen.qd import MapElitesOptimizer
from currigen.teachers import available_teachers, teacher_uses_llm
from fake_llm import Reply

NAVIGATION = (
    "currigen.domains.navigation.arena",
    "currigen.domains.navigation.sim",
    "currigen.domains.navigation",
)


def test_without_the_package_none_of_its_names_exist():
    assert "stepping-stones" not in available_teachers()
    assert "example-local" not in available_providers()
    assert "function" not in available_domains()


def test_the_installed_package_adds_one_teacher_one_provider_and_one_domain(example_plugin):
    assert "stepping-stones" in available_teachers() and not teacher_uses_llm("stepping-stones")
    assert PROVIDERS["example-local"].name == "example-local"
    assert available_domains() == ["navigation", "function"]
    assert isinstance(make_plugin("function").optimizer, MapElitesOptimizer)


def test_the_provider_class_owns_its_key_variable_and_its_validation(example_plugin):
    settings = ProviderSettings(
        provider="example-local", model="m", base_url="http://127.0.0.1:9/v1"
    )
    assert settings.key_env_var == "EXAMPLE_LOCAL_KEY"
    assert resolve_api_key(settings, environ={}) == "not-needed"  # needs_key() is False
    with pytest.raises(ValueError, match="needs base_url"):
        ProviderSettings(provider="example-local", model="m")
    with pytest.raises(ValueError, match="thinking_budget is not a setting"):
        ProviderSettings(provider="example-local", model="m", thinking_budget=2000)


def test_a_campaign_asks_the_registries_whether_a_method_needs_a_key(example_plugin):
    campaign = parse_campaign(
        {
            "campaign": {"name": "c", "repetitions": 1, "seed": 1, "stages": 2},
            "methods": [
                {"name": "stones", "teacher": "stepping-stones"},
                {"name": "local", "teacher": "llm", "provider": "example-local",
                 "model": "m", "base_url": "http://127.0.0.1:9/v1"},
            ],
        }
    )  # fmt: skip
    stones, local = campaign.methods
    assert not stones.uses_llm and stones.missing_key({}) is None
    assert local.uses_llm and local.missing_key({}) is None  # a local server needs no key


def test_the_second_domain_runs_the_whole_loop_through_the_generic_map_elites(
    example_plugin, tmp_path
):
    config = RunConfig(
        teacher="stepping-stones", domain="function", stages=3, evaluations=120, seed=4,
        optimizer={"n_pop": 20, "n_batch": 20},
    )  # fmt: skip
    summary = run_curriculum(config, tmp_path / "run")
    assert summary.status == "complete" and len(summary.stages) == 3
    last = summary.stages[-1].metrics
    assert [c.name for c in last.train] == ["s0", "s1", "s2"]
    assert [c.name for c in last.test] == ["line", "bowl", "wave"]
    assert set(last.test[0].extras) == {"max_gap"}
    for k in (1, 2, 3):  # the best-so-far never worsens within a stage
        path = tmp_path / f"run/stages/stage_{k:02d}/progression.json"
        assert (np.diff(json.loads(path.read_text())["best_fitness"]) <= 0).all()
    # The warm start carries the stage-1 elites: s0 stays at least as well matched.
    assert summary.stages[1].metrics.train[0].fitness <= summary.stages[0].metrics.train[0].fitness
    archive = json.loads((tmp_path / "run/stages/stage_03/archive.json").read_text())
    assert archive["format"] == "currigen-archive/2" and archive["elites"]
    again = run_curriculum(config, tmp_path / "again")
    assert [s.metrics for s in again.stages] == [s.metrics for s in summary.stages]


def test_a_run_of_the_second_domain_loads_no_navigation_module(example_plugin, tmp_path):
    code = f"""
import json, sys
from pathlib import Path
from currigen.curriculum import RunConfig, run_curriculum
config = RunConfig(teacher="random", domain="function", stages=2, evaluations=40, seed=1,
                   optimizer={{"n_pop": 20, "n_batch": 20}})
assert run_curriculum(config, Path({str(tmp_path / "run")!r})).status == "complete"
print(json.dumps(sorted(m for m in sys.modules if m.startswith("currigen"))))
"""
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    loaded = json.loads(out.stdout.strip().splitlines()[-1])
    assert "currigen.qd._stage" in loaded and "currigen_example.function" in loaded
    assert [m for m in loaded if m.startswith(NAVIGATION)] == []


def test_currigen_run_takes_the_installed_domain_teacher_and_provider(
    example_plugin, tmp_path, fake_llm
):
    answers = ["0.5, 1", "0, 1, 1", "1, -1"]
    fake_llm.script(
        *(Reply(json.dumps({"coefficients": a, "understood": "ok", "reasoning": "why"}))
          for a in answers)
    )  # fmt: skip
    out = tmp_path / "run"
    args = ["run", "--domain", "function", "--provider", "example-local", "--model", "m",
            "--base-url", fake_llm.openai_base_url, "--feedback", "n", "--prompt", "guided",
            "--stages", "3", "--evals", "60", "--out", str(out), "-q", "--no-report"]  # fmt: skip
    result = CliRunner().invoke(cli, args)
    assert result.exit_code == 0, result.output
    summary = json.loads((out / "summary.json").read_text())
    assert [s["case"] for s in summary["stages"]] == answers
    config = json.loads((out / "config.json").read_text())
    assert config["domain"] == "function"
    assert config["teacher_options"]["provider"]["provider"] == "example-local"
    assert len(fake_llm.requests) == 3


def test_unknown_names_on_the_command_line_list_the_registered_ones(example_plugin, tmp_path):
    result = CliRunner().invoke(cli, ["run", "--domain", "chess", "--out", str(tmp_path / "o")])
    assert result.exit_code == 2 and "navigation, function" in result.output
    result = CliRunner().invoke(cli, ["run", "--provider", "nope", "--out", str(tmp_path / "o")])
    assert result.exit_code == 2 and "anthropic, openai, example-local" in result.output
