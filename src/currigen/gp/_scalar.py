"""Scalar semantics of every operator, compiled once with numba.

Both the vectorized simulation interpreter and the exact simplifier call ``apply_op``, so a
folded constant is bit-for-bit the value the interpreter would have computed.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from currigen.gp._opcodes import ADD, DIV, GT, IF, LOG, LT, MAX, MIN, MUL, SUB, TANH


@numba.njit(cache=True, inline="always")
def sign(x: float) -> float:
    if x > 0.0:
        return 1.0
    if x < 0.0:
        return -1.0
    if x == 0.0:
        return 0.0
    return x  # NaN stays NaN


@numba.njit(cache=True, inline="always")
def apply_op(op: int, x: float, y: float, z: float) -> float:
    """Applies operator ``op`` to its children ``x`` (first), ``y`` and ``z``.

    Unused children are ignored. Max and min propagate NaN like ``numpy.maximum``.
    """
    if op == ADD:
        return x + y
    if op == SUB:
        return x - y
    if op == MUL:
        return x * y
    if op == DIV:
        if y == 0.0:
            return 1.0
        return x / y
    if op == LOG:
        if x > 0.0:
            return math.log(x)
        return 0.0
    if op == MAX:
        if x != x or y != y:
            return np.nan
        return x if x >= y else y
    if op == MIN:
        if x != x or y != y:
            return np.nan
        return x if x <= y else y
    if op == TANH:
        return math.tanh(x)
    if op == GT:
        return sign(x - y)
    if op == LT:
        return sign(y - x)
    if op == IF:
        return y if x > 0.0 else z
    return np.nan
