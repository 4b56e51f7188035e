"""The protected GP operators as SymPy functions that SymPy can reason with.

``sympy.simplify`` sees ``ProtectedDiv``, ``ProtectedLog``, ``Sign`` and ``IfPositive`` as
opaque functions: it simplifies their arguments and the algebra around them, but never
rewrites them into ``Piecewise`` (whose folding grows exponentially with nested ternaries), and
never evaluates a plain ``x/0`` (the ``zoo``/``nan`` that made the old ``Piecewise`` form
fail). Each class has exact evaluation rules, which fire when SymPy can *prove* a case on the
reals (a number argument, a known sign, a repeated argument), so every rewrite keeps the
function the tree computes on real inputs, protected cases included:

- ``ProtectedDiv(x, y)`` is ``x/y``, or 1 where ``y = 0``. It becomes a plain ``x/y`` only when
  ``y`` is provably nonzero, so every division left in a formula is protected;
- ``ProtectedLog(x)`` is ``log x``, or 0 where ``x <= 0``;
- ``Sign(u)`` is the sign of ``u`` (``>`` and ``<`` of design §4 are ``Sign(x - y)``); it is our
  own class because ``simplify`` rewrites ``sympy.sign`` into ``Piecewise``;
- ``IfPositive(c, a, b)`` is ``a`` where ``c > 0``, else ``b`` (the ternary ``c ? a : b``).

Printing rules follow the conventions stated with every formula (see ``docs/inputs.md``):
``/`` and ``log`` are the protected forms, ``a if c > 0 else b`` is the ternary.
"""

from __future__ import annotations

import sympy as sp
from sympy.core.logic import fuzzy_and
from sympy.printing.precedence import PRECEDENCE


def _both(a: sp.Expr, b: sp.Expr, fact: str) -> bool | None:
    """A fact of a ternary: known when both branches agree on it."""
    first, second = getattr(a, fact), getattr(b, fact)
    return first if first == second else None


def _all_real(*args: sp.Expr) -> bool | None:
    return fuzzy_and(a.is_extended_real for a in args)


class ProtectedDiv(sp.Function):
    """``x / y`` where ``y != 0``, else 1 (design §4)."""

    nargs = 2
    precedence = PRECEDENCE["Mul"]

    @classmethod
    def eval(cls, x, y):
        if y.is_zero:
            return sp.S.One
        if y.is_zero is False:
            return x / y
        if x == y:  # y/y is 1 where y != 0, and 1 by protection where y == 0
            return sp.S.One
        return None

    def _eval_is_extended_real(self):
        return _all_real(*self.args)

    def _eval_is_finite(self):
        return fuzzy_and(a.is_finite for a in self.args)


class ProtectedLog(sp.Function):
    """``log x`` where ``x > 0``, else 0 (design §4)."""

    nargs = 1
    precedence = PRECEDENCE["Func"]

    @classmethod
    def eval(cls, x):
        if x.is_positive:
            return sp.log(x)
        if x.is_nonpositive:
            return sp.S.Zero
        return None

    def _eval_is_extended_real(self):
        return _all_real(*self.args)

    def _eval_is_finite(self):
        return self.args[0].is_finite


class Sign(sp.Function):
    """-1, 0 or 1 as ``u`` is negative, zero or positive."""

    nargs = 1
    precedence = PRECEDENCE["Func"]

    @classmethod
    def eval(cls, u):
        if u.is_positive:
            return sp.S.One
        if u.is_negative:
            return sp.S.NegativeOne
        if u.is_zero:
            return sp.S.Zero
        if isinstance(u, (Sign, sp.tanh)):  # both keep the sign of their argument
            return cls(u.args[0])
        if u.is_Mul:
            coeff, rest = u.as_coeff_Mul()
            if coeff.is_positive and coeff != 1:
                return cls(rest)
        if u.could_extract_minus_sign():
            return -cls(-u)
        return None

    def _eval_is_integer(self):
        return _all_real(*self.args)

    def _eval_is_extended_real(self):
        return _all_real(*self.args)

    def _eval_is_finite(self):
        return _all_real(*self.args)

    def _eval_is_extended_positive(self):
        return self.args[0].is_extended_positive

    def _eval_is_extended_negative(self):
        return self.args[0].is_extended_negative

    def _eval_is_zero(self):
        return self.args[0].is_zero


class IfPositive(sp.Function):
    """``a`` where ``c > 0``, else ``b`` (the ternary ``c ? a : b`` of design §4)."""

    nargs = 3
    precedence = PRECEDENCE["Lambda"]

    @classmethod
    def eval(cls, c, a, b):
        if c.is_positive:
            return a
        if c.is_nonpositive:
            return b
        if a == b:
            return a
        condition = _positive_equivalent(c)
        if condition is not None:
            return cls(condition, a, b)
        if isinstance(a, IfPositive) and a.args[0] == c:  # inside a, c > 0 already holds
            return cls(c, a.args[1], b)
        if isinstance(b, IfPositive) and b.args[0] == c:  # inside b, c <= 0 already holds
            return cls(c, a, b.args[2])
        return None

    def _eval_is_extended_real(self):
        return _both(self.args[1], self.args[2], "is_extended_real")

    def _eval_is_finite(self):
        return _both(self.args[1], self.args[2], "is_finite")

    def _eval_is_extended_positive(self):
        return _both(self.args[1], self.args[2], "is_extended_positive")

    def _eval_is_extended_negative(self):
        return _both(self.args[1], self.args[2], "is_extended_negative")

    def _eval_is_zero(self):
        return _both(self.args[1], self.args[2], "is_zero")

    def _eval_is_integer(self):
        return _both(self.args[1], self.args[2], "is_integer")


def _positive_equivalent(c: sp.Expr) -> sp.Expr | None:
    """A simpler ``u`` with ``u > 0`` exactly where ``c > 0``, or None.

    ``sign(u)``, ``tanh(u)`` and ``k*u`` (``k > 0``) are positive exactly where ``u`` is, and
    ``plog(u)`` exactly where ``u > 1``.
    """
    if isinstance(c, (Sign, sp.tanh)):
        return c.args[0]
    if isinstance(c, ProtectedLog):
        return c.args[0] - 1
    if c.is_Mul:
        coeff, rest = c.as_coeff_Mul()
        if coeff.is_positive and coeff != 1:
            return rest
    return None


PROTECTED = (ProtectedDiv, ProtectedLog, Sign, IfPositive)
