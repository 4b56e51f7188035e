"""What a formula looks like: text, LaTeX, rules of the SymPy operators, fallbacks, wrapping."""

from __future__ import annotations

import math

import numpy as np
import pytest
import sympy as sp

from currigen.domains.navigation._inputs import NAVIGATION_INPUTS as NAV
from currigen.gp import (
    ADD,
    CONST,
    DIV,
    GT,
    IF,
    LOG,
    MAX,
    MUL,
    SUB,
    TANH,
    VAR,
    Tree,
    readable_formula,
    to_infix,
    to_latex,
    wrap_formula,
)
from currigen.gp._sympy_ops import IfPositive, ProtectedDiv, ProtectedLog, Sign
from formula_cases import random_trees, real_trees

x, y, z = sp.symbols("x y z", real=True)


def tree(*nodes) -> Tree:
    """A tree from (op, value) pairs in prefix order."""
    return Tree(np.array([n[0] for n in nodes], np.int8), np.array([n[1] for n in nodes]))


def var(i):
    return (VAR, i)


def c(v):
    return (CONST, v)


def op(o):
    return (o, 0)


@pytest.mark.parametrize(
    ("expr", "expected"),
    [
        (ProtectedDiv(x, 0), 1),
        (ProtectedDiv(x, x), 1),  # 1 where x != 0, and 1 by protection where x == 0
        (ProtectedDiv(x, 2), x / 2),
        (ProtectedDiv(x, x**2 + 1), x / (x**2 + 1)),  # a denominator that is never 0
        (ProtectedLog(-3), 0),
        (ProtectedLog(0), 0),
        (ProtectedLog(x**2 + 1), sp.log(x**2 + 1)),
        (ProtectedLog(-(x**2)), 0),
        (Sign(-x), -Sign(x)),
        (Sign(3 * x), Sign(x)),
        (Sign(sp.tanh(x)), Sign(x)),
        (Sign(x**2 + 1), 1),
        (IfPositive(2, x, y), x),
        (IfPositive(0, x, y), y),
        (IfPositive(z, x, x), x),
        (IfPositive(Sign(z), x, y), IfPositive(z, x, y)),
        (IfPositive(sp.tanh(z), x, y), IfPositive(z, x, y)),
        (IfPositive(2 * z, x, y), IfPositive(z, x, y)),
        (IfPositive(ProtectedLog(z), x, y), IfPositive(z - 1, x, y)),
        (IfPositive(z, IfPositive(z, x, y), 5), IfPositive(z, x, 5)),
        (IfPositive(z, 5, IfPositive(z, x, y)), IfPositive(z, 5, y)),
    ],
)
def test_protected_operators_evaluate_by_exact_rules(expr, expected):
    assert expr == expected


@pytest.mark.parametrize(
    ("expr", "cases"),
    [
        (ProtectedDiv(x, y), {"y": [0.0, 2.0, -0.5]}),
        (ProtectedLog(x), {"x": [-1.0, 0.0, 0.5, 3.0]}),
        (IfPositive(ProtectedLog(x), 1, 2), {"x": [-1.0, 0.0, 0.5, 1.0, 1.5]}),
    ],
)
def test_protected_operators_have_the_interpreters_values(expr, cases):
    from currigen.gp._scalar import apply_op

    ((name, values),) = cases.items()
    for value in values:
        values = {x: 1.5, sp.Symbol(name, real=True): value}  # the case's symbol wins
        got = float(expr.subs(values))
        if isinstance(expr, ProtectedDiv):
            want = apply_op(DIV, 1.5, value, 0.0)
        elif isinstance(expr, ProtectedLog):
            want = apply_op(LOG, value, 0.0, 0.0)
        else:
            want = 1.0 if apply_op(LOG, value, 0.0, 0.0) > 0 else 2.0
        assert got == want, (expr, value)


def test_sympy_shrinks_what_the_exact_rewriting_cannot():
    # (x + 1) - x is 1 on the reals; in floating point only for moderate x, so the exact tier
    # keeps it and SymPy removes it.
    t = tree(op(SUB), op(ADD), var(0), c(1.0), var(0))
    # A generous limit: this checks what SymPy finds, not how fast; on a loaded machine the
    # default limit can run out while SymPy is still being imported.
    formula = readable_formula(t, time_limit=60.0, space=NAV)
    assert formula.method == "sympy" and formula.text == "1"
    assert readable_formula(t, time_limit=0, space=NAV).text == "ray_m90 + 1 - ray_m90"


def test_text_reads_like_python_with_the_ternary_condition_spelled_out():
    # (ray_0 > 0.5) ? tanh(x / 2) : max(x, -3)
    t = tree(op(IF), op(GT), var(2), c(0.5), op(TANH), op(DIV), var(0), c(2.0),
             op(MAX), var(0), c(-3.0))  # fmt: skip
    text = readable_formula(t, time_limit=0, space=NAV).text
    assert text == "tanh(ray_m90/2) if ray_0 > 0.5 else max(ray_m90, -3)"


def test_latex_uses_fractions_cases_and_the_glossary_symbols():
    t = tree(op(IF), op(GT), var(2), c(0.5), op(DIV), var(14), var(7), c(-3.0))
    latex = readable_formula(t, time_limit=0, space=NAV).latex
    assert r"\frac{\bar{r}_{-90}}{\Delta r_{-90}}" in latex
    assert r"\begin{cases}" in latex and r"r_{0} > 0.5" in latex
    inline = readable_formula(t, time_limit=0, inline_ternary=True, space=NAV).latex
    assert "cases" not in inline and r"\mathrm{if}" in inline


def test_constants_show_the_requested_digits_and_17_digits_are_exact():
    t = tree(op(MUL), c(math.pi), var(0))
    assert readable_formula(t, time_limit=0, space=NAV).text == "3.142*ray_m90"
    exact = readable_formula(t, time_limit=0, digits=17, space=NAV).text
    assert float(exact.split("*")[0]) == math.pi


def test_a_folded_infinite_constant_still_prints_text_and_latex():
    # 1 / 1e-320 overflows to inf when folded; SymPy's reals cannot hold it.
    t = tree(op(MUL), var(0), op(DIV), c(1.0), c(1e-320))
    formula = readable_formula(t, space=NAV)
    assert formula.method == "exact rewriting" and formula.text == "ray_m90*inf"
    assert r"\infty" in formula.latex and "constant inf" in formula.note


def test_every_real_policy_gets_a_formula_and_latex_even_with_a_tiny_time_limit():
    shrunk = 0
    for t in real_trees():
        formula = readable_formula(t, time_limit=0.05, space=NAV)
        assert formula.text and formula.latex
        assert formula.nodes <= formula.rewritten_nodes <= formula.tree_nodes
        shrunk += formula.nodes < formula.tree_nodes
    assert shrunk >= 20


def test_to_latex_and_to_infix_keep_their_meaning():
    t = tree(op(ADD), var(6), op(MUL), c(2.0), var(6))
    assert to_infix(t, NAV.names) == "(target_angle + (2 * target_angle))"
    assert to_latex(t, space=NAV) == r"3 \cdot \theta_{t}"  # SymPy collects the terms


def test_inputs_used_lists_only_what_the_formula_reads():
    # The max always picks 5 for in-range inputs, so ray_0 disappears from that formula.
    t = tree(op(ADD), var(0), op(MAX), var(2), c(5.0))
    assert readable_formula(t, time_limit=0, space=NAV).inputs_used == ("ray_m90", "ray_0")
    assert readable_formula(t, time_limit=0, inputs="in-range", space=NAV).inputs_used == (
        "ray_m90",
    )


def test_an_unknown_input_domain_is_refused_with_the_choices():
    with pytest.raises(ValueError, match="any, finite, in-range"):
        readable_formula(tree(var(0)), inputs="everywhere", space=NAV)


@pytest.mark.parametrize("width", [40, 60, 100])
def test_wrapped_formulas_fit_the_width_and_lose_nothing(width):
    for t in real_trees()[:10] + random_trees(7, 10):
        text = readable_formula(t, time_limit=0, space=NAV).text
        lines = wrap_formula(text, width=width, indent=4)
        assert " ".join(line.strip() for line in lines) == text
        for line in lines:  # only an operator and one long token may overflow
            assert len(line) <= width or len(line.split()) <= 2, line
        ends = [line.rstrip().endswith((" +", " -", " if", " else", " >")) for line in lines]
        assert sum(ends) <= len(lines) // 4  # breaking after an operator is the last resort


def test_a_short_formula_stays_on_one_line():
    assert wrap_formula("x + y", width=80) == ["x + y"]
