"""``tree_values``: trees of any input count on many points at once, with the scalar semantics."""

from __future__ import annotations

import numpy as np
import pytest

from currigen.gp import (
    ARITY,
    CONST,
    VAR,
    Tree,
    TreeFormatError,
    TreeShape,
    apply_op,
    ramped_half_and_half,
    tree_values,
)


def _one(ops, vals, point) -> float:
    """The tree at one point, node by node in prefix order with the scalar ``apply_op``."""

    def at(i: int) -> tuple[float, int]:
        op = int(ops[i])
        if op == CONST:
            return float(vals[i]), i + 1
        if op == VAR:
            return float(point[int(vals[i])]), i + 1
        args, j = [], i + 1
        for _ in range(ARITY[op]):
            value, j = at(j)
            args.append(value)
        return apply_op(op, *(args + [0.0, 0.0])[:3]), j

    return at(0)[0]


@pytest.mark.parametrize("n_inputs", [1, 3, 30])
def test_every_point_equals_the_scalar_semantics_bit_for_bit(n_inputs):
    rng = np.random.default_rng(n_inputs)
    shape = TreeShape(min_height=2, max_height=5, n_inputs=n_inputs)
    trees = ramped_half_and_half(rng, 40, shape)
    inputs = rng.normal(0, 2, size=(n_inputs, 9))
    inputs[:, 0] = 0.0  # the protected forms: division by zero, log of zero
    inputs[:, 1] = -1.0
    got = tree_values(trees, inputs)
    assert got.shape == (40, 9)
    for p, tree in enumerate(trees):
        want = [_one(tree.ops, tree.vals, inputs[:, k]) for k in range(9)]
        np.testing.assert_array_equal(got[p], want)


def test_a_tree_reading_an_input_the_points_lack_is_refused():
    tree = Tree(np.array([VAR], np.int8), np.array([2.0]))
    assert tree_values([tree], np.ones((3, 4))).tolist() == [[1.0] * 4]
    with pytest.raises(TreeFormatError, match=r"0\.\.1"):
        tree_values([tree], np.ones((2, 4)))
    with pytest.raises(ValueError, match="n_inputs, N"):
        tree_values([tree], np.ones(4))
    assert tree_values([], np.ones((2, 4))).shape == (0, 4)
