"""Mutation operators: subtree mutation and Gaussian constant mutation (SPEC §4)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from currigen.gp._builders import TreeShape, grow_prefix
from currigen.gp._opcodes import CONST
from currigen.gp._structure import node_depths, subtree_end
from currigen.gp._tree import Tree


@dataclass(frozen=True)
class MutationConfig:
    """How trees are mutated.

    Attributes:
        subtree_probability: Chance of subtree mutation; otherwise constant mutation.
        constant_sigma: Standard deviation of the additive Gaussian noise on constants.
    """

    subtree_probability: float = 0.5
    constant_sigma: float = 0.25


def subtree_mutation(rng: np.random.Generator, tree: Tree, shape: TreeShape = TreeShape()) -> Tree:
    """Replaces a uniformly chosen node (root included) by a fresh grown subtree.

    The new subtree's height is uniform in ``1 .. max_height - depth(node)``, so the result
    never exceeds ``shape.max_height``.
    """
    node = int(rng.integers(tree.size))
    depth = int(node_depths(tree.ops)[node])
    new_height = int(rng.integers(1, shape.max_height - depth + 1))
    new_ops, new_vals = grow_prefix(rng, new_height, shape)
    end = subtree_end(tree.ops, node)
    ops = np.concatenate([tree.ops[:node], np.array(new_ops, dtype=np.int8), tree.ops[end:]])
    vals = np.concatenate([tree.vals[:node], np.array(new_vals), tree.vals[end:]])
    return Tree(ops, vals)


def constant_mutation(rng: np.random.Generator, tree: Tree, sigma: float = 0.25) -> Tree:
    """Adds ``N(0, sigma)`` noise to every constant leaf (the tree must have one)."""
    is_const = tree.ops == CONST
    vals = tree.vals.copy()
    vals[is_const] += rng.normal(0.0, sigma, size=int(is_const.sum()))
    return Tree(tree.ops.copy(), vals)


def mutate(
    rng: np.random.Generator,
    tree: Tree,
    shape: TreeShape = TreeShape(),
    config: MutationConfig = MutationConfig(),
) -> Tree:
    """Applies subtree mutation with probability ``config.subtree_probability``, else
    constant mutation; a tree without constants always gets subtree mutation."""
    if rng.random() < config.subtree_probability or tree.n_constants == 0:
        return subtree_mutation(rng, tree, shape)
    return constant_mutation(rng, tree, config.constant_sigma)
