"""The GP core names no domain's inputs: formulas use the input space they are given."""

from __future__ import annotations

import math

import numpy as np
import pytest

from currigen.gp import (
    ADD,
    CONST,
    IF,
    LOG,
    MUL,
    VAR,
    InputSpace,
    Tree,
    neutral_inputs,
    readable_formula,
    save_policy,
    to_infix,
    to_python,
)


def _tree(*nodes: tuple[int, float]) -> Tree:
    return Tree(np.array([n[0] for n in nodes], np.int8), np.array([n[1] for n in nodes]))


TWO_INPUTS = _tree((ADD, 0), (VAR, 0), (MUL, 0), (CONST, 2.0), (VAR, 1))
SPACE = InputSpace(names=("a", "b"), latex=(r"\alpha", r"\beta"), low=(0, 0), high=(1, 1))


def test_without_an_input_space_the_inputs_are_x0_x1_and_so_on():
    assert to_infix(TWO_INPUTS) == "(x0 + (2 * x1))"
    assert readable_formula(TWO_INPUTS, time_limit=0).text == "x0 + 2*x1"
    assert readable_formula(TWO_INPUTS, time_limit=0).inputs_used == ("x0", "x1")


def test_the_given_input_space_names_the_inputs_in_text_latex_and_policy_files(tmp_path):
    formula = readable_formula(TWO_INPUTS, time_limit=0, space=SPACE)
    assert formula.text == "a + 2*b" and r"\alpha" in formula.latex
    assert formula.inputs_used == ("a", "b")
    save_policy(tmp_path / "best.json", TWO_INPUTS, input_names=SPACE.names)
    assert '"formula": "(a + (2 * b))"' in (tmp_path / "best.json").read_text()


def test_in_range_uses_the_bounds_of_the_input_space():
    # log(x0 + 1) is log of a positive number when x0 >= 0, so the ternary on it is decided
    tree = _tree((IF, 0), (LOG, 0), (ADD, 0), (VAR, 0), (CONST, 2.0), (VAR, 1), (CONST, 7.0))
    narrow = readable_formula(tree, time_limit=0, inputs="in-range", space=SPACE)
    wide = readable_formula(tree, time_limit=0, inputs="in-range")
    assert narrow.text == "b" and wide.nodes > narrow.nodes


def test_the_exported_function_unpacks_the_inputs_of_the_space():
    namespace: dict = {}
    exec(to_python(TWO_INPUTS, space=SPACE), namespace)  # the test runs the export
    assert namespace["policy"]([1.0, 3.0]) == 7.0
    assert "holds 2 floats" in to_python(TWO_INPUTS, space=SPACE)


def test_a_space_with_too_few_inputs_or_mismatched_fields_is_refused():
    with pytest.raises(ValueError, match="reads input 1.*names only 1"):
        readable_formula(TWO_INPUTS, space=InputSpace(("a",), ("a",), (0,), (1,)))
    with pytest.raises(ValueError, match="one name, LaTeX symbol, low and high per input"):
        InputSpace(("a", "b"), ("a",), (0, 0), (1, 1))
    with pytest.raises(ValueError, match="distinct identifiers"):
        InputSpace(("a", "a"), ("a", "b"), (0, 0), (1, 1))


def test_the_neutral_space_ranges_over_every_double():
    space = neutral_inputs(3)
    assert space.names == ("x0", "x1", "x2") and space.latex[2] == "x_{2}"
    assert space.low == (-math.inf,) * 3 and space.high == (math.inf,) * 3
