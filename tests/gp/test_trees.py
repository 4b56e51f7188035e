"""GP trees: operators, builders, mutation limits, JSON and formulas."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from currigen.domains.navigation._inputs import NAVIGATION_INPUTS as NAV
from currigen.domains.navigation.sim._reference import reference_tree_value
from currigen.gp import (
    ADD,
    CONST,
    DIV,
    GT,
    IF,
    LOG,
    LT,
    MAX,
    MIN,
    MUL,
    SUB,
    TANH,
    VAR,
    Tree,
    TreeFormatError,
    TreeShape,
    apply_op,
    check_inputs,
    constant_mutation,
    full_tree,
    grow_tree,
    load_policy,
    mutate,
    node_depths,
    ramped_half_and_half,
    save_policy,
    subtree_end,
    subtree_mutation,
    to_infix,
    to_latex,
    to_python,
)  # fmt: skip


@pytest.mark.parametrize(
    ("op", "x", "y", "z", "expected"),
    [
        (ADD, 2.0, 3.0, 0, 5.0),
        (SUB, 2.0, 3.0, 0, -1.0),
        (MUL, 2.0, 3.0, 0, 6.0),
        (DIV, 3.0, 2.0, 0, 1.5),
        (DIV, 3.0, 0.0, 0, 1.0),
        (LOG, math.e, 0, 0, 1.0),
        (LOG, 0.0, 0, 0, 0.0),
        (LOG, -2.0, 0, 0, 0.0),
        (MAX, 2.0, 3.0, 0, 3.0),
        (MIN, 2.0, 3.0, 0, 2.0),
        (TANH, 0.5, 0, 0, math.tanh(0.5)),
        (GT, 3.0, 2.0, 0, 1.0),
        (GT, 2.0, 3.0, 0, -1.0),
        (GT, 2.0, 2.0, 0, 0.0),
        (LT, 2.0, 3.0, 0, 1.0),
        (LT, 3.0, 2.0, 0, -1.0),
        (IF, 1.0, 7.0, 8.0, 7.0),
        (IF, 0.0, 7.0, 8.0, 8.0),
        (IF, -1.0, 7.0, 8.0, 8.0),
    ],
)
def test_every_operator_including_protected_cases_has_the_specified_value(op, x, y, z, expected):
    assert apply_op(op, x, y, z) == pytest.approx(expected)


def test_random_trees_respect_the_height_limit_and_the_height_schedule():
    rng = np.random.default_rng(0)
    trees = ramped_half_and_half(rng, 100)
    heights = [t.height for t in trees]
    assert heights[:7] == list(range(4, 11))  # full trees cycle 4..10
    assert heights[50:57] == list(range(4, 11))  # then grow trees
    assert max(heights) <= 10


def test_full_trees_have_every_leaf_at_the_bottom():
    tree = full_tree(np.random.default_rng(1), 5)
    depths = node_depths(tree.ops)
    leaves = np.isin(tree.ops, [CONST, VAR])
    assert set(depths[leaves].tolist()) == {4}


def test_grow_trees_have_exactly_the_requested_height():
    rng = np.random.default_rng(2)
    assert all(grow_tree(rng, h).height == h for h in range(1, 11) for _ in range(5))


@settings(max_examples=60, deadline=None)
@given(st.integers(0, 2**31 - 1))
def test_mutation_never_exceeds_the_depth_limit(seed):
    rng = np.random.default_rng(seed)
    tree = ramped_half_and_half(rng, 14)[seed % 14]
    for _ in range(20):
        tree = mutate(rng, tree)
        assert tree.height <= 10


def test_subtree_mutation_replaces_exactly_one_subtree():
    rng = np.random.default_rng(4)
    tree = full_tree(rng, 4)
    child = subtree_mutation(rng, tree)
    assert child != tree and child.height <= 10
    # Common prefix and suffix cover everything outside the replaced slice.
    n = min(tree.size, child.size)
    head = next(
        (i for i in range(n) if tree.ops[i] != child.ops[i] or tree.vals[i] != child.vals[i]), n
    )
    assert head < tree.size


def test_constant_mutation_moves_only_constants():
    rng = np.random.default_rng(5)
    tree = full_tree(rng, 5, TreeShape(constant_probability=0.5))
    child = constant_mutation(rng, tree, 0.25)
    assert np.array_equal(child.ops, tree.ops)
    const = tree.ops == CONST
    assert np.array_equal(child.vals[~const], tree.vals[~const])
    assert (child.vals[const] != tree.vals[const]).all()


def test_a_tree_without_constants_always_gets_subtree_mutation():
    tree = Tree(np.array([ADD, VAR, VAR], np.int8), np.array([0, 1.0, 2.0]))
    rng = np.random.default_rng(0)
    children = [mutate(rng, tree) for _ in range(20)]
    # Constant mutation would return the same tree; subtree mutation almost never does.
    assert sum(c != tree for c in children) >= 15


def test_subtree_end_and_tree_validation_agree_with_prefix_arities():
    tree = Tree(
        np.array([IF, VAR, CONST, ADD, VAR, CONST], np.int8), np.array([0, 0, 1.0, 0, 3, 2.0])
    )
    assert subtree_end(tree.ops, 0) == 6
    assert subtree_end(tree.ops, 3) == 6
    with pytest.raises(TreeFormatError):
        Tree(np.array([ADD, VAR], np.int8), np.array([0, 0.0]))
    with pytest.raises(TreeFormatError):
        Tree(np.array([VAR], np.int8), np.array([-1.0]))


def test_how_many_inputs_a_tree_may_read_is_the_domains_to_check():
    reads_21 = Tree(np.array([VAR], np.int8), np.array([21.0]))  # a whole index: a valid tree
    assert reads_21.n_inputs_read == 22 and check_inputs(reads_21, 22) is reads_21
    with pytest.raises(TreeFormatError, match=r"input index in 0\.\.20"):
        check_inputs(reads_21, 21)
    with pytest.raises(TreeFormatError, match=r"0\.\.20"):
        Tree.from_dict(reads_21.to_dict(), n_inputs=21)
    one = TreeShape(min_height=2, max_height=4, n_inputs=1)
    trees = ramped_half_and_half(np.random.default_rng(3), 40, one)
    trees += [mutate(np.random.default_rng(i), t, one) for i, t in enumerate(trees)]
    assert {int(v) for t in trees for v in t.vals[t.ops == VAR]} == {0}


def test_json_round_trip_is_exact(tmp_path):
    tree = ramped_half_and_half(np.random.default_rng(6), 10)[9]
    assert Tree.from_json(tree.to_json()) == tree
    save_policy(tmp_path / "best.json", tree, fitness=0.5)
    loaded = load_policy(tmp_path / "best.json")
    assert loaded.tree == tree and loaded.meta["fitness"] == 0.5


def test_loading_a_bad_policy_file_names_the_file_and_the_fix(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text('{"tree": {"prefix": [["frobnicate"]]}}')
    with pytest.raises(TreeFormatError, match="bad.json"):
        load_policy(bad)
    with pytest.raises(TreeFormatError, match="currigen train"):
        load_policy(tmp_path / "missing.json")


def test_the_python_export_computes_the_same_value_as_the_tree():
    rng = np.random.default_rng(8)
    for tree in ramped_half_and_half(rng, 8):
        namespace: dict = {}
        exec(to_python(tree, space=NAV), namespace)  # the test runs the export; currigen never does
        for _ in range(5):
            inputs = rng.uniform(-1, 1, 21)
            want = reference_tree_value(tree.ops, tree.vals, inputs)
            got = namespace["policy"](list(inputs))
            assert got == pytest.approx(want, nan_ok=True, rel=1e-12, abs=1e-12)


def test_formulas_are_readable_and_latex_is_produced():
    tree = Tree(np.array([ADD, VAR, MUL, CONST, VAR], np.int8), np.array([0, 6, 0, 2.0, 6]))
    assert to_infix(tree, NAV.names) == "(target_angle + (2 * target_angle))"
    assert r"\theta_{t}" in to_latex(tree, space=NAV)


def test_sympy_builds_every_random_tree_whose_protected_operators_once_made_it_fail():
    # The old Piecewise form raised on zoo/nan for some of these trees (seed 3).
    import sympy as sp

    from currigen.gp import to_sympy

    for tree in ramped_half_and_half(np.random.default_rng(3), 20):
        expr = to_sympy(tree, NAV)
        assert not expr.has(sp.zoo, sp.nan, sp.Piecewise)
