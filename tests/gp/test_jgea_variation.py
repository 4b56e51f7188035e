"""JGEA's builders and mutations (the jgea profile) draw what the Java code, transcribed, draws."""

from __future__ import annotations

import numpy as np
import pytest
import reference_jgea_variation as ref
from hypothesis import given, settings
from hypothesis import strategies as st

from currigen.gp import ADD, CONST, MUL, TANH, VAR, Tree, TreeShape
from currigen.gp._jgea_variation import (
    JgeaTreeGenotype,
    jgea_constant_mutation,
    jgea_grow_tree,
    jgea_ramped_half_and_half,
    jgea_subtree_mutation,
)

SHAPES = [
    TreeShape(),
    TreeShape(min_height=1, max_height=5, constant_range=(-1.0, 2.0), constant_probability=0.9),
    TreeShape(min_height=2, max_height=3, constant_probability=0.0),
]


def _same(tree: Tree, node) -> bool:
    ops, vals = ref.to_prefix(node)
    return np.array_equal(tree.ops, ops) and np.array_equal(tree.vals, vals)


def _state(rng: np.random.Generator):
    return rng.bit_generator.state


@pytest.mark.parametrize("shape", SHAPES)
def test_ramped_half_and_half_goes_on_with_the_height_cycle_into_the_grow_half(shape):
    for n in (0, 1, 7, 100):
        a, b = np.random.default_rng(n), np.random.default_rng(n)
        trees = jgea_ramped_half_and_half(a, n, shape)
        expected = ref.ramped(b, n, shape)
        assert len(trees) == n and all(map(_same, trees, expected))
        assert _state(a) == _state(b)


def test_the_grow_half_of_a_hundred_starts_at_height_five_where_the_full_half_stopped():
    trees = jgea_ramped_half_and_half(np.random.default_rng(0), 100)
    # 50 full trees cycle 4..10 seven times and one more (height 4), so grow starts at 5.
    assert [t.height for t in trees[48:52]] == [10, 4, 5, 6]


@pytest.mark.parametrize("height", [1, 2, 4, 7])
def test_a_grow_tree_forces_a_full_height_child_only_when_none_has_it(height):
    for seed in range(5):
        a, b = np.random.default_rng(seed), np.random.default_rng(seed)
        tree = jgea_grow_tree(a, height)
        assert _same(tree, ref.grow(b, height, TreeShape()))
        assert tree.height == height and _state(a) == _state(b)


@settings(max_examples=20, deadline=None)
@given(st.integers(0, 2**32 - 1), st.sampled_from(range(len(SHAPES))), st.booleans())
def test_generations_of_the_seeded_and_map_elites_mutations_match_the_transcribed_java(
    seed, shape_i, any_operator
):
    shape = SHAPES[shape_i]
    genotype = JgeaTreeGenotype(shape=shape)
    a, b = np.random.default_rng(seed), np.random.default_rng(seed)
    trees = genotype.random(a, 20)
    nodes = ref.ramped(b, 20, shape)
    for _ in range(12):
        if any_operator:
            trees = genotype.mutate_any_all(a, trees)
            nodes = [ref.mutate_any(b, t, shape, 0.25) for t in nodes]
        else:
            trees = genotype.mutate_all(a, trees)
            nodes = [ref.subtree_mutation(b, t, shape) for t in nodes]
        assert all(map(_same, trees, nodes))
        assert _state(a) == _state(b)
        assert all(t.height <= shape.max_height for t in trees)


def _tree(*prefix) -> Tree:
    ops = np.array([op for op, _ in prefix], dtype=np.int8)
    return Tree(ops, np.array([v for _, v in prefix], dtype=np.float64))


X0, X1 = (VAR, 0.0), (VAR, 1.0)


def _kept_shape(node) -> bool:
    """Whether a mutant of add(A, mul(B, x1)) still has that shape with x1 in place."""
    if node.op != ADD or node.children[1].op != MUL:
        return False
    return node.children[1].children[1].equals(ref.Node(VAR, 1.0))


def test_subtree_mutation_replaces_every_copy_of_the_chosen_subtree_by_the_same_new_one():
    # add(tanh(x0), mul(tanh(x0), x1)): picking either tanh(x0), or either x0, changes both.
    tree = _tree((ADD, 0.0), (TANH, 0.0), X0, (MUL, 0.0), (TANH, 0.0), X0, X1)
    original = ref.from_prefix(tree.ops, tree.vals).children[0]
    replaced_both = 0
    for seed in range(200):
        node = ref.from_prefix(*_prefix(jgea_subtree_mutation(np.random.default_rng(seed), tree)))
        if _kept_shape(node) and not node.children[0].equals(original):
            assert node.children[0].equals(node.children[1].children[0])
            replaced_both += 1
    assert replaced_both > 20


def _prefix(tree: Tree):
    return tree.ops, tree.vals


def test_subtree_mutation_with_replace_first_changes_only_the_first_copy():
    tree = _tree((ADD, 0.0), (TANH, 0.0), X0, (MUL, 0.0), (TANH, 0.0), X0, X1)
    original = ref.from_prefix(tree.ops, tree.vals).children[0]
    for seed in range(200):
        out = jgea_subtree_mutation(np.random.default_rng(seed), tree, replace_all=False)
        node = ref.from_prefix(*_prefix(out))
        if _kept_shape(node) and not node.children[0].equals(original):
            assert node.children[1].children[0].equals(original)


def test_a_tree_over_the_height_limit_comes_back_unchanged():
    tall = jgea_grow_tree(np.random.default_rng(1), 6)
    out = jgea_subtree_mutation(np.random.default_rng(2), tall, TreeShape(max_height=5))
    assert out == tall


def test_constant_mutation_scales_one_constant_and_writes_it_to_the_first_equal_leaf():
    # add(2.0, mul(3.0, 2.0)): whichever 2.0 is drawn, the first one changes (replaceFirst).
    tree = _tree((ADD, 0.0), (CONST, 2.0), (MUL, 0.0), (CONST, 3.0), (CONST, 2.0))
    seen = set()
    for seed in range(40):
        rng = np.random.default_rng(seed)
        out = jgea_constant_mutation(rng, tree, sigma=0.25)
        changed = np.flatnonzero(out.vals != tree.vals).tolist()
        assert len(changed) == 1 and changed[0] in (1, 3)
        seen.add(changed[0])
        ratio = out.vals[changed[0]] / tree.vals[changed[0]]
        assert ratio != 1.0  # times 1 + 0.25 N(0, 1)
    assert seen == {1, 3}


def test_constant_mutation_leaves_a_tree_without_constants_unchanged():
    tree = _tree((ADD, 0.0), X0, X1)
    assert jgea_constant_mutation(np.random.default_rng(0), tree) == tree
