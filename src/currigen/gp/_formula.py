"""Readable forms of a tree: infix text, SymPy expressions, LaTeX and a Python function.

The Python export is generated source text for people to read and reuse; currigen itself
never evaluates generated text.
"""

from __future__ import annotations

from typing import Any

from currigen.gp._opcodes import (
    ADD,
    ARITY,
    CONST,
    DIV,
    GT,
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

_INFIX = {ADD: "+", SUB: "-", MUL: "*"}


def _children(tree: Tree, i: int) -> tuple[list[int], int]:
    """Returns the child root indices of node i and the end of its subtree."""
    kids = []
    j = i + 1
    need_end = j
    for _ in range(ARITY[tree.ops[i]]):
        kids.append(j)
        j = _end(tree, j)
        need_end = j
    return kids, need_end


def _end(tree: Tree, i: int) -> int:
    from currigen.gp._structure import subtree_end

    return int(subtree_end(tree.ops, i))


def _fmt_const(v: float) -> str:
    return f"({v:.4g})" if v < 0 else f"{v:.4g}"


def to_infix(tree: Tree, names: tuple[str, ...] = INPUT_NAMES) -> str:
    """Returns the tree as a fully parenthesized infix formula (no simplification)."""

    def rec(i: int) -> str:
        op = int(tree.ops[i])
        if op == CONST:
            return _fmt_const(float(tree.vals[i]))
        if op == VAR:
            return names[int(tree.vals[i])]
        kids, _ = _children(tree, i)
        a = [rec(k) for k in kids]
        if op in _INFIX:
            return f"({a[0]} {_INFIX[op]} {a[1]})"
        if op == DIV:
            return f"pdiv({a[0]}, {a[1]})"
        if op == LOG:
            return f"plog({a[0]})"
        if op == TANH:
            return f"tanh({a[0]})"
        if op == MAX:
            return f"max({a[0]}, {a[1]})"
        if op == MIN:
            return f"min({a[0]}, {a[1]})"
        if op == GT:
            return f"sign({a[0]} - {a[1]})"
        if op == LT:
            return f"sign({a[1]} - {a[0]})"
        return f"({a[1]} if {a[0]} > 0 else {a[2]})"

    return rec(0)


def to_sympy(tree: Tree, names: tuple[str, ...] = INPUT_NAMES) -> Any:
    """Returns a SymPy expression equal to the tree on the reals.

    Protected division and logarithm become ``Piecewise`` expressions; the ternary becomes
    ``Piecewise((y, x > 0), (z, True))``.
    """
    import sympy as sp

    symbols = {i: sp.Symbol(n, real=True) for i, n in enumerate(names)}

    def rec(i: int):
        op = int(tree.ops[i])
        if op == CONST:
            return sp.Float(float(tree.vals[i]), 6)
        if op == VAR:
            return symbols[int(tree.vals[i])]
        kids, _ = _children(tree, i)
        a = [rec(k) for k in kids]
        if op == ADD:
            return a[0] + a[1]
        if op == SUB:
            return a[0] - a[1]
        if op == MUL:
            return a[0] * a[1]
        if op == DIV:
            return sp.Piecewise((sp.Integer(1), sp.Eq(a[1], 0)), (a[0] / a[1], True))
        if op == LOG:
            return sp.Piecewise((sp.log(a[0]), a[0] > 0), (sp.Integer(0), True))
        if op == TANH:
            return sp.tanh(a[0])
        if op == MAX:
            return sp.Max(a[0], a[1])
        if op == MIN:
            return sp.Min(a[0], a[1])
        if op == GT:
            return sp.sign(a[0] - a[1])
        if op == LT:
            return sp.sign(a[1] - a[0])
        return sp.Piecewise((a[1], a[0] > 0), (a[2], True))

    return rec(0)


def simplified_formula(tree: Tree, names: tuple[str, ...] = INPUT_NAMES) -> Any:
    """Returns the SymPy-simplified expression of the tree."""
    import sympy as sp

    expr = to_sympy(tree, names)
    try:
        return sp.simplify(expr)
    except (RecursionError, TypeError, ValueError):  # simplify can give up on huge inputs
        return expr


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
    counter = [0]
    body: list[str] = []

    def rec(i: int) -> str:
        op = int(tree.ops[i])
        if op == CONST:
            return repr(float(tree.vals[i]))
        if op == VAR:
            return f"inputs[{int(tree.vals[i])}]"
        kids, _ = _children(tree, i)
        a = [rec(k) for k in kids]
        counter[0] += 1
        v = f"v{counter[0]}"
        if op in _INFIX:
            expr = f"{a[0]} {_INFIX[op]} {a[1]}"
        elif op == DIV:
            expr = f"_pdiv({a[0]}, {a[1]})"
        elif op == LOG:
            expr = f"_plog({a[0]})"
        elif op == TANH:
            expr = f"math.tanh({a[0]})"
        elif op == MAX:
            expr = f"_max({a[0]}, {a[1]})"
        elif op == MIN:
            expr = f"_min({a[0]}, {a[1]})"
        elif op == GT:
            expr = f"_sign({a[0]} - {a[1]})"
        elif op == LT:
            expr = f"_sign({a[1]} - {a[0]})"
        else:
            expr = f"{a[1]} if {a[0]} > 0 else {a[2]}"
        body.append(f"    {v} = {expr}")
        return v

    result = rec(0)
    lines.extend(body)
    lines.append(f"    return {result}")
    return "\n".join(lines) + "\n"
