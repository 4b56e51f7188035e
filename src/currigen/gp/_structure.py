"""Structural queries on prefix arrays: subtree extents, node depths and tree height.

These run on every mutation, so they are small numba kernels over the opcode array.
"""

from __future__ import annotations

import numba
import numpy as np

from currigen.gp._opcodes import ARITY

_ARITY = ARITY


@numba.njit(cache=True)
def subtree_end(ops: np.ndarray, start: int) -> int:
    """Returns the index one past the end of the subtree rooted at ``start``."""
    need = 1
    i = start
    while need > 0:
        need += _ARITY[ops[i]] - 1
        i += 1
    return i


@numba.njit(cache=True)
def node_depths(ops: np.ndarray) -> np.ndarray:
    """Returns the depth of every node, ``(n,)`` int64; the root has depth 0."""
    n = ops.shape[0]
    depths = np.zeros(n, dtype=np.int64)
    # Stack of (depth, children still to visit) for the open operators.
    stack_depth = np.zeros(n + 1, dtype=np.int64)
    stack_left = np.zeros(n + 1, dtype=np.int64)
    sp = 0
    for i in range(n):
        d = 0
        if sp > 0:
            d = stack_depth[sp - 1] + 1
            stack_left[sp - 1] -= 1
            if stack_left[sp - 1] == 0:
                sp -= 1
        depths[i] = d
        a = _ARITY[ops[i]]
        if a > 0:
            stack_depth[sp] = d
            stack_left[sp] = a
            sp += 1
    return depths


@numba.njit(cache=True)
def tree_height(ops: np.ndarray) -> int:
    """Returns the height in nodes (a single leaf has height 1)."""
    return int(node_depths(ops).max()) + 1
