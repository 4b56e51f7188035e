"""The tree builders and mutation operators as plain Python, as they were before the numba port.

This is the readable statement of the draw order (design §4, §5b): which random numbers are drawn,
from which distribution, in which order. ``currigen.gp`` runs the same algorithm compiled with
numba, and the tests check that both produce identical trees *and* leave the generator in the
same state, so a run's results do not depend on the implementation.
"""

from __future__ import annotations

import numpy as np

from currigen.gp import ARITY, CONST, N_INPUTS, VAR, MutationConfig, TreeShape, node_depths
from currigen.gp import subtree_end as _subtree_end

N_OPERATORS = 11


def _terminal(rng, shape, ops, vals):
    if rng.random() < shape.constant_probability:
        lo, hi = shape.constant_range
        ops.append(CONST)
        vals.append(float(rng.uniform(lo, hi)))
    else:
        ops.append(VAR)
        vals.append(float(rng.integers(N_INPUTS)))


def _full(rng, shape, height, ops, vals):
    if height <= 1:
        _terminal(rng, shape, ops, vals)
        return
    op = int(rng.integers(N_OPERATORS))
    ops.append(op)
    vals.append(0.0)
    for _ in range(ARITY[op]):
        _full(rng, shape, height - 1, ops, vals)


def _grow(rng, shape, height, ops, vals):
    if height <= 1:
        _terminal(rng, shape, ops, vals)
        return
    op = int(rng.integers(N_OPERATORS))
    ops.append(op)
    vals.append(0.0)
    arity = int(ARITY[op])
    heights = rng.integers(1, height, size=arity)  # uniform in 1..h-1
    heights[rng.integers(arity)] = height - 1  # one child keeps the tree at height h
    for h in heights:
        _grow(rng, shape, int(h), ops, vals)


def full_prefix(rng, height, shape=TreeShape()):
    ops, vals = [], []
    _full(rng, shape, height, ops, vals)
    return np.array(ops, dtype=np.int8), np.array(vals)


def grow_prefix(rng, height, shape=TreeShape()):
    ops, vals = [], []
    _grow(rng, shape, height, ops, vals)
    return np.array(ops, dtype=np.int8), np.array(vals)


def ramped_prefixes(rng, n, shape=TreeShape()):
    heights = list(range(shape.min_height, shape.max_height + 1))
    n_full = n // 2
    out = []
    for i in range(n):
        if i < n_full:
            out.append(full_prefix(rng, heights[i % len(heights)], shape))
        else:
            out.append(grow_prefix(rng, heights[(i - n_full) % len(heights)], shape))
    return out


def subtree_mutation(rng, ops, vals, shape=TreeShape()):
    node = int(rng.integers(len(ops)))
    depth = int(node_depths(ops)[node])
    new_height = int(rng.integers(1, shape.max_height - depth + 1))
    new_ops, new_vals = grow_prefix(rng, new_height, shape)
    end = _subtree_end(ops, node)
    return (
        np.concatenate([ops[:node], new_ops, ops[end:]]),
        np.concatenate([vals[:node], new_vals, vals[end:]]),
    )


def constant_mutation(rng, ops, vals, sigma=0.25):
    is_const = ops == CONST
    vals = vals.copy()
    vals[is_const] += rng.normal(0.0, sigma, size=int(is_const.sum()))
    return ops.copy(), vals


def mutate(rng, ops, vals, shape=TreeShape(), config=MutationConfig()):
    if rng.random() < config.subtree_probability or int((ops == CONST).sum()) == 0:
        return subtree_mutation(rng, ops, vals, shape)
    return constant_mutation(rng, ops, vals, config.constant_sigma)
