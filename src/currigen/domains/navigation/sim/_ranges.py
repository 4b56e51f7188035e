"""Exact folding of a program by the ranges its inputs can take (a pass after ``simplify``).

Why: the 21 controller inputs are bounded (readings and means in [-1, 1], trends in [-2, 2]),
while ephemeral constants are drawn from [-5, 5]. So many comparisons in evolved trees are
decided before the episode starts: ``x3 > 4.2`` is always -1, ``max(x3, 4.2)`` is always 4.2,
and a ternary on a decided condition always takes one branch. On the populations of a real run
this removes about a third of the register instructions the kernel interprets.

Every rewrite is exact, because it replaces an operator by the value or the child that the
operator itself would produce on every input in range, including NaN and infinities:

- each node gets an enclosure ``[lo, hi]`` of its possible non-NaN values and a flag saying
  whether it can be NaN. ``+ - * /`` bound their result by evaluating the same correctly
  rounded operation at the interval corners (rounding is monotone, so the corners enclose
  every result); ``log`` and ``tanh`` come from libm, which is not guaranteed monotone, so
  their bounds are widened by far more than its error;
- ``max``/``min`` whose operands cannot be NaN and whose intervals do not overlap become the
  winning child; a ternary whose condition is always ``> 0`` (and never NaN) becomes its second
  child, one whose condition is never ``> 0`` becomes its third child; ``>``/``<`` whose
  difference has one sign become that constant; ``log`` of a never-positive operand becomes 0;
- operators whose children are all constant fold through ``apply_op``, the interpreter's own
  semantics, as in :func:`currigen.gp.simplify_program`.

The input ranges hold for every episode the kernels run (:data:`INPUT_LO`, :data:`INPUT_HI`);
the folded program is *not* equivalent outside them, so tools that evaluate a tree on arbitrary
inputs use the unfolded program.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from currigen.gp._opcodes import (
    ADD,
    ARITY,
    CONST,
    DIV,
    GT,
    IF,
    LOG,
    LT,
    MAX,
    MIN,
    MUL,
    N_INPUTS,
    SUB,
    TANH,
    VAR,
)
from currigen.gp._scalar import apply_op

# Margin on the target angle: ``wrap(a) / pi`` may leave [-1, 1] by a few ulps of the
# argument; 1e-6 covers headings up to about 1e9 radians.
_ANGLE_MARGIN = 1e-6


def _input_ranges() -> tuple[np.ndarray, np.ndarray]:
    """Bounds of the 21 inputs, in input order (readings, trends, means).

    Rays and the target distance are ``d / (cap/2) - 1`` with ``0 <= d <= cap``, so they lie in
    [-1, 1] exactly; the angle is ``wrap(.)/pi``, in [-1, 1] up to rounding. Trends are
    differences of two readings, means ``(o1 + ... + o5) / 5`` of five, bounded by evaluating
    those same operations on the bounds (monotone rounding).
    """
    hi = np.ones(7)
    hi[6] += _ANGLE_MARGIN
    trend_hi = hi + hi
    mean_hi = (hi + hi + hi + hi + hi) / 5.0
    upper = np.concatenate([hi, trend_hi, mean_hi])
    return -upper, upper


INPUT_LO, INPUT_HI = _input_ranges()
assert INPUT_LO.shape == (N_INPUTS,)

_ARITY = ARITY
_INF = math.inf


@numba.njit(cache=True, inline="always")
def _nan_to(v, fallback):
    return fallback if v != v else v


@numba.njit(cache=True, inline="always")
def _widen(v):
    """How far to push an interval end computed by libm: far more than libm's error."""
    if math.isinf(v):
        return 0.0
    return abs(v) * 1e-12 + 1e-300


@numba.njit(cache=True, inline="always")
def _add_range(lo0, hi0, n0, lo1, hi1, n1):
    nan = n0 or n1 or (hi0 == _INF and lo1 == -_INF) or (lo0 == -_INF and hi1 == _INF)
    return _nan_to(lo0 + lo1, -_INF), _nan_to(hi0 + hi1, _INF), nan


@numba.njit(cache=True, inline="always")
def _sub_range(lo0, hi0, n0, lo1, hi1, n1):
    nan = n0 or n1 or (hi0 == _INF and hi1 == _INF) or (lo0 == -_INF and lo1 == -_INF)
    return _nan_to(lo0 - hi1, -_INF), _nan_to(hi0 - lo1, _INF), nan


@numba.njit(cache=True)
def _node_range(op, lo0, hi0, n0, lo1, hi1, n1, lo2, hi2, n2):
    """``(lo, hi, may_be_nan)`` of operator ``op`` over its children's enclosures."""
    nan = n0 or n1
    if op == ADD:
        return _add_range(lo0, hi0, n0, lo1, hi1, n1)
    if op == SUB:
        return _sub_range(lo0, hi0, n0, lo1, hi1, n1)
    if op in (MUL, DIV):
        if op == DIV:
            if lo1 <= 0.0 <= hi1:
                if lo1 == 0.0 and hi1 == 0.0:
                    return 1.0, 1.0, n1  # y is always +-0 (or NaN): protected division
                # Near-zero denominators are unbounded; y == 0 gives 1.
                inf_both = (lo0 == -_INF or hi0 == _INF) and (lo1 == -_INF or hi1 == _INF)
                return -_INF, _INF, nan or inf_both
            a, b, c, d = lo0 / lo1, lo0 / hi1, hi0 / lo1, hi0 / hi1
        else:
            a, b, c, d = lo0 * lo1, lo0 * hi1, hi0 * lo1, hi0 * hi1
            zero_inf = (lo0 <= 0.0 <= hi0 and (lo1 == -_INF or hi1 == _INF)) or (
                lo1 <= 0.0 <= hi1 and (lo0 == -_INF or hi0 == _INF)
            )
            nan = nan or zero_inf
        if a != a or b != b or c != c or d != d:  # 0 * inf or inf / inf at a corner
            return -_INF, _INF, True
        return min(min(a, b), min(c, d)), max(max(a, b), max(c, d)), nan
    if op == LOG:
        # log x for x > 0 (finite or +inf), else 0; never NaN.
        if hi0 <= 0.0:
            return 0.0, 0.0, False
        zero = lo0 <= 0.0 or n0
        lo = math.log(lo0) if lo0 > 0.0 else math.log(5e-324)  # smallest positive double
        hi = math.log(hi0)
        lo -= _widen(lo)
        hi += _widen(hi)
        if zero:
            lo = min(lo, 0.0)
            hi = max(hi, 0.0)
        return lo, hi, False
    if op == TANH:
        return max(-1.0, math.tanh(lo0) - 1e-15), min(1.0, math.tanh(hi0) + 1e-15), n0
    if op == MAX:
        return max(lo0, lo1), max(hi0, hi1), nan
    if op == MIN:
        return min(lo0, lo1), min(hi0, hi1), nan
    if op in (GT, LT):
        if op == GT:
            dlo, dhi, dnan = _sub_range(lo0, hi0, n0, lo1, hi1, n1)
        else:
            dlo, dhi, dnan = _sub_range(lo1, hi1, n1, lo0, hi0, n0)
        lo = 1.0 if dlo > 0.0 else (0.0 if dlo == 0.0 else -1.0)
        hi = -1.0 if dhi < 0.0 else (0.0 if dhi == 0.0 else 1.0)
        return lo, hi, dnan
    # IF: y if x > 0 else z
    if lo0 > 0.0 and not n0:
        return lo1, hi1, n1
    if hi0 <= 0.0:
        return lo2, hi2, n2
    return min(lo1, lo2), max(hi1, hi2), n1 or n2


# What the rewrite does with a node.
_KEEP, _CONST, _TAKE0, _TAKE1, _TAKE2 = 0, 1, 2, 3, 4


@numba.njit(cache=True)
def fold_ranges(ops: np.ndarray, vals: np.ndarray, in_lo: np.ndarray, in_hi: np.ndarray):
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
            action[i], value[i] = _decide(
                op,
                a,
                (action[c0], action[c1], action[c2]),
                (value[c0], value[c1], value[c2]),
                (lo[c0], hi[c0], nan[c0]),
                (lo[c1], hi[c1], nan[c1]),
                (lo[i], hi[i], nan[i]),
            )
        stack[sp] = i
        sp += 1
    return _emit(ops, vals, action, value, child)


@numba.njit(cache=True)
def _decide(op, arity, actions, values, first_child, second_child, node):
    """``(action, value)`` of an operator node; the value counts only for ``_CONST``.

    Args:
        op, arity: The operator.
        actions, values: The three children's actions and constant values (unused children
            repeat the first).
        first_child, second_child, node: ``(lo, hi, may_be_nan)`` enclosures of the first
            two children and of the node itself.

    Scalars in and out, grouped in tuples (numba passes them as plain structs): with the
    arrays passed instead, the call costs three times the rest of the fold.
    """
    a0, a1, a2 = actions
    v0, v1, v2 = values
    lo0, hi0, n0 = first_child
    lo1, hi1, n1 = second_child
    lo, hi, nan = node
    if op == IF:
        if a0 == _CONST:
            first = v0 > 0.0
        elif lo0 > 0.0 and not n0:
            first = True
        elif hi0 <= 0.0:  # never > 0; a NaN condition also takes the else branch
            first = False
        else:
            return _KEEP, 0.0
        if first:
            return (_CONST, v1) if a1 == _CONST else (_TAKE1, 0.0)
        return (_CONST, v2) if a2 == _CONST else (_TAKE2, 0.0)
    if a0 == _CONST and (arity < 2 or a1 == _CONST):
        return _CONST, apply_op(op, v0, v1, v0)
    if op == GT or op == LT or op == LOG:  # noqa: SIM109 (a tuple test is slower here)
        if lo == hi and not nan:
            return _CONST, lo
        return _KEEP, 0.0
    if (op == MAX or op == MIN) and not n0 and not n1:  # noqa: SIM109
        if op == MAX:
            first = lo0 >= hi1  # x >= y always: max is x
            second = hi0 < lo1  # x >= y never: max is y
        else:
            first = hi0 <= lo1
            second = lo0 > hi1
        if first:
            return (_CONST, v0) if a0 == _CONST else (_TAKE0, 0.0)
        if second:
            return (_CONST, v1) if a1 == _CONST else (_TAKE1, 0.0)
    return _KEEP, 0.0


@numba.njit(cache=True)
def _emit(ops, vals, action, value, child):
    """Writes the rewritten program top-down, following the chosen children."""
    n = ops.shape[0]
    out_ops = np.empty(n, dtype=np.int8)
    out_vals = np.empty(n, dtype=np.float64)
    m = 0
    work = np.zeros(n + 1, dtype=np.int64)
    wp = 1
    while wp > 0:
        wp -= 1
        i = work[wp]
        act = action[i]
        if act == _CONST:
            out_ops[m] = CONST
            out_vals[m] = value[i]
            m += 1
        elif act in (_TAKE0, _TAKE1, _TAKE2):
            work[wp] = child[i, act - _TAKE0]
            wp += 1
        else:
            op = ops[i]
            out_ops[m] = op
            out_vals[m] = vals[i]
            m += 1
            for k in range(_ARITY[op] - 1, -1, -1):  # first child on top of the work stack
                work[wp] = child[i, k]
                wp += 1
    return out_ops[:m].copy(), out_vals[:m].copy()
