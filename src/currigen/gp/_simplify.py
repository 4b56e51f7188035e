"""Exact simplification of a tree before simulation (SPEC §5b, "Cost").

Two rewrites keep behaviour bit-for-bit: folding subtrees that read no input into one constant,
and dropping the dead branch of a ternary whose condition is constant. Folding calls the same
compiled ``apply_op`` that the simulator's interpreter calls, so the folded value is exactly
what the interpreter would compute. The result is a raw program (it may hold non-finite
constants, which a ``Tree`` genotype may not), and the genotype is left untouched.
"""

from __future__ import annotations

import numba
import numpy as np

from currigen.gp._opcodes import ARITY, CONST, IF, VAR
from currigen.gp._scalar import apply_op

_ARITY = ARITY


@numba.njit(cache=True)
def simplify_program(ops: np.ndarray, vals: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Returns the exactly simplified ``(ops, vals)`` of a prefix program."""
    n = ops.shape[0]
    is_const = np.zeros(n, dtype=np.bool_)
    value = np.zeros(n, dtype=np.float64)
    end = np.zeros(n, dtype=np.int64)
    stack = np.zeros(n + 1, dtype=np.int64)  # root indices of finished child subtrees
    sp = 0
    for i in range(n - 1, -1, -1):
        op = ops[i]
        if op == CONST:
            is_const[i] = True
            value[i] = vals[i]
            end[i] = i + 1
        elif op == VAR:
            end[i] = i + 1
        else:
            a = _ARITY[op]
            c0 = stack[sp - 1]
            c1 = stack[sp - 2] if a > 1 else c0
            c2 = stack[sp - 3] if a > 2 else c0
            last = c0 if a == 1 else (c1 if a == 2 else c2)
            end[i] = end[last]
            sp -= a
            if op == IF:
                if is_const[c0]:
                    chosen = c1 if value[c0] > 0.0 else c2
                    if is_const[chosen]:
                        is_const[i] = True
                        value[i] = value[chosen]
            else:
                ok = is_const[c0] and (a < 2 or is_const[c1])
                if ok:
                    is_const[i] = True
                    value[i] = apply_op(op, value[c0], value[c1], value[c0])
        stack[sp] = i
        sp += 1

    out_ops = np.empty(n, dtype=np.int8)
    out_vals = np.empty(n, dtype=np.float64)
    m = 0
    work = np.zeros(n + 1, dtype=np.int64)
    wp = 1
    work[0] = 0
    while wp > 0:
        wp -= 1
        i = work[wp]
        op = ops[i]
        if is_const[i]:
            out_ops[m] = CONST
            out_vals[m] = value[i]
            m += 1
            continue
        if op == IF:
            c0 = i + 1
            c1 = end[c0]
            c2 = end[c1]
            if is_const[c0]:
                work[wp] = c1 if value[c0] > 0.0 else c2
                wp += 1
                continue
            out_ops[m] = op
            out_vals[m] = vals[i]
            m += 1
            work[wp] = c2
            work[wp + 1] = c1
            work[wp + 2] = c0
            wp += 3
            continue
        out_ops[m] = op
        out_vals[m] = vals[i]
        m += 1
        a = _ARITY[op]
        if a == 1:
            work[wp] = i + 1
            wp += 1
        elif a == 2:
            work[wp] = end[i + 1]
            work[wp + 1] = i + 1
            wp += 2
    return out_ops[:m].copy(), out_vals[:m].copy()
