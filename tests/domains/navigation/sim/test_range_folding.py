"""Range folding rewrites only what is decided for every input an episode can produce."""

from __future__ import annotations

import numpy as np
import pytest
from hand_cases import DIV, GT, IF, LOG, LT, MAX, MIN, MUL, SUB, TANH, as_arrays, c, tree, x
from hypothesis import given, settings
from hypothesis import strategies as st

from currigen.domains.navigation.sim._compile import prepare_program
from currigen.domains.navigation.sim._ranges import INPUT_HI, INPUT_LO, fold_ranges
from currigen.domains.navigation.sim._single import kernel_tree_value
from currigen.gp import ramped_half_and_half, simplify_program


def _fold(nodes):
    ops, vals = as_arrays(tree(*nodes))
    return fold_ranges(ops, vals, INPUT_LO, INPUT_HI)


def _same(nodes_a, nodes_b):
    a_ops, a_vals = _fold(nodes_a)
    b_ops, b_vals = as_arrays(tree(*nodes_b))
    return a_ops.tolist() == b_ops.tolist() and a_vals.tolist() == b_vals.tolist()


def test_inputs_are_bounded_as_the_kernel_normalizes_them():
    assert INPUT_HI[:6].tolist() == [1.0] * 6 and INPUT_HI[7:13].tolist() == [2.0] * 6
    assert INPUT_HI[14:20].tolist() == [1.0] * 6
    assert 1.0 < INPUT_HI[6] < 1.001 and np.array_equal(INPUT_LO, -INPUT_HI)


def test_a_comparison_with_a_constant_beyond_the_input_range_becomes_that_constant():
    assert _same((GT, x(3), c(4.2)), (c(-1.0),))
    assert _same((LT, x(3), c(4.2)), (c(1.0),))
    assert _same((GT, x(3), c(-1.5)), (c(1.0),))
    # Trends reach +-2, so 1.5 decides nothing for them.
    assert _same((GT, x(9), c(1.5)), (GT, x(9), c(1.5)))


def test_max_and_min_of_separated_operands_become_the_winner():
    assert _same((MAX, x(3), c(4.2)), (c(4.2),))
    assert _same((MIN, x(3), c(4.2)), (x(3),))
    assert _same((MIN, c(-3.0), x(15)), (c(-3.0),))
    assert _same((MAX, x(3), c(0.5)), (MAX, x(3), c(0.5)))


def test_a_ternary_on_a_decided_condition_keeps_only_the_branch_it_takes():
    assert _same((IF, GT, x(3), c(4.2), x(1), TANH, x(2)), (TANH, x(2)))
    assert _same((IF, SUB, c(3.0), x(0), x(1), x(2)), (x(1),))  # 3 - x0 >= 2 > 0
    assert _same((IF, MUL, x(0), x(1), x(2), x(4)), (IF, MUL, x(0), x(1), x(2), x(4)))


def test_log_of_a_never_positive_operand_is_zero():
    assert _same((LOG, SUB, x(0), c(1.5)), (c(0.0),))
    assert _same((LOG, x(0)), (LOG, x(0)))


def test_operands_that_may_be_nan_are_never_decided():
    # x0 / x1 is unbounded (x1 may be 0 or tiny), so (x0 / x1) * 0 may be inf * 0 = NaN, and
    # max(NaN, 4.2) is NaN, not 4.2.
    maybe_nan = (MUL, DIV, x(0), x(1), c(0.0))
    assert _same((MAX, *maybe_nan, c(4.2)), (MAX, *maybe_nan, c(4.2)))
    assert _same((GT, *maybe_nan, c(4.2)), (GT, *maybe_nan, c(4.2)))
    assert _same((IF, *maybe_nan, x(1), x(2)), (IF, *maybe_nan, x(1), x(2)))


def test_decided_subtrees_fold_upwards_into_constants():
    # max(x3, 4.2) is 4.2, so 4.2 - 1 and the comparison above it are constants too.
    ops, vals = prepare_program(*as_arrays(tree(GT, SUB, MAX, x(3), c(4.2), c(1.0), x(20))))
    assert ops.tolist() == [11] and vals.tolist() == [1.0]


def _random_inputs(rng, n):
    """Inputs anywhere in their ranges, with many exactly at the bounds and at zero."""
    u = rng.uniform(INPUT_LO, INPUT_HI, size=(n, 21))
    pick = rng.integers(0, 4, size=(n, 21))
    return np.where(pick == 0, INPUT_LO, np.where(pick == 1, INPUT_HI, np.where(pick == 2, 0.0, u)))


@settings(max_examples=30, deadline=None)
@given(st.integers(0, 2**32 - 1))
def test_folded_random_trees_give_bitwise_the_same_value_on_every_input_in_range(seed):
    rng = np.random.default_rng(seed)
    for tree_ in ramped_half_and_half(rng, 6):
        ops, vals = simplify_program(tree_.ops, tree_.vals)
        folded_ops, folded_vals = prepare_program(tree_.ops, tree_.vals)
        for inputs in _random_inputs(rng, 20):
            want = kernel_tree_value(ops, vals, inputs)
            got = kernel_tree_value(folded_ops, folded_vals, inputs)
            assert np.float64(got).view(np.int64) == np.float64(want).view(np.int64) or (
                got != got and want != want
            )


def test_folding_removes_a_real_share_of_random_trees():
    rng = np.random.default_rng(1)
    before = after = 0
    for tree_ in ramped_half_and_half(rng, 60):
        before += len(simplify_program(tree_.ops, tree_.vals)[0])
        after += len(prepare_program(tree_.ops, tree_.vals)[0])
    assert after < 0.9 * before


@pytest.mark.parametrize("value", [np.nan, np.inf, -np.inf])
def test_non_finite_constants_left_by_simplification_are_handled(value):
    ops, vals = fold_ranges(np.array([MAX, 11, 12], np.int8), np.array([0.0, value, 3.0]),
                            INPUT_LO, INPUT_HI)  # fmt: skip
    inputs = np.linspace(-1, 1, 21)
    got = kernel_tree_value(ops, vals, inputs)
    want = kernel_tree_value(np.array([MAX, 11, 12], np.int8), np.array([0.0, value, 3.0]),
                             inputs)  # fmt: skip
    assert (got == want) or (got != got and want != want)
