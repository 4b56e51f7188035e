"""The register-code interpreter of the simulation kernel (code from
:mod:`currigen.domains.navigation.sim._compile`).

Why numba and two variants: the interpreter runs once per time step for every program, so
it is the innermost loop of a run. ``run_code`` executes each instruction for all the arenas
(columns) of one program at once, which spreads the cost of decoding an instruction over the
arenas and lets LLVM vectorize the arithmetic; ``run_code_scalar`` runs one column without the
inner loops, which is faster when a program has a single arena left.

``tanh`` and ``log`` cost as much as twenty additions, and about half the time an evolved
tree feeds them the same operand as in the previous step (a comparison output, an input that
has not changed). Each ``tanh``/``log`` instruction therefore owns two memo rows (last operand,
last result) per column, and reuses the result when the operand is equal. The memo is exact:
equal operands give equal results; zero operands always recompute, because ``0.0 == -0.0`` and
``tanh`` keeps the sign of zero.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from currigen.gp._opcodes import ADD, DIV, GT, LOG, LT, MAX, MIN, MUL, SUB, TANH

# The operators below are written as selects rather than branches: which way a comparison in
# an evolved tree goes changes from step to step, and a mispredicted branch costs more than
# the arithmetic of both sides. Each matches ``currigen.gp.apply_op`` bit for bit.


@numba.njit(cache=True, error_model="numpy", inline="always")
def _sign(x):
    s = (1.0 if x > 0.0 else 0.0) - (1.0 if x < 0.0 else 0.0)  # +-0 -> 0.0
    return x if x != x else s  # NaN stays NaN


@numba.njit(cache=True, error_model="numpy", inline="always")
def _max(x, y):
    m = x if x >= y else y
    return np.nan if (x != x) | (y != y) else m


@numba.njit(cache=True, error_model="numpy", inline="always")
def _min(x, y):
    m = x if x <= y else y
    return np.nan if (x != x) | (y != y) else m


@numba.njit(cache=True, error_model="numpy", inline="always")
def _div(x, y):
    q = x / (1.0 if y == 0.0 else y)
    return 1.0 if y == 0.0 else q


@numba.njit(cache=True, error_model="numpy", inline="always")
def _tanh_memo(x, reg, m, j):
    if x == reg[m, j] and x != 0.0:
        return reg[m + 1, j]
    y = math.tanh(x)
    reg[m, j] = x
    reg[m + 1, j] = y
    return y


@numba.njit(cache=True, error_model="numpy", inline="always")
def _log_memo(x, reg, m, j):
    if not x > 0.0:  # protected: log of a non-positive or NaN operand is 0
        return 0.0
    if x == reg[m, j]:
        return reg[m + 1, j]
    y = math.log(x)
    reg[m, j] = x
    reg[m + 1, j] = y
    return y


@numba.njit(cache=True, error_model="numpy")
def run_code(code, c0, c1, reg, n):
    """Executes register instructions ``code[c0:c1]`` on columns ``0..n-1`` of ``reg``.

    Args:
        code: ``(m, 5)`` rows ``(op, dst, a, b, c)``; for ``tanh``/``log`` ``b`` is the first
            of the instruction's two memo rows.
        reg: ``(rows, C)`` register file, ``C >= n``.

    Each instruction reads its operands at column j before writing column j, so a result may
    overwrite an operand's temporary in place.
    """
    for i in range(c0, c1):
        op = code[i, 0]
        d = code[i, 1]
        a = code[i, 2]
        b = code[i, 3]
        if op == ADD:
            for j in range(n):
                reg[d, j] = reg[a, j] + reg[b, j]
        elif op == SUB:
            for j in range(n):
                reg[d, j] = reg[a, j] - reg[b, j]
        elif op == MUL:
            for j in range(n):
                reg[d, j] = reg[a, j] * reg[b, j]
        elif op == DIV:
            for j in range(n):
                reg[d, j] = _div(reg[a, j], reg[b, j])
        elif op == TANH:
            for j in range(n):
                reg[d, j] = _tanh_memo(reg[a, j], reg, b, j)
        elif op == LOG:
            for j in range(n):
                reg[d, j] = _log_memo(reg[a, j], reg, b, j)
        elif op == MAX:
            for j in range(n):
                reg[d, j] = _max(reg[a, j], reg[b, j])
        elif op == MIN:
            for j in range(n):
                reg[d, j] = _min(reg[a, j], reg[b, j])
        elif op == GT:
            for j in range(n):
                reg[d, j] = _sign(reg[a, j] - reg[b, j])
        elif op == LT:
            for j in range(n):
                reg[d, j] = _sign(reg[b, j] - reg[a, j])
        else:  # IF
            c = code[i, 4]
            for j in range(n):
                reg[d, j] = reg[b, j] if reg[a, j] > 0.0 else reg[c, j]


@numba.njit(cache=True, error_model="numpy")
def run_code_scalar(code, c0, c1, reg, j):
    """``run_code`` for the single column ``j`` of ``reg``, without the column loops."""
    for i in range(c0, c1):
        op = code[i, 0]
        d = code[i, 1]
        a = code[i, 2]
        b = code[i, 3]
        if op == ADD:
            reg[d, j] = reg[a, j] + reg[b, j]
        elif op == SUB:
            reg[d, j] = reg[a, j] - reg[b, j]
        elif op == MUL:
            reg[d, j] = reg[a, j] * reg[b, j]
        elif op == DIV:
            reg[d, j] = _div(reg[a, j], reg[b, j])
        elif op == TANH:
            reg[d, j] = _tanh_memo(reg[a, j], reg, b, j)
        elif op == LOG:
            reg[d, j] = _log_memo(reg[a, j], reg, b, j)
        elif op == MAX:
            reg[d, j] = _max(reg[a, j], reg[b, j])
        elif op == MIN:
            reg[d, j] = _min(reg[a, j], reg[b, j])
        elif op == GT:
            reg[d, j] = _sign(reg[a, j] - reg[b, j])
        elif op == LT:
            reg[d, j] = _sign(reg[b, j] - reg[a, j])
        else:  # IF
            reg[d, j] = reg[b, j] if reg[a, j] > 0.0 else reg[code[i, 4], j]
