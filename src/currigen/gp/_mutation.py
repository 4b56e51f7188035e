"""Mutation operators: subtree mutation and Gaussian constant mutation (design §4)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numba
import numpy as np

from currigen.gp._builders import (
    TreeShape,
    _append,
    _build,
    concatenate_programs,
    split_concatenated,
)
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
    lo, hi = shape.constant_range
    p_const, n_inputs = shape.constant_probability, shape.n_inputs
    out = _subtree_mutation(rng, tree.ops, tree.vals, shape.max_height, p_const, lo, hi, n_inputs)
    return Tree._built(*out)


def constant_mutation(rng: np.random.Generator, tree: Tree, sigma: float = 0.25) -> Tree:
    """Adds ``N(0, sigma)`` noise to every constant leaf (the tree must have one)."""
    return Tree._built(*_constant_mutation(rng, tree.ops, tree.vals, sigma))


def mutate(
    rng: np.random.Generator,
    tree: Tree,
    shape: TreeShape = TreeShape(),
    config: MutationConfig = MutationConfig(),
) -> Tree:
    """Applies subtree mutation with probability ``config.subtree_probability``, else
    constant mutation; a tree without constants always gets subtree mutation."""
    return mutate_all(rng, [tree], shape, config)[0]


def mutate_all(
    rng: np.random.Generator,
    trees: Sequence[Tree],
    shape: TreeShape = TreeShape(),
    config: MutationConfig = MutationConfig(),
) -> list[Tree]:
    """``[mutate(rng, t, shape, config) for t in trees]``, in one compiled call.

    The draws are those of mutating the trees one after the other, in order; one call saves
    the cost of handing the generator to compiled code once per tree.
    """
    if not trees:
        return []
    ops, vals, ptr = concatenate_programs([t.ops for t in trees], [t.vals for t in trees])
    lo, hi = shape.constant_range
    out_ops, out_vals, out_ptr = _mutate_all(
        rng,
        ops,
        vals,
        ptr,
        config.subtree_probability,
        config.constant_sigma,
        shape.max_height,
        shape.constant_probability,
        lo,
        hi,
        shape.n_inputs,
    )
    return split_concatenated(out_ops, out_vals, out_ptr)


# Numba kernels (see _builders for why): same draws, in the same order, as the definitions
# above state them.


@numba.njit(cache=True)
def _subtree_mutation(rng, ops, vals, max_height, p_const, lo, hi, n_inputs):
    node = rng.integers(0, ops.shape[0])
    depth = node_depths(ops)[node]
    new_height = rng.integers(1, max_height - depth + 1)
    end = subtree_end(ops, node)
    size = node + (3**new_height - 1) // 2 + ops.shape[0] - end  # room for the largest subtree
    out_ops = np.empty(size, dtype=np.int8)
    out_vals = np.empty(size)
    out_ops[:node] = ops[:node]
    out_vals[:node] = vals[:node]
    m = _build(rng, new_height, True, p_const, lo, hi, n_inputs, out_ops, out_vals, node)
    rest = ops.shape[0] - end
    out_ops[m : m + rest] = ops[end:]
    out_vals[m : m + rest] = vals[end:]
    return out_ops[: m + rest].copy(), out_vals[: m + rest].copy()


@numba.njit(cache=True)
def _constant_mutation(rng, ops, vals, sigma):
    n_const = 0
    for i in range(ops.shape[0]):
        if ops[i] == CONST:
            n_const += 1
    noise = rng.normal(0.0, sigma, size=n_const)
    out = vals.copy()
    k = 0
    for i in range(ops.shape[0]):
        if ops[i] == CONST:
            out[i] += noise[k]
            k += 1
    return ops.copy(), out


@numba.njit(cache=True)
def _mutate(rng, ops, vals, p_subtree, sigma, max_height, p_const, lo, hi, n_inputs):
    has_const = False
    for i in range(ops.shape[0]):
        if ops[i] == CONST:
            has_const = True
            break
    if rng.random() < p_subtree or not has_const:
        return _subtree_mutation(rng, ops, vals, max_height, p_const, lo, hi, n_inputs)
    return _constant_mutation(rng, ops, vals, sigma)


@numba.njit(cache=True)
def _mutate_all(rng, ops, vals, ptr, p_subtree, sigma, max_height, p_const, lo, hi, n_inputs):
    n = ptr.shape[0] - 1
    buf_ops = np.empty(2 * ops.shape[0] + 64, dtype=np.int8)
    buf_vals = np.empty(2 * ops.shape[0] + 64)
    out_ptr = np.zeros(n + 1, dtype=np.int64)
    m = 0
    for i in range(n):
        a, b = ptr[i], ptr[i + 1]
        new_ops, new_vals = _mutate(
            rng, ops[a:b], vals[a:b], p_subtree, sigma, max_height, p_const, lo, hi, n_inputs
        )
        buf_ops, buf_vals, m = _append(buf_ops, buf_vals, m, new_ops, new_vals)
        out_ptr[i + 1] = m
    return buf_ops[:m].copy(), buf_vals[:m].copy(), out_ptr
