"""Sound interval bounds for the value of every node, in IEEE double arithmetic.

An :class:`Interval` holds every value a node can take for inputs in the given boxes: its
non-NaN values lie in ``[lo, hi]`` (bounds may be infinite) and ``nan`` says whether NaN is
possible. The bounds are computed in the same floating-point arithmetic as the interpreter.
Rounding to nearest is monotone, so for the correctly rounded ``+ - * /`` the rounded corner
values bound the rounded results exactly; ``log`` and ``tanh`` come from the C library, so
their bounds are widened by two ulps. Whenever a corner computation gives NaN (``inf - inf``,
``0 * inf``), the bound gives up: the whole line, NaN possible.

:func:`currigen.gp._simplify.simplify_for_display` uses the bounds to decide comparisons,
ternaries, ``max`` and ``min`` that can go only one way for every input in the boxes.
"""

from __future__ import annotations

import math
import sys
from typing import NamedTuple

from currigen.gp._input_space import InputSpace
from currigen.gp._opcodes import ADD, DIV, GT, IF, LOG, LT, MAX, MIN, MUL, SUB, TANH

_INF = math.inf
#: ``log`` of the smallest positive double: no ``log`` of a positive double is lower.
_LOG_MIN = math.log(5e-324)


class Interval(NamedTuple):
    lo: float
    hi: float
    nan: bool = False

    @property
    def point(self) -> float | None:
        """The one value the node always takes, if there is one."""
        return self.lo if self.lo == self.hi and not self.nan else None

    def positive(self) -> bool:
        """Every value is ``> 0``."""
        return self.lo > 0.0 and not self.nan

    def not_positive(self) -> bool:
        """No value is ``> 0`` (NaN is not ``> 0`` either)."""
        return self.hi <= 0.0


#: Any double, NaN included.
WHOLE = Interval(-_INF, _INF, True)
#: Any finite double (the controller never feeds in an infinity or NaN).
FINITE = Interval(-sys.float_info.max, sys.float_info.max, False)


def constant(value: float) -> Interval:
    return WHOLE if math.isnan(value) else Interval(value, value)


def _hull(values: list[float], nan: bool) -> Interval:
    if any(math.isnan(v) for v in values):
        return WHOLE
    return Interval(min(values), max(values), nan)


def _has_zero(i: Interval) -> bool:
    return i.lo <= 0.0 <= i.hi


def _infinite(i: Interval) -> bool:
    return i.lo == -_INF or i.hi == _INF


def _widen(lo: float, hi: float) -> tuple[float, float]:
    """Bounds two ulps wider, for the C library's ``log`` and ``tanh`` (not correctly rounded)."""
    for _ in range(2):
        lo, hi = math.nextafter(lo, -_INF), math.nextafter(hi, _INF)
    return lo, hi


def _sign(d: Interval) -> Interval:
    def s(v: float) -> float:
        return 1.0 if v > 0 else (-1.0 if v < 0 else 0.0)

    return Interval(s(d.lo), s(d.hi), d.nan)


def apply(op: int, x: Interval, y: Interval, z: Interval) -> Interval:
    """Bounds of ``op`` applied to children with bounds ``x`` (first), ``y`` and ``z``."""
    nan = x.nan or y.nan
    if op == ADD:  # inf + (-inf) is NaN
        nan = nan or (x.lo == -_INF and y.hi == _INF) or (x.hi == _INF and y.lo == -_INF)
        return _hull([x.lo + y.lo, x.hi + y.hi], nan)
    if op == SUB:  # inf - inf is NaN
        nan = nan or (x.hi == _INF and y.hi == _INF) or (x.lo == -_INF and y.lo == -_INF)
        return _hull([x.lo - y.hi, x.hi - y.lo], nan)
    if op == MUL:  # 0 * inf is NaN
        nan = nan or (_has_zero(x) and _infinite(y)) or (_has_zero(y) and _infinite(x))
        return _hull([x.lo * y.lo, x.lo * y.hi, x.hi * y.lo, x.hi * y.hi], nan)
    if op == DIV:
        if y.lo == y.hi == 0.0:
            return Interval(1.0, 1.0, False)
        if _has_zero(y):  # y can be 0 (the result is 1) or arbitrarily close to it
            return WHOLE
        nan = nan or (_infinite(x) and _infinite(y))  # inf / inf is NaN
        return _hull([x.lo / y.lo, x.lo / y.hi, x.hi / y.lo, x.hi / y.hi], nan)
    if op == LOG:  # log(NaN) and log(x <= 0) are 0 by protection
        if x.hi <= 0.0:
            return Interval(0.0, 0.0)
        lo = _LOG_MIN if x.lo <= 0.0 else math.log(x.lo)  # positive values can be tiny
        lo, hi = _widen(lo, math.log(x.hi))
        # log is increasing and log(1) = 0 exactly (C99 Annex F), so the widening must not
        # cross 0 where the argument's bound does not cross 1.
        lo = max(lo, 0.0) if x.lo >= 1.0 else lo
        hi = min(hi, 0.0) if x.hi <= 1.0 else hi
        if x.lo <= 0.0 or x.nan:
            lo, hi = min(lo, 0.0), max(hi, 0.0)
        return Interval(lo, hi, False)
    if op == TANH:  # increasing, odd, within [-1, 1], and tanh(+-0) = +-0 exactly
        lo, hi = _widen(math.tanh(x.lo), math.tanh(x.hi))
        lo = max(lo, 0.0 if x.lo >= 0.0 else -1.0)
        hi = min(hi, 0.0 if x.hi <= 0.0 else 1.0)
        return Interval(lo, hi, x.nan)
    if op == MAX:
        return Interval(max(x.lo, y.lo), max(x.hi, y.hi), nan)
    if op == MIN:
        return Interval(min(x.lo, y.lo), min(x.hi, y.hi), nan)
    if op == GT:
        return _sign(apply(SUB, x, y, y))
    if op == LT:
        return _sign(apply(SUB, y, x, x))
    if op == IF:
        if x.positive():
            return y
        if x.not_positive():
            return z
        return Interval(min(y.lo, z.lo), max(y.hi, z.hi), y.nan or z.nan)
    raise ValueError(f"opcode {op} is not an operator")


#: Where a formula may be exact: ``any`` double (NaN and infinities included), any
#: ``finite`` input (everything the controller can feed in, and the domain of SymPy's
#: reals), or every input ``in-range`` (within the bounds of its :class:`InputSpace`).
INPUT_DOMAINS = ("any", "finite", "in-range")


def input_box(domain: str, space: InputSpace) -> tuple[Interval, ...]:
    """Bounds of the inputs of ``space`` for an input domain of :data:`INPUT_DOMAINS`."""
    if domain == "any":
        return (WHOLE,) * space.n
    if domain == "finite":
        return (FINITE,) * space.n
    if domain == "in-range":
        return tuple(Interval(lo, hi) for lo, hi in zip(space.low, space.high, strict=True))
    raise ValueError(f"unknown input domain {domain!r}; choose one of {', '.join(INPUT_DOMAINS)}")
