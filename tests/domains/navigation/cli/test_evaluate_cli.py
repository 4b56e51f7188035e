"""`currigen evaluate`: a saved policy's per-arena results, as a table or as one JSON object."""

from __future__ import annotations

import json

import numpy as np
import pytest
from navigation_cli_helpers import assert_one_line_error, run

from currigen.domains.navigation.arena import load_builtin
from currigen.domains.navigation.sim import evaluate_trees
from currigen.gp import ADD, CONST, MUL, TANH, VAR, Tree, save_policy

# tanh(ray_0 * 2 + angle): a small tree that steers towards the target.
TREE = Tree(
    np.array([ADD, MUL, VAR, CONST, TANH, VAR], dtype=np.int8),
    np.array([0, 0, 2, 2.0, 0, 6], dtype=np.float64),
)


@pytest.fixture
def policy_file(tmp_path):
    path = tmp_path / "best.json"
    save_policy(path, TREE, fitness=0.5, source="test")
    return path


def test_json_output_is_one_object_matching_the_simulator(policy_file):
    result = run("evaluate", policy_file, "--arenas", "builtin:test", "--json")
    assert result.exit_code == 0, result.output
    report = json.loads(result.stdout)  # nothing but the object on stdout
    arenas = load_builtin("test")
    batch = evaluate_trees([TREE], arenas)
    keys = {"profile", "arenas", "mean_fitness", "mean_final_distance", "reached_fraction"}
    assert set(report) == keys and report["profile"] == "paper"
    assert [r["name"] for r in report["arenas"]] == [a.name for a in arenas]
    assert [r["fitness"] for r in report["arenas"]] == batch.fitness[0].tolist()
    assert [r["final_distance"] for r in report["arenas"]] == batch.final_distance[0].tolist()
    assert [r["reached"] for r in report["arenas"]] == batch.reached[0].tolist()
    assert [r["mean_d"] for r in report["arenas"]] == batch.mean_distance[0].tolist()
    gaps = batch.final_position[0] - np.array([a.target for a in arenas])
    assert [[r["dx"], r["dy"]] for r in report["arenas"]] == gaps.tolist()
    assert report["mean_fitness"] == pytest.approx(batch.fitness[0].mean())
    assert report["mean_final_distance"] == pytest.approx(batch.final_distance[0].mean())
    assert report["reached_fraction"] == pytest.approx(batch.reached[0].mean())


def test_the_table_lists_every_arena_and_the_means(policy_file):
    result = run("evaluate", policy_file, "--arenas", "builtin:expert")
    assert result.exit_code == 0, result.output
    for arena in load_builtin("expert"):
        assert arena.name in result.stdout
    header = next(line for line in result.stdout.splitlines() if "arena" in line)
    assert header.replace("┃", " ").split() == ["arena", "f", "d(600)", "(m)", "reached"]
    assert "mean" in result.stdout and "f = 0.9 d(600) + 0.1 mean distance" in result.stdout


def test_a_policy_trained_by_train_can_be_evaluated(tmp_path):
    out = tmp_path / "t"
    assert run("train", "--arenas", "builtin:expert", "--evals", 100, "--out", out).exit_code == 0
    result = run("evaluate", out / "best.json", "--arenas", "builtin:expert", "--json")
    assert result.exit_code == 0
    trained = json.loads((out / "result.json").read_text())
    rows = json.loads(result.stdout)["arenas"]
    assert [{k: r[k] for k in trained["arenas"][0]} for r in rows] == trained["arenas"]


def test_a_missing_policy_file_is_a_one_line_error(tmp_path):
    result = run("evaluate", tmp_path / "none.json", "--arenas", "builtin:test")
    assert_one_line_error(result, "none.json", "best.json")


@pytest.mark.parametrize(
    "content, fragment",
    [
        ("{oops", "not a JSON policy file"),
        ('{"tree": {"prefix": [["frobnicate"]]}}', "frobnicate"),
        ("[1, 2]", "not a policy object"),
        ('{"tree": {"prefix": [["add"], ["var", 1]]}}', ""),
    ],
)
def test_a_bad_policy_file_is_a_one_line_error_naming_the_file(tmp_path, content, fragment):
    bad = tmp_path / "bad.json"
    bad.write_text(content)
    result = run("evaluate", bad, "--arenas", "builtin:test")
    assert_one_line_error(result, "bad.json", fragment)


def test_a_run_folder_stands_for_its_best_json(policy_file):
    by_file = run("evaluate", policy_file, "--arenas", "builtin:classic", "--json")
    by_folder = run("evaluate", policy_file.parent, "--arenas", "builtin:classic", "--json")
    assert by_file.exit_code == 0 and by_folder.exit_code == 0, by_folder.output
    assert json.loads(by_folder.stdout) == json.loads(by_file.stdout)


def test_a_folder_without_a_best_json_says_what_to_pass(tmp_path):
    (tmp_path / "other.json").write_text("{}")
    result = run("evaluate", tmp_path, "--arenas", "builtin:test")
    assert_one_line_error(result, "is a folder without a best.json", "currigen run")


def test_a_missing_arena_file_is_a_one_line_error(policy_file, tmp_path):
    result = run("evaluate", policy_file, "--arenas", tmp_path / "missing.txt", "--json")
    assert_one_line_error(result, "missing.txt", "does not exist")
    assert result.stdout == ""


def test_an_invalid_arena_grid_is_a_one_line_error_with_its_line(policy_file, tmp_path):
    bad = tmp_path / "arenas.txt"
    bad.write_text("# header\nshort eeee|ssss\n")
    result = run("evaluate", policy_file, "--arenas", bad)
    assert_one_line_error(result, "line 2", "short", "currigen arena check")


def test_an_arena_file_with_only_comments_is_a_one_line_error(policy_file, tmp_path):
    empty = tmp_path / "empty.txt"
    empty.write_text("# nothing here\n\n")
    result = run("evaluate", policy_file, "--arenas", empty)
    assert_one_line_error(result, "holds no arenas")
