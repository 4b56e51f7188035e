"""Compiles a prefix program into register instructions for the simulation kernel.

Why: in a prefix stack machine about half the nodes are leaves, and each one costs a dispatch
and a copy of its value into the stack on every step for every arena. Here every value lives
in one register file ``R`` of shape ``(rows, C)``: rows ``0..20`` are the controller inputs
(written once per step), the next rows hold the constants (written once per episode), and the
rest are temporaries. Leaves become row references and disappear from the instruction stream;
each remaining instruction is ``R[dst] = op(R[a], R[b], R[c])``. The operations and their order
are those of the stack machine, so results are bit-for-bit the same.
"""

from __future__ import annotations

import numba
import numpy as np

from currigen.gp._opcodes import ARITY, CONST, N_INPUTS, VAR

_ARITY = ARITY


@numba.njit(cache=True)
def compile_program(ops: np.ndarray, vals: np.ndarray):
    """Returns ``(code, consts, out_row, n_rows)``.

    ``code`` is ``(m, 5)`` int64 rows ``(op, dst, a, b, c)`` in execution order; ``consts``
    the values of rows ``N_INPUTS .. N_INPUTS + len(consts) - 1``; ``out_row`` the row holding
    the program's value after the last instruction; ``n_rows`` the register-file height.
    """
    n = ops.shape[0]
    n_const = 0
    for i in range(n):
        if ops[i] == CONST:
            n_const += 1
    consts = np.empty(n_const, dtype=np.float64)
    temp0 = N_INPUTS + n_const
    code = np.zeros((n, 5), dtype=np.int64)
    m = 0
    refs = np.zeros(n + 1, dtype=np.int64)  # operand stack of row references
    sp = 0
    max_temp = 0
    k = 0
    for i in range(n - 1, -1, -1):
        op = ops[i]
        if op == CONST:
            consts[k] = vals[i]
            refs[sp] = N_INPUTS + k
            k += 1
            sp += 1
        elif op == VAR:
            refs[sp] = int(vals[i])
            sp += 1
        else:
            a = _ARITY[op]
            x = refs[sp - 1]
            y = refs[sp - 2] if a > 1 else x
            z = refs[sp - 3] if a > 2 else x
            sp -= a
            dst = temp0 + sp  # the stack position of the result owns this temporary
            if sp + 1 > max_temp:
                max_temp = sp + 1
            code[m, 0] = op
            code[m, 1] = dst
            code[m, 2] = x
            code[m, 3] = y
            code[m, 4] = z
            m += 1
            refs[sp] = dst
            sp += 1
    return code[:m].copy(), consts, refs[0], temp0 + max_temp


def pack_programs(compiled: list[tuple[np.ndarray, np.ndarray, int, int]]) -> tuple:
    """Concatenates compiled programs into the flat arrays ``simulate_batch`` reads.

    Returns:
        ``(code, code_ptr, consts, const_ptr, out_rows, n_rows)``.
    """
    code_ptr = np.zeros(len(compiled) + 1, dtype=np.int64)
    const_ptr = np.zeros(len(compiled) + 1, dtype=np.int64)
    for p, (code, consts, _, _) in enumerate(compiled):
        code_ptr[p + 1] = code_ptr[p] + len(code)
        const_ptr[p + 1] = const_ptr[p] + len(consts)
    code = np.concatenate([c[0] for c in compiled]) if compiled else np.zeros((0, 5), np.int64)
    consts = np.concatenate([c[1] for c in compiled]) if compiled else np.zeros(0)
    out_rows = np.array([c[2] for c in compiled], dtype=np.int64)
    n_rows = np.array([c[3] for c in compiled], dtype=np.int64)
    return code.reshape(-1, 5), code_ptr, consts, const_ptr, out_rows, n_rows
