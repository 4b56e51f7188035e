"""`--profile` of run, train and evaluate: recorded where the results are, followed on resume."""

from __future__ import annotations

import json

from click.testing import CliRunner

from currigen.cli.main import cli


def run(*args):
    return CliRunner().invoke(cli, [str(a) for a in args])


def test_train_under_jgea_records_its_profile_and_evaluate_follows_it(tmp_path):
    out = tmp_path / "t"
    args = ["train", "--profile", "jgea", "--arenas", "builtin:jgea-train", "--evals", 60]
    result = run(*args, "--seed", 2, "--out", out)
    assert result.exit_code == 0, result.output
    assert json.loads((out / "result.json").read_text())["profile"] == "jgea"
    assert json.loads((out / "best.json").read_text())["profile"] == "jgea"
    evaluated = run("evaluate", out, "--arenas", "builtin:jgea-train", "--json")
    assert evaluated.exit_code == 0, evaluated.output
    report = json.loads(evaluated.stdout)
    trained = json.loads((out / "result.json").read_text())["arenas"]
    assert report["profile"] == "jgea"
    assert [r["fitness"] for r in report["arenas"]] == [r["fitness"] for r in trained]


def test_a_run_records_its_profile_in_config_and_summary_and_its_policies(tmp_path):
    out = tmp_path / "r"
    result = run(
        "run",
        "--profile",
        "jgea",
        "--teacher",
        "file:builtin:jgea-train",
        "--test-arenas",
        "builtin:jgea-test",
        "--stages",
        1,
        "--evals",
        40,
        "--out",
        out,
        "-q",
        "--no-report",
    )
    assert result.exit_code == 0, result.output
    assert json.loads((out / "config.json").read_text())["optimizer"] == {"profile": "jgea"}
    summary = json.loads((out / "summary.json").read_text())
    assert summary["config"]["optimizer"]["profile"] == "jgea"
    assert json.loads((out / "best.json").read_text())["profile"] == "jgea"
    resumed = run("resume", out, "-q", "--no-report")  # the recorded profile, nothing to add
    assert resumed.exit_code == 0, resumed.output


def test_an_unknown_profile_is_bad_input_that_lists_the_known_ones(tmp_path):
    for args in (
        ["train", "--profile", "java", "--arenas", "builtin:expert", "--out", tmp_path / "t"],
        ["evaluate", "--tree", "x0", "--profile", "java", "--arenas", "builtin:expert"],
        ["run", "--profile", "java", "--stages", 1, "--evals", 10, "--out", tmp_path / "r"],
    ):
        result = run(*args)
        assert result.exit_code == 2, (args, result.output)
        assert "paper, jgea, jgea-jan29" in result.output, result.output
        assert "Traceback" not in result.output


def test_a_jgea_policy_files_formula_is_its_tree_in_jgea_syntax(tmp_path):
    from currigen.gp import load_policy
    from currigen.gp._jgea_syntax import to_jgea_string

    out = tmp_path / "t"
    args = ["train", "--profile", "jgea", "--arenas", "builtin:jgea-train", "--evals", 30]
    assert run(*args, "--out", out).exit_code == 0
    written = json.loads((out / "best.json").read_text())
    assert written["formula"] == to_jgea_string(load_policy(out / "best.json").tree)
