"""Trees evaluated on many input points at once, for any number of inputs.

A domain whose policies are formulas of its own inputs (the example ``function`` domain: one
input ``x``) gets their values here, with the protected semantics of every operator
(:func:`currigen.gp.apply_op`, design §4), bit for bit what the exact simplifier folds.
"""

from __future__ import annotations

from collections.abc import Sequence

import numba
import numpy as np

from currigen.gp._builders import concatenate_programs
from currigen.gp._opcodes import ARITY, CONST, VAR
from currigen.gp._scalar import apply_op
from currigen.gp._tree import Tree, check_inputs

_ARITY = ARITY


@numba.njit(cache=True)
def _values(ops, vals, ptr, inputs, out):
    """``out[p, k]``: program ``p`` (``ops[ptr[p]:ptr[p+1]]``) on the column ``inputs[:, k]``."""
    n_points = inputs.shape[1]
    for p in range(ptr.shape[0] - 1):
        a, b = ptr[p], ptr[p + 1]
        stack = np.empty((b - a, n_points))
        sp = 0
        for i in range(b - 1, a - 1, -1):  # children before parents; the first child on top
            op = ops[i]
            if op == CONST:
                stack[sp, :] = vals[i]
            elif op == VAR:
                stack[sp, :] = inputs[int(vals[i])]
            else:
                arity = _ARITY[op]
                first = sp - 1
                for k in range(n_points):
                    x = stack[first, k]
                    y = stack[first - 1, k] if arity > 1 else 0.0
                    z = stack[first - 2, k] if arity > 2 else 0.0
                    stack[sp - arity, k] = apply_op(op, x, y, z)
                sp -= arity
            sp += 1
        out[p, :] = stack[0]


def tree_values(trees: Sequence[Tree], inputs: np.ndarray) -> np.ndarray:
    """``(P, N)`` values of ``P`` trees at ``N`` points.

    Args:
        trees: The trees; each may read inputs ``0 .. n_inputs - 1`` only.
        inputs: ``(n_inputs, N)`` float64, one row per input, one column per point.

    Raises:
        ValueError: ``inputs`` is not a 2-D array.
        TreeFormatError: a tree reads an input that ``inputs`` does not have.
    """
    inputs = np.ascontiguousarray(inputs, dtype=np.float64)
    if inputs.ndim != 2:
        raise ValueError(f"inputs must be (n_inputs, N), got shape {inputs.shape}")
    trees = [check_inputs(t, inputs.shape[0]) for t in trees]
    out = np.empty((len(trees), inputs.shape[1]))
    if trees:
        ops, vals, ptr = concatenate_programs([t.ops for t in trees], [t.vals for t in trees])
        _values(ops, vals, ptr, inputs, out)
    return out
