"""`currigen train`: one MAP-Elites stage from the command line, its output folder and errors."""

from __future__ import annotations

import json

import numpy as np
import pytest
from navigation_cli_helpers import assert_one_line_error, run

from currigen.domains.navigation.sim import evaluate_trees
from currigen.gp import TreeGenotype, load_policy
from currigen.qd import ArchiveSnapshot

EMPTY = "e" * 15


def grid(start: tuple[int, int], target: tuple[int, int], walls: dict[int, str] = ()) -> str:
    rows = [list(EMPTY) for _ in range(15)]
    for r, row in dict(walls).items():
        rows[r] = list(row)
    rows[start[0]][start[1]] = "s"
    rows[target[0]][target[1]] = "t"
    return "|".join("".join(r) for r in rows)


BARRIER = "eeeewwwwwwweeee"


@pytest.fixture
def bag_file(tmp_path):
    path = tmp_path / "bag.txt"
    path.write_text(
        "# two training arenas\n"
        f"open {grid((12, 2), (2, 12))}\n"
        f"barrier {grid((12, 7), (2, 7), {7: BARRIER})}\n"
    )
    return path


def test_train_writes_the_policy_results_archive_progression_and_both_plots(bag_file, tmp_path):
    out = tmp_path / "out"
    result = run("train", "--arenas", bag_file, "--evals", 200, "--seed", 3, "--out", out)
    assert result.exit_code == 0, result.output
    for name in ("best.json", "result.json", "archive.json", "progression.json"):
        assert (out / name).is_file(), name
    for name in ("progression.png", "trajectories.png"):
        assert (out / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert not list(out.glob(".*.tmp")), "temporary files must not be left behind"

    res = json.loads((out / "result.json").read_text())
    assert [a["name"] for a in res["arenas"]] == ["open", "barrier"]
    assert set(res["arenas"][0]) == {"name", "fitness", "final_distance", "reached"}
    assert res["evaluations"] == 200 and res["seed"] == 3
    assert len(res["descriptors"]) == 2
    assert res["episodes_simulated"] <= 200 * 2 and res["wall_time_s"] > 0
    assert res["fitness"] == pytest.approx(np.mean([a["fitness"] for a in res["arenas"]]))

    policy = load_policy(out / "best.json")
    assert policy.meta["fitness"] == res["fitness"]
    assert policy.meta["arena_names"] == ["open", "barrier"]
    assert policy.meta["seed"] == 3 and policy.meta["evaluations"] == 200

    progression = json.loads((out / "progression.json").read_text())
    assert progression["arena_names"] == ["open", "barrier"]
    assert progression["evaluations"][-1] == 200
    assert np.array(progression["quality"]).shape == (2, 2)  # 2 iterations x 2 arenas
    assert (
        ArchiveSnapshot.load(out / "archive.json", TreeGenotype()).best().fitness == res["fitness"]
    )
    assert str(out) in result.stdout and "barrier" in result.stdout


def test_the_saved_policy_scores_what_result_json_reports(bag_file, tmp_path):
    from currigen.domains.navigation.arena import resolve_arenas

    out = tmp_path / "out"
    assert run("train", "--arenas", bag_file, "--evals", 200, "--out", out).exit_code == 0
    res = json.loads((out / "result.json").read_text())
    batch = evaluate_trees([load_policy(out / "best.json").tree], resolve_arenas(str(bag_file)))
    assert batch.fitness[0].tolist() == [a["fitness"] for a in res["arenas"]]
    assert batch.reached[0].tolist() == [a["reached"] for a in res["arenas"]]


def test_train_with_the_same_seed_twice_gives_the_same_policy_and_fitness(bag_file, tmp_path):
    for name in ("a", "b"):
        args = (
            "train",
            "--arenas",
            bag_file,
            "--evals",
            200,
            "--seed",
            5,
            "--out",
            tmp_path / name,
        )
        assert run(*args).exit_code == 0
    a, b = (json.loads((tmp_path / n / "result.json").read_text()) for n in ("a", "b"))
    assert a["fitness"] == b["fitness"] and a["arenas"] == b["arenas"]
    assert load_policy(tmp_path / "a/best.json").tree == load_policy(tmp_path / "b/best.json").tree


def test_init_from_warm_starts_so_the_new_stage_is_no_worse_on_the_same_bag(bag_file, tmp_path):
    first, second = tmp_path / "first", tmp_path / "second"
    assert run("train", "--arenas", bag_file, "--evals", 200, "--out", first).exit_code == 0
    result = run("train", "--arenas", bag_file, "--evals", 100, "--seed", 1,
                 "--init-from", first, "--out", second)  # fmt: skip
    assert result.exit_code == 0, result.output
    before = json.loads((first / "result.json").read_text())["fitness"]
    after = json.loads((second / "result.json").read_text())
    # The previous elites are re-evaluated on the same bag, so s* can only stay or improve.
    assert after["fitness"] <= before
    assert after["init_from"] == str(first)


def test_train_refuses_a_folder_holding_a_previous_result_unless_forced(bag_file, tmp_path):
    out = tmp_path / "out"
    assert run("train", "--arenas", bag_file, "--evals", 100, "--out", out).exit_code == 0
    again = run("train", "--arenas", bag_file, "--evals", 100, "--out", out)
    assert_one_line_error(again, "previous train result", "--force")
    forced = run("train", "--arenas", bag_file, "--evals", 100, "--seed", 9, "--out", out,
                 "--force")  # fmt: skip
    assert forced.exit_code == 0, forced.output
    assert json.loads((out / "result.json").read_text())["seed"] == 9


def test_train_runs_on_a_builtin_arena_set(tmp_path):
    result = run("train", "--arenas", "builtin:classic", "--evals", 100, "--out", tmp_path / "o")
    assert result.exit_code == 0, result.output
    res = json.loads((tmp_path / "o/result.json").read_text())
    assert len(res["arenas"]) >= 2 and res["arenas_spec"] == "builtin:classic"


@pytest.mark.parametrize("evals", ["0", "-5"])
def test_train_rejects_a_budget_below_one_evaluation(bag_file, tmp_path, evals):
    result = run("train", "--arenas", bag_file, "--evals", evals, "--out", tmp_path / "o")
    assert_one_line_error(result, "--evals must be at least 1", evals)
    assert not (tmp_path / "o").exists()


def test_train_names_a_missing_arena_file_and_suggests_builtin_sets(tmp_path):
    result = run("train", "--arenas", tmp_path / "nope.txt", "--out", tmp_path / "o")
    assert_one_line_error(result, "nope.txt", "does not exist", "builtin:")


def test_train_reports_a_bad_arena_file_with_its_line_number_and_the_check_command(tmp_path):
    bad = tmp_path / "bad.txt"
    bad.write_text(
        f"ok {grid((1, 1), (13, 13))}\ntwo_starts {grid((1, 1), (13, 13)).replace('e', 's', 1)}\n"
    )
    result = run("train", "--arenas", bad, "--evals", 10, "--out", tmp_path / "o")
    assert_one_line_error(result, "line 2", "two_starts", "currigen arena check")


def test_train_reports_an_unknown_builtin_set_with_the_valid_names(tmp_path):
    result = run("train", "--arenas", "builtin:nope", "--out", tmp_path / "o")
    assert_one_line_error(result, "nope", "expert")


def test_init_from_a_folder_without_an_archive_is_a_clear_error(bag_file, tmp_path):
    (tmp_path / "empty").mkdir()
    result = run("train", "--arenas", bag_file, "--evals", 10, "--init-from", tmp_path / "empty",
                 "--out", tmp_path / "o")  # fmt: skip
    assert_one_line_error(result, "archive.json", "--out folder of an earlier")


def test_init_from_a_damaged_archive_is_a_clear_error(bag_file, tmp_path):
    (tmp_path / "prev").mkdir()
    (tmp_path / "prev/archive.json").write_text("{not json")
    result = run("train", "--arenas", bag_file, "--evals", 10, "--init-from", tmp_path / "prev",
                 "--out", tmp_path / "o")  # fmt: skip
    assert_one_line_error(result, "archive.json")


def test_train_piped_to_a_log_prints_plain_lines_and_no_progress_bar(tmp_path):
    result = run("train", "--arenas", "builtin:classic", "--evals", 100, "--out", tmp_path / "o")
    assert result.exit_code == 0, result.output
    assert "━" not in result.stderr and "\x1b" not in result.stderr
    assert "train: 100 of 100 evaluations · best f " in result.stderr


def test_a_piped_stage_says_where_it_is_at_least_every_30_seconds():
    import io

    from rich.console import Console

    from currigen.domains.navigation.cli._common import stage_progress
    from currigen.qd import IterationInfo

    buffer, t = io.StringIO(), [0.0]
    err = Console(file=buffer, force_terminal=False, width=80)
    with stage_progress(1000, description="train", console_=err, now=lambda: t[0]) as tick:
        for evals in range(100, 1001, 100):
            t[0] += 12.0  # 120 s in all: lines at 36, 72 and 108 s, then the last one
            quality = np.zeros(1)
            tick(
                IterationInfo(
                    evals, 1000, best_fitness=0.5, best_case_quality=quality, archive_size=3
                )
            )
    lines = buffer.getvalue().splitlines()
    assert len(lines) == 4, lines
    assert lines[-1] == "train: 1,000 of 1,000 evaluations · best f 0.5000 · 0:02:00 elapsed"
