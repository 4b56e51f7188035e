"""The installed example domain tells people about its runs through its own view: the progress
line, the report, the estimate, and trees scored by currigen's GP evaluator."""

from __future__ import annotations

import io

import numpy as np
import pytest
from rich.console import Console

from currigen.cli._progress import RunProgress
from currigen.curriculum import RunConfig, run_curriculum
from currigen.domains import domain_view
from currigen.estimate import calibrate, estimate_run
from currigen.estimate._images import feedback_image_sizes
from currigen.gp import ADD, CONST, MUL, VAR, Tree, TreeFormatError, tree_values
from currigen.report import write_report


@pytest.fixture(scope="module")
def function_run(example_plugin, tmp_path_factory):
    out = tmp_path_factory.mktemp("function") / "run"
    config = RunConfig(
        teacher="random", domain="function", stages=2, evaluations=60, seed=2,
        optimizer={"n_pop": 20, "n_batch": 20},
    )  # fmt: skip
    assert run_curriculum(config, out).status == "complete"
    return out


def test_the_example_scores_its_one_input_trees_with_the_gp_evaluator(example_plugin):
    from currigen_example.function import FunctionProblem
    from currigen_example.function._domain import X

    tree = Tree(np.array([ADD, MUL, VAR, VAR, CONST], np.int8), np.array([0, 0, 0, 0, 0.5]))
    assert np.array_equal(tree_values([tree], X[None, :])[0], X * X + 0.5)
    trees = FunctionProblem.genotype.random(np.random.default_rng(1), 30)
    assert {int(v) for t in trees for v in t.vals[t.ops == VAR]} == {0}
    with pytest.raises(TreeFormatError, match="input index in 0..0"):
        tree_values([Tree(np.array([VAR], np.int8), np.array([1.0]))], X[None, :])


def test_the_progress_line_names_the_quality_as_the_example_does(example_plugin):
    console = Console(file=io.StringIO(), force_terminal=True, width=100, color_system=None)
    progress = RunProgress(RunConfig(domain="function", stages=2), console=console)
    progress.run_started("run", 2, 1)
    progress.stage_started(1, ["s0"], 10)
    progress.optimizer_progress(1, 5, 10, [0.25])
    assert progress._detail_text() == "5/10 evals · gap 0.250"
    progress.stop()


def test_the_report_reads_the_examples_rule_words_and_formula(function_run):
    html = write_report(function_run).read_text()
    assert "matched when the formula stays within 0.05" in html
    assert "test target curves" in html and "y = " in html
    assert "arena" not in html.lower() and "d(600)" not in html and "robot" not in html


def test_the_estimate_sizes_the_examples_pictures_and_times_its_optimizer(example_plugin):
    config = RunConfig(domain="function", feedback="npb", stages=3, evaluations=40)
    assert feedback_image_sizes(config, 2) == [(320, 160), (320, 160)]
    calibration = calibrate("function")
    assert calibration is not None and calibration.seconds_per_episode > 0
    estimate = estimate_run(config, calibration=calibration)
    assert estimate.episodes == 40 * (1 + 2 + 3) and estimate.optimizer_s > 0


def test_the_view_is_the_examples_own_and_its_typical_cases_are_not_its_test_set(example_plugin):
    view = domain_view("function")
    assert type(view).__name__ == "FunctionView" and view.solved_rule().word == "matched"
    typical = {c.coefficients for c in view.typical_cases(6)}
    from currigen_example.function._domain import HELD_OUT

    assert not typical & set(HELD_OUT.values())
