"""The range fold, packing and archive before issue 12's speed-ups: oracles for the tests.

``reference_fold_ranges`` is the fold as it was (its per-node decision took the node arrays,
which made it three times slower); ``reference_prepare_program`` and
``reference_pack_programs`` are the per-tree passes and the packing as they were.
"""

from __future__ import annotations

import numba
import numpy as np

from currigen.domains.navigation.sim._ranges import (
    _CONST,
    _TAKE0,
    _TAKE1,
    _TAKE2,
    INPUT_HI,
    INPUT_LO,
    _emit,
    _node_range,
)
from currigen.gp import simplify_program
from currigen.gp._opcodes import ARITY, CONST, GT, IF, LOG, LT, MAX, MIN, VAR
from currigen.gp._scalar import apply_op

_ARITY = ARITY
_INF = np.inf


def reference_prepare_program(ops, vals):
    ops, vals = simplify_program(np.asarray(ops, np.int8), np.asarray(vals, np.float64))
    ops, vals = reference_fold_ranges(ops, vals, INPUT_LO, INPUT_HI)
    return simplify_program(ops, vals)


def reference_pack_programs(compiled):
    code_ptr = np.zeros(len(compiled) + 1, dtype=np.int64)
    const_ptr = np.zeros(len(compiled) + 1, dtype=np.int64)
    for p, (code, consts, *_) in enumerate(compiled):
        code_ptr[p + 1] = code_ptr[p] + len(code)
        const_ptr[p + 1] = const_ptr[p] + len(consts)
    code = np.concatenate([c[0] for c in compiled]) if compiled else np.zeros((0, 5), np.int64)
    consts = np.concatenate([c[1] for c in compiled]) if compiled else np.zeros(0)
    out_rows = np.array([c[2] for c in compiled], dtype=np.int64)
    n_rows = np.array([c[3] for c in compiled], dtype=np.int64)
    n_memo = np.array([c[4] for c in compiled], dtype=np.int64)
    return code.reshape(-1, 5), code_ptr, consts, const_ptr, out_rows, n_rows, n_memo


@numba.njit
def reference_fold_ranges(ops: np.ndarray, vals: np.ndarray, in_lo: np.ndarray, in_hi: np.ndarray):
    """Returns the range-folded ``(ops, vals)`` of a prefix program.

    Args:
        ops, vals: ``(n,)`` prefix program (typically already ``simplify_program``-ed).
        in_lo, in_hi: ``(21,)`` bounds of the inputs the program will see.
    """
    n = ops.shape[0]
    lo = np.empty(n)
    hi = np.empty(n)
    nan = np.zeros(n, dtype=np.bool_)
    action = np.zeros(n, dtype=np.int8)
    value = np.zeros(n)
    end = np.zeros(n, dtype=np.int64)
    child = np.zeros((n, 3), dtype=np.int64)
    stack = np.zeros(n + 1, dtype=np.int64)
    sp = 0
    for i in range(n - 1, -1, -1):
        op = ops[i]
        if op == CONST:
            v = vals[i]
            action[i] = _CONST
            value[i] = v
            lo[i] = v if v == v else -_INF
            hi[i] = v if v == v else _INF
            nan[i] = v != v
            end[i] = i + 1
        elif op == VAR:
            k = int(vals[i])
            lo[i] = in_lo[k]
            hi[i] = in_hi[k]
            end[i] = i + 1
        else:
            a = _ARITY[op]
            c0 = stack[sp - 1]
            c1 = stack[sp - 2] if a > 1 else c0
            c2 = stack[sp - 3] if a > 2 else c0
            sp -= a
            child[i, 0] = c0
            child[i, 1] = c1
            child[i, 2] = c2
            end[i] = end[c0 if a == 1 else (c1 if a == 2 else c2)]
            lo[i], hi[i], nan[i] = _node_range(
                op, lo[c0], hi[c0], nan[c0], lo[c1], hi[c1], nan[c1], lo[c2], hi[c2], nan[c2]
            )
            _reference_decide(i, op, a, c0, c1, c2, lo, hi, nan, action, value)
        stack[sp] = i
        sp += 1
    return _emit(ops, vals, action, value, child)


@numba.njit
def _reference_decide(i, op, arity, c0, c1, c2, lo, hi, nan, action, value):
    """Chooses the rewrite of operator node ``i`` from its children's ranges and actions."""
    if op == IF:
        if action[c0] == _CONST:
            take = c1 if value[c0] > 0.0 else c2
        elif lo[c0] > 0.0 and not nan[c0]:
            take = c1
        elif hi[c0] <= 0.0:  # never > 0; a NaN condition also takes the else branch
            take = c2
        else:
            return
        action[i] = _TAKE1 if take == c1 else _TAKE2
        if action[take] == _CONST:
            action[i] = _CONST
            value[i] = value[take]
        return
    all_const = action[c0] == _CONST and (arity < 2 or action[c1] == _CONST)
    if all_const:
        action[i] = _CONST
        value[i] = apply_op(op, value[c0], value[c1], value[c0])
        return
    if op in (GT, LT, LOG):
        if lo[i] == hi[i] and not nan[i]:
            action[i] = _CONST
            value[i] = lo[i]
        return
    if (op in (MAX, MIN)) and not nan[c0] and not nan[c1]:
        if op == MAX:
            first = lo[c0] >= hi[c1]  # x >= y always: max is x
            second = hi[c0] < lo[c1]  # x >= y never: max is y
        else:
            first = hi[c0] <= lo[c1]
            second = lo[c0] > hi[c1]
        if first or second:
            take = c0 if first else c1
            action[i] = _TAKE0 if first else _TAKE1
            if action[take] == _CONST:
                action[i] = _CONST
                value[i] = value[take]
