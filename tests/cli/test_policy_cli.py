"""`currigen policy show`: formula, simplified formula, LaTeX and a standalone Python function."""

from __future__ import annotations

import math

import numpy as np
import pytest
from click.testing import CliRunner

from currigen.cli.main import cli
from currigen.gp import ADD, CONST, MUL, VAR, Tree, TreeShape, ramped_half_and_half, save_policy
from currigen.sim._reference import reference_tree_value

# ray_m90 + 2 * 3: exact folding turns the constant product into 6.
SMALL = Tree(
    np.array([ADD, VAR, MUL, CONST, CONST], dtype=np.int8),
    np.array([0, 0, 0, 2.0, 3.0], dtype=np.float64),
)


def write(tmp_path, tree: Tree, name: str = "best.json"):
    path = tmp_path / name
    save_policy(path, tree)
    return path


def run(*args):
    return CliRunner().invoke(cli, [str(a) for a in args])


def test_show_prints_size_height_formula_and_simplified_formula(tmp_path):
    result = run("policy", "show", write(tmp_path, SMALL))
    assert result.exit_code == 0, result.output
    out = result.stdout
    assert "size: 5 nodes, height 3" in out
    assert "after exact folding: 3 nodes" in out
    assert "formula: (ray_m90 + 6)" in out
    assert "simplified: ray_m90 + 6" in out


def test_show_latex_prints_the_formula_as_latex(tmp_path):
    result = run("policy", "show", write(tmp_path, SMALL), "--latex")
    assert result.exit_code == 0, result.output
    assert result.stdout.strip() == r"ray_{m90} + 6.0"


def test_a_zero_simplify_timeout_shows_the_unsimplified_form_and_says_so(tmp_path):
    result = run("policy", "show", write(tmp_path, SMALL), "--simplify-timeout", 0)
    assert result.exit_code == 0, result.output
    assert "simplified (skipped; unsimplified SymPy form)" in result.stdout


def _exported_function(source: str):
    namespace: dict = {}
    exec(compile(source, "<exported policy>", "exec"), namespace)  # test only: check the export
    return namespace["policy"]


def _same(a: float, b: float) -> bool:
    return (math.isnan(a) and math.isnan(b)) or a == b


@pytest.mark.parametrize("seed", range(4))
def test_the_exported_python_function_computes_what_the_tree_computes(tmp_path, seed):
    rng = np.random.default_rng(seed)
    # Small heights keep the test fast; a mix of full and grow trees covers every operator.
    trees = ramped_half_and_half(rng, 8, TreeShape(min_height=2, max_height=6))
    for k, tree in enumerate(trees):
        result = run("policy", "show", write(tmp_path, tree, f"p{k}.json"), "--python")
        assert result.exit_code == 0, result.output
        policy = _exported_function(result.stdout)
        for _ in range(25):
            inputs = rng.uniform(-1.5, 1.5, size=21)
            inputs[rng.random(21) < 0.1] = 0.0  # hit the protected division and log edges
            expected = reference_tree_value(tree.ops, tree.vals, inputs)
            got = policy(inputs.tolist())
            assert _same(float(got), expected), (tree.to_json(), inputs.tolist())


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


def test_a_missing_policy_file_is_a_one_line_error(tmp_path):
    result = run("policy", "show", tmp_path / "gone.json")
    assert result.exit_code == 2
    assert "gone.json" in result.stderr and "Traceback" not in result.output


def test_a_slow_simplification_is_cut_off_at_the_time_limit(tmp_path, monkeypatch):
    import time

    import currigen.gp

    def stuck(tree, names=None):
        time.sleep(30)

    monkeypatch.setattr(currigen.gp, "simplified_formula", stuck)
    started = time.monotonic()
    result = run("policy", "show", write(tmp_path, SMALL), "--simplify-timeout", 0.2)
    assert result.exit_code == 0, result.output
    assert time.monotonic() - started < 5
    assert "SymPy gave up after 0.2 s" in result.stdout
    assert "ray_m90 + 6" in result.stdout  # the unsimplified form is still shown


def test_a_policy_sympy_cannot_represent_still_shows_its_formula_and_latex_fails_cleanly(
    tmp_path,
):
    from currigen.gp import FormulaError, simplify_program, to_sympy

    for tree in ramped_half_and_half(np.random.default_rng(3), 20):
        folded = Tree(*simplify_program(tree.ops, tree.vals))
        try:
            to_sympy(folded)
        except FormulaError:
            break
    else:
        pytest.fail("the sample should hold a tree SymPy cannot represent")
    path = write(tmp_path, tree)
    result = run("policy", "show", path, "--simplify-timeout", "5")
    assert result.exit_code == 0, result.output
    assert "formula: " in result.stdout and "simplified: not available" in result.stdout
    latex = run("policy", "show", path, "--latex")
    assert latex.exit_code == 2 and "use --python" in latex.output
    assert "Traceback" not in latex.output
