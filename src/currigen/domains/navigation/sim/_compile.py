"""Compiles a prefix program into register instructions for the simulation kernel.

Why: in a prefix stack machine about half the nodes are leaves, and each one costs a dispatch
and a copy of its value into the stack on every step for every arena. Here every value lives
in one register file ``R`` of shape ``(rows, C)``: rows ``0..20`` are the controller inputs
(written once per step), the next rows hold the constants (written once per episode), then two
memo rows per ``tanh``/``log`` instruction (see
:mod:`currigen.domains.navigation.sim._interpreter`), and the
rest are temporaries. Leaves become row references and disappear from the instruction stream;
each remaining instruction is ``R[dst] = op(R[a], R[b], R[c])``. The operations and their order
are those of the stack machine, so results are bit-for-bit the same.
"""

from __future__ import annotations

from collections.abc import Sequence

import numba
import numpy as np

from currigen.domains.navigation.sim._batch_args import Programs
from currigen.domains.navigation.sim._ranges import INPUT_HI, INPUT_LO, fold_ranges
from currigen.gp import concatenate_programs, simplify_program
from currigen.gp._opcodes import ARITY, CONST, LOG, N_INPUTS, TANH, VAR

_ARITY = ARITY


def prepare_program(ops: np.ndarray, vals: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The program the kernels simulate for a tree: exactly simplified, then range-folded.

    Both rewrites keep every episode bit-for-bit (see ``gp.simplify_program`` and
    :mod:`currigen.domains.navigation.sim._ranges`); the range fold assumes the inputs of a real
    episode.
    """
    return _prepare(np.asarray(ops, np.int8), np.asarray(vals, np.float64), INPUT_LO, INPUT_HI)


@numba.njit(cache=True)
def _prepare(ops, vals, in_lo, in_hi):
    """The passes of :func:`prepare_program` in one compiled call (one dispatch).

    A third pass, ``simplify_program`` again after the fold, used to follow; it never changes
    anything, because the fold's output is already simplified: an operator it keeps has an
    operand that it did not make constant (its decision folds every operator whose operands
    all became constants, and a ternary whose condition did), and the operand it writes in
    that place is that same node or a child it was decided to be, never a constant.
    """
    ops, vals = simplify_program(ops, vals)
    return fold_ranges(ops, vals, in_lo, in_hi)


@numba.njit(cache=True)
def compile_program(ops: np.ndarray, vals: np.ndarray):
    """Returns ``(code, consts, out_row, n_rows, n_memo)``.

    ``code`` is ``(m, 5)`` int64 rows ``(op, dst, a, b, c)`` in execution order; ``consts``
    the values of rows ``N_INPUTS .. N_INPUTS + len(consts) - 1``; the ``2 * n_memo`` rows
    after them are the memo rows (a ``tanh``/``log`` instruction keeps its first one in
    ``b``); ``out_row`` is the row holding the program's value after the last instruction and
    ``n_rows`` the register-file height.
    """
    n = ops.shape[0]
    n_const = 0
    n_memo = 0
    for i in range(n):
        if ops[i] == CONST:
            n_const += 1
        elif ops[i] == TANH or ops[i] == LOG:
            n_memo += 1
    consts = np.empty(n_const, dtype=np.float64)
    memo0 = N_INPUTS + n_const
    temp0 = memo0 + 2 * n_memo
    memo = 0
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
            if op in (TANH, LOG):
                y = memo0 + 2 * memo
                memo += 1
            code[m, 0] = op
            code[m, 1] = dst
            code[m, 2] = x
            code[m, 3] = y
            code[m, 4] = z
            m += 1
            refs[sp] = dst
            sp += 1
    return code[:m].copy(), consts, refs[0], temp0 + max_temp, n_memo


def prepare_and_compile_all(
    ops_list: Sequence[np.ndarray], vals_list: Sequence[np.ndarray]
) -> list[tuple[np.ndarray, np.ndarray, tuple]]:
    """``prepare_program`` then ``compile_program`` for many trees, in one compiled call.

    Returns one ``(ops, vals, compiled)`` per tree: its prepared program and the tuple
    ``compile_program(ops, vals)`` returns, equal to what the two calls return per tree (the
    arrays are views into shared buffers). One call instead of two per tree saves the cost of
    entering compiled code and boxing its results, a few microseconds a tree.
    """
    if not ops_list:
        return []
    ops, vals, ptr = concatenate_programs(ops_list, vals_list)
    p_ops, p_vals, p_ptr, code, code_ptr, consts, const_ptr, out_rows, n_rows, n_memo = (
        _prepare_compile_all(ops, vals, ptr, INPUT_LO, INPUT_HI)
    )
    p_ptr, code_ptr, const_ptr = p_ptr.tolist(), code_ptr.tolist(), const_ptr.tolist()
    out_rows, n_rows, n_memo = out_rows.tolist(), n_rows.tolist(), n_memo.tolist()
    return [
        (
            p_ops[p_ptr[t] : p_ptr[t + 1]],
            p_vals[p_ptr[t] : p_ptr[t + 1]],
            (
                code[code_ptr[t] : code_ptr[t + 1]],
                consts[const_ptr[t] : const_ptr[t + 1]],
                out_rows[t],
                n_rows[t],
                n_memo[t],
            ),
        )
        for t in range(len(ops_list))
    ]


@numba.njit(cache=True)
def _prepare_compile_all(ops, vals, ptr, in_lo, in_hi):
    n_t = ptr.shape[0] - 1
    total = ops.shape[0]  # neither pass ever makes a program longer
    p_ops = np.empty(total, dtype=np.int8)
    p_vals = np.empty(total, dtype=np.float64)
    code = np.empty((total, 5), dtype=np.int64)
    consts = np.empty(total, dtype=np.float64)
    p_ptr = np.zeros(n_t + 1, dtype=np.int64)
    code_ptr = np.zeros(n_t + 1, dtype=np.int64)
    const_ptr = np.zeros(n_t + 1, dtype=np.int64)
    out_rows = np.empty(n_t, dtype=np.int64)
    n_rows = np.empty(n_t, dtype=np.int64)
    n_memo = np.empty(n_t, dtype=np.int64)
    for t in range(n_t):
        o, v = _prepare(ops[ptr[t] : ptr[t + 1]], vals[ptr[t] : ptr[t + 1]], in_lo, in_hi)
        a = p_ptr[t]
        p_ops[a : a + o.shape[0]] = o
        p_vals[a : a + o.shape[0]] = v
        p_ptr[t + 1] = a + o.shape[0]
        c, cs, out_row, rows, memo = compile_program(o, v)
        out_rows[t] = out_row
        n_rows[t] = rows
        n_memo[t] = memo
        a = code_ptr[t]
        code[a : a + c.shape[0]] = c
        code_ptr[t + 1] = a + c.shape[0]
        a = const_ptr[t]
        consts[a : a + cs.shape[0]] = cs
        const_ptr[t + 1] = a + cs.shape[0]
    return (
        p_ops[: p_ptr[n_t]],
        p_vals[: p_ptr[n_t]],
        p_ptr,
        code[: code_ptr[n_t]],
        code_ptr,
        consts[: const_ptr[n_t]],
        const_ptr,
        out_rows,
        n_rows,
        n_memo,
    )


def pack_programs(compiled: list[tuple]) -> Programs:
    """Concatenates compiled programs into the flat arrays ``simulate_batch`` reads."""
    n = len(compiled)
    if n == 0:
        zero = np.zeros(1, dtype=np.int64)
        empty = np.zeros(0, dtype=np.int64)
        return Programs(
            np.zeros((0, 5), np.int64), zero, np.zeros(0), zero.copy(), empty, empty, empty
        )
    codes, consts, out_rows, n_rows, n_memo = zip(*compiled, strict=True)
    code_ptr = np.zeros(n + 1, dtype=np.int64)
    const_ptr = np.zeros(n + 1, dtype=np.int64)
    np.cumsum([len(c) for c in codes], out=code_ptr[1:])
    np.cumsum([len(c) for c in consts], out=const_ptr[1:])
    return Programs(
        np.concatenate(codes).reshape(-1, 5),
        code_ptr,
        np.concatenate(consts),
        const_ptr,
        np.array(out_rows, dtype=np.int64),
        np.array(n_rows, dtype=np.int64),
        np.array(n_memo, dtype=np.int64),
    )
