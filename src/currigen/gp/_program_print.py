"""Text, LaTeX and Python for a program exactly as the interpreter evaluates it.

These printers need nothing but the tree, so they always work, on any program (non-finite
folded constants included) and in time linear in its size: they are the fallback when SymPy
cannot finish. Parentheses follow the evaluation order exactly (``a + (b + c)`` keeps its
parentheses, since floating-point addition is not associative), and every display choice is
an IEEE identity: ``x + (-2)`` reads ``x - 2``, ``sign(x - y) ? a : b`` reads
``a if x > y else b``, and ``(x + k) ? a : b`` reads ``a if x > -k else b``. The Python form
therefore returns the interpreter's value bit for bit.
"""

from __future__ import annotations

import math

from currigen.gp._nodes import Node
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

#: Helper functions the Python printer calls, with the interpreter's semantics (design §4).
PYTHON_HELPERS = """\
def _pdiv(x, y):
    return 1.0 if y == 0 else x / y


def _plog(x):
    return math.log(x) if x > 0 else 0.0


def _sign(x):
    if x > 0:
        return 1.0
    if x < 0:
        return -1.0
    return 0.0 if x == 0 else x


def _max(x, y):
    return math.nan if x != x or y != y else (x if x >= y else y)


def _min(x, y):
    return math.nan if x != x or y != y else (x if x <= y else y)
"""


def format_number(value: float, digits: int) -> str:
    """``value`` to ``digits`` significant digits; 17 or more gives the exact shortest repr."""
    if digits >= 17 or value != value or value in (float("inf"), float("-inf")):
        return repr(value)
    return f"{value:.{digits}g}"


# Binding strength: a child binding less tightly than its parent gets parentheses.
_TERNARY, _SUM, _NEGATIVE, _PRODUCT, _ATOM = range(5)


class _Style:
    """What differs between the text, LaTeX and Python forms."""

    add, sub, mul = " + ", " - ", "*"
    #: \frac and _pdiv(...) group their operands; text x/y needs parentheses around them.
    div_groups = False
    ternary_strength = _TERNARY
    function_names = {LOG: "log", TANH: "tanh", MAX: "max", MIN: "min", GT: "sign", LT: "sign"}

    def __init__(self, names: tuple[str, ...], digits: int) -> None:
        self.names = names
        self.digits = digits

    def number(self, value: float) -> str:
        return format_number(value, self.digits)

    def div(self, x: str, y: str) -> str:
        return f"{x}/{y}"

    def call(self, name: str, *args: str) -> str:
        return f"{name}({', '.join(args)})"

    def parens(self, text: str) -> str:
        return f"({text})"

    def ternary(self, a: str, condition: str, b: str) -> str:
        return f"{a} if {condition} else {b}"


class _Latex(_Style):
    mul = r" \cdot "
    div_groups = True
    ternary_strength = _ATOM  # a cases block delimits itself
    function_names = {
        LOG: r"\log",
        TANH: r"\tanh",
        MAX: r"\max",
        MIN: r"\min",
        GT: r"\operatorname{sign}",
        LT: r"\operatorname{sign}",
    }

    def number(self, value: float) -> str:
        return latex_number(format_number(value, self.digits))

    def div(self, x: str, y: str) -> str:
        return rf"\frac{{{x}}}{{{y}}}"

    def call(self, name: str, *args: str) -> str:
        return rf"{name}\left({', '.join(args)}\right)"

    def parens(self, text: str) -> str:
        return rf"\left({text}\right)"

    def __init__(self, names: tuple[str, ...], digits: int, inline_ternary: bool) -> None:
        super().__init__(names, digits)
        self.inline_ternary = inline_ternary

    def ternary(self, a: str, condition: str, b: str) -> str:
        return latex_ternary(a, condition, b, self.inline_ternary)


class _Python(_Style):
    div_groups = True
    function_names = {
        LOG: "_plog",
        TANH: "math.tanh",
        MAX: "_max",
        MIN: "_min",
        GT: "_sign",
        LT: "_sign",
    }

    def number(self, value: float) -> str:
        if math.isnan(value):
            return "math.nan"
        if math.isinf(value):
            return "math.inf" if value > 0 else "-math.inf"
        return repr(value)

    def div(self, x: str, y: str) -> str:
        return f"_pdiv({x}, {y})"


class _Printer:
    def __init__(self, style: _Style) -> None:
        self.style = style

    def __call__(self, node: Node) -> str:
        return self.print(node)[0]

    def print(self, node: Node) -> tuple[str, int]:
        """``(text, binding strength)`` of ``node``."""
        s, op, kids = self.style, node.op, node.children
        if op == CONST:
            text = s.number(node.value)
            return text, _NEGATIVE if text.startswith("-") else _ATOM
        if op == VAR:
            return s.names[int(node.value)], _ATOM
        if op == IF:
            a, b = (self.child(k, _TERNARY + 1) for k in kids[1:])
            return s.ternary(a, self.condition(kids[0]), b), s.ternary_strength
        if op == DIV:
            if s.div_groups:
                return s.div(self(kids[0]), self(kids[1])), _ATOM
            return s.div(self.child(kids[0], _NEGATIVE), self.child(kids[1], _ATOM)), _PRODUCT
        if op in (ADD, SUB, MUL):
            return self.binary(op, kids[0], kids[1]), _SUM if op != MUL else _PRODUCT
        name = s.function_names[op]
        if op == GT:
            return s.call(name, self.binary(SUB, kids[0], kids[1])), _ATOM
        if op == LT:
            return s.call(name, self.binary(SUB, kids[1], kids[0])), _ATOM
        return s.call(name, *(self.child(k, _TERNARY + 1) for k in kids)), _ATOM

    def child(self, node: Node, strength: int) -> str:
        text, own = self.print(node)
        return text if own >= strength else self.style.parens(text)

    def binary(self, op: int, x: Node, y: Node) -> str:
        if op in (ADD, SUB) and y.is_const and y.value < 0:  # x + (-k) is exactly x - k
            op, y = (SUB if op == ADD else ADD), Node(CONST, -y.value)
        if op == MUL:
            left, right = self.child(x, _NEGATIVE), self.child(y, _ATOM)
        else:  # the right operand of a sum keeps its parentheses: a + (b + c) != (a + b) + c
            left, right = self.child(x, _SUM), self.child(y, _NEGATIVE + 1)
        return left + {ADD: self.style.add, SUB: self.style.sub, MUL: self.style.mul}[op] + right

    def condition(self, c: Node) -> str:
        """Text equivalent to ``c > 0`` (each form is an IEEE identity, NaN included)."""
        if c.op in (GT, SUB, LT):
            x, y = c.children
            relation = "<" if c.op == LT else ">"
            return f"{self.child(x, _SUM)} {relation} {self.child(y, _SUM)}"
        if c.op == ADD and any(k.is_const for k in c.children):
            x, k = c.children if c.children[1].is_const else c.children[::-1]
            return f"{self.child(x, _SUM)} > {self(Node(CONST, -k.value))}"
        return f"{self.child(c, _SUM)} > 0"


def latex_ternary(a: str, condition: str, b: str, inline: bool) -> str:
    """``a if condition else b`` as a ``cases`` block, or inline for matplotlib's mathtext."""
    if inline:
        return rf"\left({a} \;\mathrm{{if}}\; {condition} \;\mathrm{{else}}\; {b}\right)"
    return (
        rf"\begin{{cases}} {a} & \text{{if }} {condition} \\ {b} & \text{{otherwise}} "
        r"\end{cases}"
    )


def latex_number(text: str) -> str:
    r"""LaTeX for a formatted number (``1.5e-07`` becomes ``1.5 \cdot 10^{-7}``)."""
    if text in ("inf", "-inf", "nan"):
        return {"inf": r"\infty", "-inf": r"-\infty", "nan": r"\mathrm{NaN}"}[text]
    if "e" in text:
        mantissa, exponent = text.split("e")
        return rf"{mantissa} \cdot 10^{{{int(exponent)}}}"
    return text


def program_text(node: Node, names: tuple[str, ...], *, digits: int = 4) -> str:
    """One-line text of ``node`` (inputs named ``names``), constants to ``digits`` significant
    digits."""
    return _Printer(_Style(names, digits))(node)


def program_latex(
    node: Node,
    names: tuple[str, ...],
    *,
    digits: int = 4,
    inline_ternary: bool = False,
) -> str:
    """LaTeX of ``node`` (``cases`` for the ternary, ``\\frac`` for protected division)."""
    return _Printer(_Latex(names, digits, inline_ternary))(node)


def program_python_expression(node: Node, names: tuple[str, ...]) -> str:
    """A Python expression computing ``node`` bit for bit (uses the helpers of
    the :data:`PYTHON_HELPERS`)."""
    return _Printer(_Python(names, 17))(node)
