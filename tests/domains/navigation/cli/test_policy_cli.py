"""`currigen policy show` and `currigen policy stats`: formulas, LaTeX, Python, glossary."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner

from currigen.cli.main import cli
from currigen.domains.navigation.sim._reference import reference_tree_value
from currigen.gp import (
    ADD,
    CONST,
    DIV,
    GT,
    IF,
    MUL,
    VAR,
    Tree,
    TreeShape,
    ramped_half_and_half,
    save_policy,
)
from formula_cases import input_vectors, real_trees, same_value

# ray_m90 + 2 * 3: exact folding turns the constant product into 6.
SMALL = Tree(
    np.array([ADD, VAR, MUL, CONST, CONST], dtype=np.int8),
    np.array([0, 0, 0, 2.0, 3.0], dtype=np.float64),
)
# (ray_0 > 7) ? ray_m90 : m_target_angle / 0.5. A finite ray_0 may exceed 7, but ray_0 never
# leaves its range [-1, 1], so within the input ranges only the else branch remains.
BRANCHY = Tree(
    np.array([IF, GT, VAR, CONST, VAR, DIV, VAR, CONST], dtype=np.int8),
    np.array([0, 0, 2, 7.0, 0, 0, 20, 0.5], dtype=np.float64),
)


def write(tmp_path, tree: Tree, name: str = "best.json"):
    path = tmp_path / name
    save_policy(path, tree)
    return path


def run(*args):
    return CliRunner().invoke(cli, [str(a) for a in args])


def test_show_prints_sizes_the_formula_the_conventions_and_the_inputs_it_reads(tmp_path):
    result = run("policy", "show", write(tmp_path, SMALL))
    assert result.exit_code == 0, result.output
    out = result.stdout
    assert "tree:    5 nodes, height 3" in out
    assert "formula: 3 nodes" in out and "equals the tree on every finite input" in out
    assert "a' = ray_m90 + 6" in out
    assert "every division x/y is 1 where y = 0" in out
    assert "Inputs (1 of 21" in out
    assert "ray_m90" in out and "wall distance along the ray at -90° (right), now" in out
    assert "not available" not in out


def test_show_points_out_the_smaller_formula_within_the_input_ranges(tmp_path):
    path = write(tmp_path, BRANCHY)
    out = run("policy", "show", path).stdout
    assert "(m_target_angle/0.5 if" not in out  # a ternary prints with its condition
    assert "ray_m90 if ray_0 > 7 else m_target_angle/0.5" in out
    assert "3 nodes with --inputs in-range" in out
    narrow = run("policy", "show", path, "--inputs", "in-range").stdout
    assert "a' = m_target_angle/0.5" in narrow and "within its range" in narrow
    assert "ray_0" not in narrow.split("Inputs")[1]


def test_show_latex_prints_only_the_latex(tmp_path):
    result = run("policy", "show", write(tmp_path, SMALL), "--latex")
    assert result.exit_code == 0, result.output
    assert result.stdout.strip() == r"r_{-90} + 6"


def test_show_wraps_a_long_formula_to_the_width(tmp_path):
    tree = max(real_trees(), key=lambda t: t.size)
    out = run("policy", "show", write(tmp_path, tree), "--width", 60, "--simplify-timeout", 0)
    lines = out.stdout.split("a' = ", 1)[1].split("\n\n", 1)[0].splitlines()
    assert len(lines) > 5
    assert all(len(line) <= 60 or len(line.split()) <= 2 for line in lines)


def test_a_zero_simplify_timeout_shows_the_exact_rewriting_and_says_so(tmp_path):
    result = run("policy", "show", write(tmp_path, SMALL), "--simplify-timeout", 0)
    assert result.exit_code == 0, result.output
    assert "by exact rewriting" in result.stdout and "SymPy not tried" in result.stdout


def test_a_slow_sympy_is_cut_off_at_the_time_limit_and_the_exact_formula_shown(
    tmp_path, monkeypatch
):
    import time

    import currigen.gp._formula

    def stuck(node, space=None):
        time.sleep(30)

    monkeypatch.setattr(currigen.gp._formula, "to_sympy", stuck)
    started = time.monotonic()
    result = run("policy", "show", write(tmp_path, SMALL), "--simplify-timeout", 0.3)
    assert result.exit_code == 0, result.output
    assert time.monotonic() - started < 10
    assert "SymPy did not finish within the time limit" in result.stdout
    assert "a' = ray_m90 + 6" in result.stdout
    latex = run("policy", "show", write(tmp_path, SMALL), "--latex", "--simplify-timeout", 0.3)
    assert latex.exit_code == 0 and latex.stdout.strip() == r"r_{-90} + 6"


def test_every_real_policy_shows_a_formula_and_latex(tmp_path):
    for k, tree in enumerate(real_trees()[:4]):
        path = write(tmp_path, tree, f"p{k}.json")
        text = run("policy", "show", path, "--simplify-timeout", 0.5)
        assert text.exit_code == 0 and "a' = " in text.stdout, text.output
        latex = run("policy", "show", path, "--latex", "--simplify-timeout", 0.5)
        assert latex.exit_code == 0 and latex.stdout.strip(), latex.output


def _exported_function(source: str):
    namespace: dict = {}
    exec(compile(source, "<exported policy>", "exec"), namespace)  # test only: check the export
    return namespace["policy"]


@pytest.mark.parametrize("seed", range(3))
def test_the_exported_python_function_computes_what_the_tree_computes(tmp_path, seed):
    rng = np.random.default_rng(seed)
    trees = ramped_half_and_half(rng, 8, TreeShape(min_height=2, max_height=6))
    for k, tree in enumerate(trees):
        result = run("policy", "show", write(tmp_path, tree, f"p{k}.json"), "--python",
                     "--inputs", "any")  # fmt: skip
        assert result.exit_code == 0, result.output
        policy = _exported_function(result.stdout)
        for inputs in input_vectors(rng, "any", 25):
            expected = reference_tree_value(tree.ops, tree.vals, inputs)
            got = policy(inputs.tolist())
            assert same_value(float(got), expected), (tree.to_json(), inputs.tolist())


def test_the_exported_python_states_its_formula_and_domain(tmp_path):
    source = run("policy", "show", write(tmp_path, SMALL), "--python").stdout
    assert "a' = ray_m90 + 6" in source and "every finite input" in source
    assert _exported_function(source)([1.0] + [0.0] * 20) == 7.0


def test_latex_and_python_together_are_refused(tmp_path):
    result = run("policy", "show", write(tmp_path, SMALL), "--latex", "--python")
    assert result.exit_code == 2
    assert result.stderr.strip().startswith("Error: --latex and --python exclude each other")


def test_a_bad_policy_file_is_a_one_line_error(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text('{"tree": {"prefix": []}}')
    result = run("policy", "show", bad)
    assert result.exit_code == 2, result.output
    assert "Traceback" not in result.output
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("Error: ") and "bad.json" in lines[0]


def test_show_on_a_run_folder_prints_the_formula_of_its_best_json(tmp_path):
    by_file = run("policy", "show", write(tmp_path, SMALL), "--python")
    by_folder = run("policy", "show", tmp_path, "--python")
    assert by_file.exit_code == 0 and by_folder.exit_code == 0, by_folder.output
    assert by_folder.stdout == by_file.stdout and "ray_m90 + 6" in by_folder.stdout


def test_a_missing_policy_file_is_a_one_line_error(tmp_path):
    result = run("policy", "show", tmp_path / "gone.json")
    assert result.exit_code == 2
    assert "gone.json" in result.stderr and "Traceback" not in result.output


def test_a_policy_with_an_infinite_folded_constant_still_prints_formula_and_latex(tmp_path):
    # ray_m90 * (1 / 1e-320): the folded constant overflows to inf, which SymPy cannot hold.
    tree = Tree(np.array([MUL, VAR, DIV, CONST, CONST], np.int8), np.array([0, 0, 0, 1, 1e-320]))
    path = write(tmp_path, tree)
    result = run("policy", "show", path)
    assert result.exit_code == 0 and "a' = ray_m90*inf" in result.stdout, result.output
    latex = run("policy", "show", path, "--latex")
    assert latex.exit_code == 0 and r"\infty" in latex.stdout


def _run_dir(tmp_path) -> Path:
    """A run-shaped folder: a final best.json and two stages with archives."""
    from currigen.gp import TreeGenotype
    from currigen.qd import ArchiveSnapshot, Elite

    trees = real_trees()
    root = tmp_path / "run"
    root.mkdir()
    save_policy(root / "best.json", trees[0])
    for stage in (1, 2):
        folder = root / "stages" / f"stage_{stage:02d}"
        folder.mkdir(parents=True)
        save_policy(folder / "best.json", trees[stage])
        zero = np.zeros(1)
        elites = tuple(Elite(trees[3 + i], 0.1 * i, np.zeros(2), i, zero, zero) for i in range(3))
        ArchiveSnapshot(elites=elites).save(folder / "archive.json", TreeGenotype())
    return root


def test_stats_measures_every_policy_of_a_run_and_writes_json(tmp_path):
    out = tmp_path / "stats.json"
    result = run("policy", "stats", _run_dir(tmp_path), "--elites", 2, "--simplify-timeout", 0.2,
                 "--json", out)  # fmt: skip
    assert result.exit_code == 0, result.output
    table = result.stdout
    for kind, count in (("final", 1), ("stage", 2), ("elite", 4), ("all", 7)):
        row = next(line for line in table.splitlines() if line.startswith(kind))
        assert row.split()[1] == str(count) and row.split()[2] == "100%"
    data = json.loads(out.read_text())
    assert len(data["policies"]) == 7 and data["settings"]["elites"] == 2
    for record in data["policies"]:
        assert record["printed"] and record["nodes"] <= record["tree_nodes"]
        assert math.isfinite(record["seconds"])


def test_stats_on_a_folder_without_policies_says_what_to_pass(tmp_path):
    result = run("policy", "stats", tmp_path)
    assert result.exit_code == 2 and "no best.json" in result.stderr
