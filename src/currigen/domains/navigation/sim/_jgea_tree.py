"""JGEA's tree operators, for the JGEA-semantics kernel (design §8).

Why a separate evaluator: JGEA's protected operators differ from the paper profile's and
between two versions of the authors' library (``Element.java`` of elsalibymichel/jgea):

- ``jan11`` (the jar of 2026-01-11): ``p÷(x, 0) = 1``, ``plog(x <= 0) = 0``, and the ternary
  takes its second operand when ``x0 > 0``;
- ``jan29`` (2026-01-29): ``p÷(x, 0) = 1E9``, ``plog(x <= 0) = -1E9``, and ``x0 >= 0``;

and JGEA evaluates a tree as written, without simplifying it first (the authors' mapper has
``simplify = false``). ``min``, ``max``, ``>`` and ``<`` are ``Math.min``, ``Math.max`` and
``Math.signum`` of a difference, with Java's NaN and signed-zero rules; ``tanh`` is fdlibm's.
The tree is the prefix program of :mod:`currigen.gp` (``ops``, ``vals``), run as a stack
machine from the last node to the first; every operator is pure, so the order in which the
operands are computed cannot change a result.
"""

from __future__ import annotations

import math

import numba

from currigen.domains.navigation.sim._jgea_math import java_max, java_min, java_signum, java_tanh
from currigen.gp._opcodes import ADD, CONST, DIV, GT, LOG, LT, MAX, MIN, MUL, SUB, TANH, VAR

#: Operator variants by name; the kernel takes the index.
VARIANTS = ("jan11", "jan29")


@numba.njit(cache=True, error_model="numpy")
def eval_tree(ops, vals, p0, p1, inputs, stack, variant):
    """The value of program ``ops[p0:p1]`` (``vals`` alike) on ``inputs`` (21,).

    ``stack`` is scratch space of at least ``p1 - p0`` floats; ``variant`` is an index into
    :data:`VARIANTS`.
    """
    div_zero = 1.0 if variant == 0 else 1e9
    log_nonpos = 0.0 if variant == 0 else -1e9
    strict = variant == 0  # ternary on x0 > 0 (jan11) or x0 >= 0 (jan29)
    sp = 0
    for i in range(p1 - 1, p0 - 1, -1):
        op = ops[i]
        if op == CONST:
            stack[sp] = vals[i]
            sp += 1
            continue
        if op == VAR:
            stack[sp] = inputs[int(vals[i])]
            sp += 1
            continue
        x0 = stack[sp - 1]
        if op == TANH:
            stack[sp - 1] = java_tanh(x0)
            continue
        if op == LOG:
            stack[sp - 1] = math.log(x0) if x0 > 0.0 else log_nonpos
            continue
        x1 = stack[sp - 2]
        if op == ADD:
            r = x0 + x1
        elif op == SUB:
            r = x0 - x1
        elif op == MUL:
            r = x0 * x1
        elif op == DIV:
            r = x0 / x1 if x1 != 0.0 else div_zero
        elif op == MAX:
            r = java_max(x0, x1)
        elif op == MIN:
            r = java_min(x0, x1)
        elif op == GT:
            r = java_signum(x0 - x1)
        elif op == LT:
            r = java_signum(x1 - x0)
        else:  # IF: ternary(x0; x1; x2)
            x2 = stack[sp - 3]
            taken = x0 > 0.0 if strict else x0 >= 0.0
            stack[sp - 3] = x1 if taken else x2
            sp -= 2
            continue
        stack[sp - 2] = r
        sp -= 1
    return stack[0]
