"""Building the SymPy expression of a rewritten tree, and measuring it.

Constants become exact SymPy numbers (integers when integral, else 113-bit floats, which hold
every double exactly and keep sums and products of a few exact); the protected operators
become the functions of :mod:`currigen.gp._sympy_ops`. SymPy is imported only here and in the
printers, so ``import currigen.gp`` stays light.
"""

from __future__ import annotations

import math
from typing import Any

from currigen.gp._input_space import InputSpace, space_for
from currigen.gp._nodes import Node, to_node, to_program
from currigen.gp._opcodes import (
    ADD,
    CONST,
    DIV,
    GT,
    IF,
    LOG,
    LT,
    MAX,
    MIN,
    MUL,
    SUB,
    TANH,
    VAR,
)
from currigen.gp._tree import Tree

#: Bits of the SymPy constants: every double is exact, and sums or products of a few stay so.
_PRECISION = 113


class FormulaError(ValueError):
    """SymPy cannot represent this program (the text, LaTeX and Python forms always work)."""


def symbols(names: tuple[str, ...]) -> list[Any]:
    """The input symbols (SymPy caches symbols, so every call returns the same ones)."""
    import sympy as sp

    return [sp.Symbol(name, real=True, finite=True) for name in names]


def to_sympy(tree: Tree | Node, space: InputSpace | None = None) -> Any:
    """The SymPy expression of a tree (or of a rewritten node), equal to it on the reals.

    Its symbols are the names of ``space`` (by default ``x0, x1, ...``).

    Constants are exact (113-bit floats hold every double); integer-valued ones are integers.

    Raises:
        FormulaError: A folded constant is infinite or NaN, which has no real value.
    """
    import sympy as sp

    from currigen.gp._sympy_ops import IfPositive, ProtectedDiv, ProtectedLog, Sign

    node = to_node(tree.ops, tree.vals) if isinstance(tree, Tree) else tree
    inputs = symbols(space_for(*to_program(node), space).names)
    ops = {
        ADD: lambda a: a[0] + a[1],
        SUB: lambda a: a[0] - a[1],
        MUL: lambda a: a[0] * a[1],
        DIV: lambda a: ProtectedDiv(*a),
        LOG: lambda a: ProtectedLog(a[0]),
        TANH: lambda a: sp.tanh(a[0]),
        MAX: lambda a: sp.Max(*a),
        MIN: lambda a: sp.Min(*a),
        GT: lambda a: Sign(a[0] - a[1]),
        LT: lambda a: Sign(a[1] - a[0]),
        IF: lambda a: IfPositive(*a),
    }

    def build(n: Node) -> Any:
        if n.op == CONST:
            if not math.isfinite(n.value):
                raise FormulaError(
                    f"the folded tree holds the constant {n.value}, which SymPy's reals "
                    "cannot hold; the exact text, LaTeX and Python forms show it"
                )
            return _number(n.value)
        if n.op == VAR:
            return inputs[int(n.value)]
        return ops[n.op]([build(child) for child in n.children])

    return build(node)


def _number(value: float) -> Any:
    import sympy as sp

    if value == int(value) and abs(value) < 2**53:
        return sp.Integer(int(value))
    return sp.Float(value, precision=_PRECISION)


def tidy(expr: Any) -> Any:
    """Evaluates functions of numbers (``tanh(1)``) and turns integral floats into integers."""
    import sympy as sp

    changes = {}
    for atom in expr.atoms(sp.Function):
        if (
            atom.args
            and all(a.is_Number for a in atom.args)
            and isinstance(atom, (sp.tanh, sp.log))
        ):
            changes[atom] = _number(float(atom.evalf(30)))
    for number in expr.atoms(sp.Float):
        if float(number) == int(float(number)) and abs(float(number)) < 2**53:
            changes[number] = sp.Integer(int(float(number)))
    return expr.xreplace(changes) if changes else expr


def sympy_size(expr: Any) -> int:
    """Nodes of the GP tree that computes ``expr`` as printed, comparable to a tree's size.

    ``x - y`` and ``x/y`` are 3 nodes, ``-x`` is 2, ``max(a, b, c)`` is two ``max`` nodes,
    ``sign(x - y)`` is 3 (one ``>``), ``a if x > y else b`` is 6 (a ternary on ``>``) and
    ``a if x > 0 else b`` is 4 (the ternary tests its condition against 0 itself).
    """
    from currigen.gp._sympy_ops import IfPositive, Sign
    from currigen.gp._sympy_print import comparison_sides

    def comparison(c: Any, against_zero_is_free: bool) -> int:
        left, _, right = comparison_sides(c)
        if right == 0 and against_zero_is_free:
            return sympy_size(c)
        return 1 + sympy_size(left) + sympy_size(right)

    if expr.is_Atom:
        return 1
    if expr.is_Add:
        terms = [(-t if t.could_extract_minus_sign() else t) for t in expr.args]
        return len(terms) - 1 + sum(sympy_size(t) for t in terms)
    if expr.is_Mul:
        coeff, rest = expr.as_coeff_Mul()
        factors = [f.base if f.is_Pow and f.exp == -1 else f for f in expr.make_args(rest)]
        if abs(coeff) != 1:
            factors.append(coeff)
        return len(factors) - 1 + (coeff == -1) + sum(sympy_size(f) for f in factors)
    if expr.is_Pow and expr.exp == -1:
        return 2 + sympy_size(expr.base)
    if isinstance(expr, Sign):
        return comparison(expr.args[0], against_zero_is_free=False)
    if isinstance(expr, IfPositive):
        c, a, b = expr.args
        return 1 + comparison(c, against_zero_is_free=True) + sympy_size(a) + sympy_size(b)
    return max(len(expr.args) - 1, 1) + sum(sympy_size(a) for a in expr.args)
