"""A run's curriculum as arenas: ``run:DIR`` wherever arenas are read, and ``arena export``."""

from __future__ import annotations

import json
import shutil

import pytest
from click.testing import CliRunner

from currigen.cli.main import cli
from currigen.domains.navigation.arena import load_arenas, resolve_arenas


def _invoke(*args):
    return CliRunner().invoke(cli, [str(a) for a in args])


@pytest.fixture(scope="module")
def finished_run(tmp_path_factory):
    """A complete 3-stage run of the random teacher."""
    out = tmp_path_factory.mktemp("curricula") / "run"
    result = _invoke("run", "--teacher", "random", "--stages", 3, "--evals", 60, "--quiet",
                     "--no-report", "--out", out)  # fmt: skip
    assert result.exit_code == 0, result.output
    return out


def _recorded_cases(run) -> list[tuple[str, str]]:
    summary = json.loads((run / "summary.json").read_text())
    return [(s["case_name"], s["case"]) for s in summary["stages"]]


def test_export_writes_the_curriculum_in_order_with_stage_and_source_and_check_accepts_it(
    finished_run, tmp_path
):
    out = tmp_path / "c.txt"
    result = _invoke("arena", "export", finished_run, "--out", out)
    assert result.exit_code == 0, result.output
    assert result.output.strip() == f"wrote the 3 arenas of {finished_run} to {out}"
    arenas = load_arenas(out)
    assert [(a.name, a.grid) for a in arenas] == _recorded_cases(finished_run)
    lines = [line for line in out.read_text().splitlines() if not line.startswith("#")]
    for stage, line in enumerate(lines, start=1):
        assert line.endswith(f"  # stage {stage}, source: random")
    check = _invoke("arena", "check", out)
    assert check.exit_code == 0 and check.output.count("OK ") == 3


def test_run_dir_specs_give_the_same_arenas_as_the_exported_file(finished_run, tmp_path):
    _invoke("arena", "export", finished_run, "--out", tmp_path / "c.txt")
    exported = [(a.name, a.grid) for a in load_arenas(tmp_path / "c.txt")]
    for spec in (f"run:{finished_run}", str(finished_run)):
        assert [(a.name, a.grid) for a in resolve_arenas(spec)] == exported
    check = _invoke("arena", "check", f"run:{finished_run}")
    assert check.exit_code == 0 and check.output.count("OK ") == 3
    show = _invoke("arena", "show", f"run:{finished_run}", "--out", tmp_path / "c.png")
    assert show.exit_code == 0 and (tmp_path / "c.png").read_bytes()[:4] == b"\x89PNG"


def test_train_evaluate_teacher_and_test_arenas_all_take_run_dir(finished_run, tmp_path):
    spec = f"run:{finished_run}"
    trained = _invoke("train", "--arenas", spec, "--evals", 20, "--out", tmp_path / "t")
    assert trained.exit_code == 0, trained.output
    names = json.loads((tmp_path / "t" / "result.json").read_text())["arena_names"]
    assert names == ["s0", "s1", "s2"]
    scored = _invoke("evaluate", finished_run / "best.json", "--arenas", spec, "--json")
    assert [r["name"] for r in json.loads(scored.stdout)["arenas"]] == ["s0", "s1", "s2"]
    again = tmp_path / "again"
    rerun = _invoke("run", "--teacher", f"file:{spec}", "--test-arenas", spec, "--stages", 3,
                    "--evals", 20, "--quiet", "--no-report", "--out", again)  # fmt: skip
    assert rerun.exit_code == 0, rerun.output
    config = json.loads((again / "config.json").read_text())
    # Absolute, so that `currigen resume` works from any directory.
    assert config["teacher"] == f"file:run:{finished_run.resolve()}"
    assert config["test_cases"] == f"run:{finished_run.resolve()}"
    assert _recorded_cases(again) == _recorded_cases(finished_run)
    summary = json.loads((again / "summary.json").read_text())
    assert [c["name"] for c in summary["stages"][-1]["metrics"]["test"]] == ["s0", "s1", "s2"]


def test_an_unfinished_run_or_a_folder_that_is_no_run_gets_one_line_naming_the_fix(
    finished_run, tmp_path
):
    unfinished = tmp_path / "unfinished"
    shutil.copytree(finished_run, unfinished)
    summary = json.loads((unfinished / "summary.json").read_text())
    summary["status"], summary["stages"] = "running", summary["stages"][:1]
    (unfinished / "summary.json").write_text(json.dumps(summary))
    (tmp_path / "empty").mkdir()
    cases = [
        (unfinished, f"finish it with `currigen resume {unfinished}`"),
        (tmp_path / "empty", "start a run with `currigen run --out DIR`"),
        (tmp_path / "missing", "does not exist; give the folder of a run"),
    ]
    for folder, fix in cases:
        export = ("arena", "export", folder, "--out", tmp_path / "x.txt")
        evaluate = ("evaluate", finished_run / "best.json", "--arenas", f"run:{folder}")
        for args in (export, evaluate):
            result = _invoke(*args)
            assert result.exit_code != 0
            assert result.output.startswith("Error: ") and result.output.count("\n") == 1
            assert fix in result.output
    assert "(1 of 3 stages done)" in _invoke("arena", "check", f"run:{unfinished}").output
    assert not (tmp_path / "x.txt").exists()


def test_a_run_trains_the_builtin_set_a_file_teacher_names(tmp_path, monkeypatch):
    from currigen.domains.navigation.arena import load_builtin

    monkeypatch.chdir(tmp_path)  # builtin:expert must not be read as a path
    out = tmp_path / "r"
    args = ["run", "--teacher", "file:builtin:expert", "--stages", "2", "--evals", "3"]
    result = CliRunner().invoke(cli, [*args, "--out", str(out), "--quiet", "--no-report"])
    assert result.exit_code == 0, result.output
    config = json.loads((out / "config.json").read_text())
    assert config["teacher"] == "file:builtin:expert"
    first = load_builtin("expert")[0]
    assert json.loads((out / "stages/stage_01/case.json").read_text())["case"] == first.grid
