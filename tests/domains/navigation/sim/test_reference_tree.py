"""The tree evaluator agrees with hand-worked values for every operator and protection rule."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hand_cases import SUB, TREE_CASES, TREE_INPUTS, TreeCase, as_arrays, c, tree, x

from currigen.domains.navigation.sim._reference import ADD, CONST, reference_tree_value


@pytest.mark.parametrize("case", TREE_CASES, ids=lambda case: case.name)
def test_tree_value_matches_the_hand_worked_value(tree_impl, case: TreeCase):
    ops, vals = as_arrays((case.ops, case.vals))
    value = tree_impl(ops, vals, np.array(TREE_INPUTS))
    if math.isnan(case.expected):
        assert math.isnan(value)
    else:
        assert value == pytest.approx(case.expected, abs=1e-12, rel=1e-12)


def test_every_opcode_is_covered_by_a_hand_case():
    used = {op for case in TREE_CASES for op in case.ops}
    assert used == set(range(13))


def test_var_leaf_reads_the_input_named_by_its_value():
    inputs = np.arange(21, dtype=float) * 10.0
    for index in range(21):
        ops, vals = as_arrays(tree(x(index)))
        assert reference_tree_value(ops, vals, inputs) == 10.0 * index


def test_operator_pops_its_first_child_from_the_top_of_the_stack():
    # [SUB, [SUB, 10, 3], 2] = (10 - 3) - 2, not 10 - (3 - 2) or 2 - 7.
    ops, vals = as_arrays(tree(SUB, SUB, c(10), c(3), c(2)))
    assert reference_tree_value(ops, vals, np.zeros(21)) == 5.0


@pytest.mark.parametrize(
    ("ops", "vals", "message"),
    [
        ([ADD, CONST], [0.0, 1.0], "lacks children"),
        ([CONST, CONST], [1.0, 2.0], "leaves 2 values"),
        ([42], [0.0], "unknown opcode 42"),
        ([12], [21.0], "outside 0..20"),
        ([], [], "non-empty"),
    ],
)
def test_malformed_trees_are_rejected_with_a_message_that_names_the_problem(ops, vals, message):
    with pytest.raises(ValueError, match=message):
        reference_tree_value(np.array(ops, np.int8), np.array(vals), np.zeros(21))
