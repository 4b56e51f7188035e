"""Readable forms of a tree: infix text, SymPy expressions, LaTeX and a Python function.

Every form is one fold over the prefix array (:func:`_fold`) with a per-operator template.
The Python export is generated source text for people to read and reuse; currigen itself
never evaluates generated text.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, TypeVar

from currigen.gp._opcodes import (
    ADD,
    ARITY,
    CONST,
    DIV,
    GT,
    IF,
    INPUT_NAMES,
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

T = TypeVar("T")


class FormulaError(ValueError):
    """SymPy cannot build or simplify this tree (the infix and Python forms always work)."""


# Operator templates; {0}, {1}, {2} are the children in order.
_INFIX = {
    ADD: "({0} + {1})", SUB: "({0} - {1})", MUL: "({0} * {1})", DIV: "pdiv({0}, {1})",
    LOG: "plog({0})", TANH: "tanh({0})", MAX: "max({0}, {1})", MIN: "min({0}, {1})",
    GT: "sign({0} - {1})", LT: "sign({1} - {0})", IF: "({1} if {0} > 0 else {2})",
}  # fmt: skip
_PYTHON = {
    ADD: "{0} + {1}", SUB: "{0} - {1}", MUL: "{0} * {1}", DIV: "_pdiv({0}, {1})",
    LOG: "_plog({0})", TANH: "math.tanh({0})", MAX: "_max({0}, {1})", MIN: "_min({0}, {1})",
    GT: "_sign({0} - {1})", LT: "_sign({1} - {0})", IF: "{1} if {0} > 0 else {2}",
}  # fmt: skip


def _fold(tree: Tree, leaf: Callable[[int, float], T], node: Callable[[int, list[T]], T]) -> T:
    """Folds the tree bottom-up: ``leaf(op, val)`` for leaves, ``node(op, children)`` for
    operators, visiting children left to right."""

    def rec(i: int) -> tuple[T, int]:
        op = int(tree.ops[i])
        if op in (CONST, VAR):
            return leaf(op, float(tree.vals[i])), i + 1
        kids = []
        j = i + 1
        for _ in range(ARITY[op]):
            value, j = rec(j)
            kids.append(value)
        return node(op, kids), j

    return rec(0)[0]


def _fmt_const(v: float) -> str:
    return f"({v:.4g})" if v < 0 else f"{v:.4g}"


def to_infix(tree: Tree, names: tuple[str, ...] = INPUT_NAMES) -> str:
    """Returns the tree as a fully parenthesized infix formula (no simplification)."""
    return _fold(
        tree,
        lambda op, v: _fmt_const(v) if op == CONST else names[int(v)],
        lambda op, a: _INFIX[op].format(*a),
    )


def to_sympy(tree: Tree, names: tuple[str, ...] = INPUT_NAMES) -> Any:
    """Returns a SymPy expression equal to the tree on the reals.

    Protected division and logarithm become ``Piecewise`` expressions; the ternary becomes
    ``Piecewise((y, x > 0), (z, True))``.
    """
    import sympy as sp

    symbols = [sp.Symbol(n, real=True) for n in names]
    ops = {
        ADD: lambda a: a[0] + a[1],
        SUB: lambda a: a[0] - a[1],
        MUL: lambda a: a[0] * a[1],
        DIV: lambda a: sp.Piecewise((sp.Integer(1), sp.Eq(a[1], 0)), (a[0] / a[1], True)),
        LOG: lambda a: sp.Piecewise((sp.log(a[0]), a[0] > 0), (sp.Integer(0), True)),
        TANH: lambda a: sp.tanh(a[0]),
        MAX: lambda a: sp.Max(a[0], a[1]),
        MIN: lambda a: sp.Min(a[0], a[1]),
        GT: lambda a: sp.sign(a[0] - a[1]),
        LT: lambda a: sp.sign(a[1] - a[0]),
        IF: lambda a: sp.Piecewise((a[1], a[0] > 0), (a[2], True)),
    }
    try:
        return _fold(
            tree,
            lambda op, v: sp.Float(v, 6) if op == CONST else symbols[int(v)],
            lambda op, a: ops[op](a),
        )
    except (ArithmeticError, KeyError, RecursionError, TypeError, ValueError) as exc:
        # SymPy evaluates while it builds: a protected operator on a value it turns into zoo
        # or nan (1/0 inside an unused Piecewise branch, say) makes Max or a comparison refuse.
        raise FormulaError(
            f"SymPy cannot represent this tree ({type(exc).__name__}: {exc}); the infix "
            "formula and the Python export are exact"
        ) from None


def simplified_formula(tree: Tree, names: tuple[str, ...] = INPUT_NAMES) -> Any:
    """Returns the SymPy-simplified expression of the tree."""
    import sympy as sp

    expr = to_sympy(tree, names)
    try:
        return sp.simplify(expr)
    except (ArithmeticError, KeyError, RecursionError, TypeError, ValueError):
        return expr  # simplify can give up on huge or awkward inputs


def to_latex(tree: Tree, names: tuple[str, ...] = INPUT_NAMES, simplify: bool = True) -> str:
    """Returns LaTeX for the (optionally simplified) tree."""
    import sympy as sp

    expr = simplified_formula(tree, names) if simplify else to_sympy(tree, names)
    return sp.latex(expr)


def to_python(tree: Tree, name: str = "policy") -> str:
    """Returns the source of a standalone Python function ``name(inputs) -> float``.

    The function takes the 21 controller inputs as a sequence and needs only ``math``.
    """
    lines = [
        "import math",
        "",
        "",
        "def _pdiv(x, y):",
        "    return 1.0 if y == 0 else x / y",
        "",
        "",
        "def _plog(x):",
        "    return math.log(x) if x > 0 else 0.0",
        "",
        "",
        "def _sign(x):",
        "    if x > 0:",
        "        return 1.0",
        "    if x < 0:",
        "        return -1.0",
        "    return 0.0 if x == 0 else x",
        "",
        "",
        "def _max(x, y):",
        "    return math.nan if x != x or y != y else max(x, y)",
        "",
        "",
        "def _min(x, y):",
        "    return math.nan if x != x or y != y else min(x, y)",
        "",
        "",
        f"def {name}(inputs):",
        '    """GP policy exported by currigen: 21 controller inputs -> raw output a\'."""',
    ]
    body: list[str] = []

    def node(op: int, a: list[str]) -> str:
        var = f"v{len(body) + 1}"
        body.append(f"    {var} = {_PYTHON[op].format(*a)}")
        return var

    result = _fold(tree, lambda op, v: repr(v) if op == CONST else f"inputs[{int(v)}]", node)
    lines.extend(body)
    lines.append(f"    return {result}")
    return "\n".join(lines) + "\n"
