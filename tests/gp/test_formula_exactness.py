"""Printed formulas compute what the tree computes, protected cases included.

Three claims, each checked against the tree interpreters on many input vectors that hit the
protected cases on purpose (see ``formula_cases.py``):

- the exact rewriting (``simplify_for_display``) and the Python export return the
  interpreter's value bit for bit on every input of their domain;
- the interval bounds behind the rewriting contain every value a node takes;
- the SymPy form equals the tree on real inputs (SymPy reorders floating-point operations, so
  it is compared to 1e-9, and it must take the same branches).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from currigen.domains.navigation._inputs import NAVIGATION_INPUTS as NAV
from currigen.domains.navigation.sim._reference import reference_tree_value
from currigen.domains.navigation.sim._single import kernel_tree_value
from currigen.gp import Tree, readable_formula, simplify_for_display, to_python
from currigen.gp._intervals import apply, constant, input_box
from currigen.gp._nodes import Node, to_node
from currigen.gp._program_print import PYTHON_HELPERS
from currigen.gp._simplify import display_node
from formula_cases import input_vectors, random_trees, real_trees, same_value

DOMAINS = ("any", "finite", "in-range")
REAL = real_trees()


def _trees(seed: int) -> list[Tree]:
    return random_trees(seed, 40) + REAL


@pytest.mark.parametrize("domain", DOMAINS)
def test_exact_rewriting_returns_the_interpreters_value_bit_for_bit_on_its_domain(domain):
    rng = np.random.default_rng(11)
    shrunk = 0
    for tree in _trees(1):
        ops, vals = simplify_for_display(tree.ops, tree.vals, domain, space=NAV)
        shrunk += len(ops) < tree.size
        for inputs in input_vectors(rng, domain, 40):
            want = reference_tree_value(tree.ops, tree.vals, inputs)
            got = reference_tree_value(ops, vals, inputs)
            assert same_value(got, want), (domain, tree.to_json(), inputs.tolist())
    assert shrunk > 20  # the rewriting did something to most trees


def test_the_simulator_kernel_agrees_with_the_rewritten_program():
    rng = np.random.default_rng(12)
    for tree in REAL[:8]:
        ops, vals = simplify_for_display(tree.ops, tree.vals, "finite", space=NAV)
        for inputs in input_vectors(rng, "finite", 10):
            want = kernel_tree_value(tree.ops, tree.vals, inputs)
            assert same_value(kernel_tree_value(ops, vals, inputs), want)


def test_narrower_domains_give_smaller_formulas_on_real_policies():
    sizes = {
        d: np.median([len(simplify_for_display(t.ops, t.vals, d, space=NAV)[0]) for t in REAL])
        for d in DOMAINS
    }
    assert np.median([t.size for t in REAL]) > sizes["any"] >= sizes["finite"]
    assert sizes["finite"] > sizes["in-range"]


def _bounded_values(node: Node, box, inputs) -> tuple[float, object]:
    """(value, interval) of ``node``, asserting that every subtree's value lies in its bounds."""
    if node.op == 11:  # CONST
        return node.value, constant(node.value)
    if node.op == 12:  # VAR
        return float(inputs[int(node.value)]), box[int(node.value)]
    pairs = [_bounded_values(child, box, inputs) for child in node.children]
    values = [p[0] for p in pairs] + [pairs[0][0]] * (3 - len(pairs))
    bounds = [p[1] for p in pairs] + [pairs[0][1]] * (3 - len(pairs))
    from currigen.gp._scalar import apply_op

    value = apply_op(node.op, *values)
    bound = apply(node.op, *bounds)
    if math.isnan(value):
        assert bound.nan, (node, values, bounds)
    else:
        assert bound.lo <= value <= bound.hi, (node, value, bound, values, bounds)
    return value, bound


@pytest.mark.parametrize("domain", DOMAINS)
def test_every_node_value_lies_within_its_interval_bounds(domain):
    rng = np.random.default_rng(13)
    box = input_box(domain, NAV)
    for tree in _trees(2):
        node = to_node(tree.ops, tree.vals)
        for inputs in input_vectors(rng, domain, 15):
            _bounded_values(node, box, inputs)


def test_interval_bounds_catch_nan_from_overflow():
    # (x / 1e-300) - (y / 1e-300) is inf - inf = NaN for large finite x and y.
    big = apply(3, input_box("finite", NAV)[0], constant(1e-300), constant(1e-300))
    assert big.hi == math.inf
    assert apply(1, big, big, big).nan


def _exported(source: str):
    namespace: dict = {}
    exec(compile(source, "<exported policy>", "exec"), namespace)  # tests run the export
    return namespace["policy"]


@pytest.mark.parametrize("domain", ["any", "finite"])
def test_the_python_export_returns_the_interpreters_value_bit_for_bit(domain):
    rng = np.random.default_rng(14)
    for tree in random_trees(3, 24) + REAL[:12]:
        policy = _exported(to_python(tree, inputs=domain, space=NAV))
        for inputs in input_vectors(rng, domain, 20):
            want = reference_tree_value(tree.ops, tree.vals, inputs)
            assert same_value(policy(inputs.tolist()), want), (tree.to_json(), inputs.tolist())


def _lambdified(expr):
    from currigen.gp._sympy_print import FormulaPythonPrinter

    namespace: dict = {"math": math}
    exec(PYTHON_HELPERS, namespace)
    body = FormulaPythonPrinter().doprint(expr)
    exec(f"def formula({', '.join(NAV.names)}):\n    return {body}\n", namespace)
    return namespace["formula"]


def _close(got: float, want: float) -> bool:
    if same_value(got, want) or (math.isinf(got) and got == want):
        return True
    return math.isfinite(got) and math.isclose(got, want, rel_tol=1e-9, abs_tol=1e-12)


@pytest.mark.parametrize("domain", ["finite", "in-range"])
def test_the_sympy_form_equals_the_tree_on_real_inputs(domain):
    from currigen.gp import to_sympy

    rng = np.random.default_rng(15)
    small_real = [t for t in REAL if t.size < 160]
    for tree in random_trees(4, 30, max_height=6) + small_real:
        formula = _lambdified(to_sympy(display_node(tree.ops, tree.vals, domain, space=NAV), NAV))
        for inputs in input_vectors(rng, domain, 30, huge=False):
            want = reference_tree_value(tree.ops, tree.vals, inputs)
            assert _close(formula(*inputs.tolist()), want), (tree.to_json(), inputs.tolist())


def test_the_formula_shown_is_the_sympy_one_when_sympy_wins_and_it_is_exact():
    rng = np.random.default_rng(16)
    won = 0
    for tree in random_trees(5, 20, max_height=5):
        formula = readable_formula(tree, time_limit=1.0, space=NAV)
        assert formula.nodes <= formula.rewritten_nodes <= formula.tree_nodes
        if formula.expression is None:
            continue
        won += 1
        evaluate = _lambdified(formula.expression)
        for inputs in input_vectors(rng, "finite", 20, huge=False):
            want = reference_tree_value(tree.ops, tree.vals, inputs)
            assert _close(evaluate(*inputs.tolist()), want), (tree.to_json(), inputs.tolist())
    assert won > 0


def _program(*nodes) -> tuple[np.ndarray, np.ndarray]:
    return np.array([n[0] for n in nodes], np.int8), np.array([n[1] for n in nodes], float)


def test_exact_facts_of_log_and_tanh_keep_interval_bounds_tight_at_zero():
    # log(sign(ray_p45 - 1)) is log of -1 or 0, so 0: the ray never exceeds 1 and log(1) = 0.
    log_of_sign = _program((4, 0), (8, 0), (12, 3), (11, 1.0))
    ops, vals = simplify_for_display(*log_of_sign, "in-range", space=NAV)
    assert ops.tolist() == [11] and vals[0] == 0.0
    assert len(simplify_for_display(*log_of_sign, "finite", space=NAV)[0]) == 4
    # max(tanh(ray_0 + 1), 0): ray_0 + 1 >= 0, and tanh keeps the sign, so the tanh wins.
    ops, _ = simplify_for_display(*_program((5, 0), (7, 0), (0, 0), (12, 2), (11, 1.0),
                                            (11, 0.0)), "in-range", space=NAV)  # fmt: skip
    assert ops.tolist() == [7, 0, 12, 11]
