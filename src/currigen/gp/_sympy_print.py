"""Printers for SymPy formulas of GP trees: text, LaTeX and Python.

Text and LaTeX round constants to ``digits`` significant digits for reading (``digits=17``
shows every double exactly); the Python printer always writes the exact double (``repr``), so
the printed function computes the formula itself. The protected operators print by the
conventions stated under every formula: ``/`` and ``log`` are protected, the ternary reads
``a if c > 0 else b``.
"""

from __future__ import annotations

import sympy as sp
from sympy.printing.latex import LatexPrinter
from sympy.printing.precedence import PRECEDENCE
from sympy.printing.pycode import PythonCodePrinter
from sympy.printing.str import StrPrinter

from currigen.gp._program_print import format_number, latex_number, latex_ternary
from currigen.gp._sympy_ops import IfPositive, ProtectedDiv, ProtectedLog, Sign


def comparison_sides(c: sp.Expr) -> tuple[sp.Expr, str, sp.Expr]:
    """``(left, relation, right)`` with ``c > 0`` exactly where ``left relation right``.

    Negative terms and the constant move to the right: ``x - y + 0.3 > 0`` reads
    ``x > y - 0.3``, and ``0.5 - x > 0`` reads ``x < 0.5``.
    """
    positive, negative, constant = [], [], sp.S.Zero
    for term in sp.Add.make_args(c):
        if term.is_Number:
            constant += term
        elif term.could_extract_minus_sign():
            negative.append(-term)
        else:
            positive.append(term)
    if positive:
        return sp.Add(*positive), ">", sp.Add(*negative) - constant
    return sp.Add(*negative), "<", constant


class FormulaStrPrinter(StrPrinter):
    """Python-like text: ``max``/``min`` in lower case, rounded constants."""

    def __init__(self, digits: int = 4) -> None:
        super().__init__()
        self.digits = digits

    def _print_Float(self, expr: sp.Float) -> str:
        return format_number(float(expr), self.digits)

    def _print_ProtectedDiv(self, expr: ProtectedDiv) -> str:
        x, y = expr.args
        prec = PRECEDENCE["Mul"]
        return f"{self.parenthesize(x, prec)}/{self.parenthesize(y, prec + 1)}"

    def _print_ProtectedLog(self, expr: ProtectedLog) -> str:
        return f"log({self._print(expr.args[0])})"

    def _print_Sign(self, expr: Sign) -> str:
        return f"sign({self._print(expr.args[0])})"

    def _print_IfPositive(self, expr: IfPositive) -> str:
        c, a, b = expr.args
        left, relation, right = comparison_sides(c)
        # IfPositive binds loosest (its precedence), so sums and products parenthesize it;
        # a ternary inside a ternary gets parentheses too.
        a, left, right, b = (
            self.parenthesize(e, PRECEDENCE["Lambda"]) for e in (a, left, right, b)
        )
        return f"{a} if {left} {relation} {right} else {b}"

    def _print_Max(self, expr: sp.Max) -> str:
        return f"max({', '.join(self._print(a) for a in expr.args)})"

    def _print_Min(self, expr: sp.Min) -> str:
        return f"min({', '.join(self._print(a) for a in expr.args)})"


class FormulaLatexPrinter(LatexPrinter):
    """LaTeX with rounded constants, ``\\frac`` for protected division and ``cases`` for the
    ternary (``inline_ternary`` prints ``(a \\text{ if } c > 0 \\text{ else } b)`` instead,
    which matplotlib's mathtext can render)."""

    def __init__(
        self,
        digits: int = 4,
        symbol_names: dict[sp.Symbol, str] | None = None,
        inline_ternary: bool = False,
    ) -> None:
        super().__init__({"symbol_names": symbol_names or {}, "mul_symbol": "dot"})
        self.digits = digits
        self.inline_ternary = inline_ternary

    def _print_Float(self, expr: sp.Float) -> str:
        return latex_number(format_number(float(expr), self.digits))

    def _wrap_power(self, body: str, exp: str | None) -> str:
        return body if exp is None else rf"\left({body}\right)^{{{exp}}}"

    def _print_ProtectedDiv(self, expr: ProtectedDiv, exp: str | None = None) -> str:
        x, y = (self._print(a) for a in expr.args)
        return self._wrap_power(rf"\frac{{{x}}}{{{y}}}", exp)

    def _print_ProtectedLog(self, expr: ProtectedLog, exp: str | None = None) -> str:
        power = "" if exp is None else f"^{{{exp}}}"
        return rf"\log{power}{{\left({self._print(expr.args[0])} \right)}}"

    def _print_Sign(self, expr: Sign, exp: str | None = None) -> str:
        power = "" if exp is None else f"^{{{exp}}}"
        return rf"\operatorname{{sign}}{power}{{\left({self._print(expr.args[0])} \right)}}"

    def _print_IfPositive(self, expr: IfPositive, exp: str | None = None) -> str:
        c, a, b = expr.args
        left, relation, right = comparison_sides(c)
        condition = f"{self._print(left)} {relation} {self._print(right)}"
        body = latex_ternary(self._print(a), condition, self._print(b), self.inline_ternary)
        return self._wrap_power(body, exp)


class FormulaPythonPrinter(PythonCodePrinter):
    """Python source of a formula, calling the ``PYTHON_HELPERS`` for the protected operators;
    constants are the exact doubles."""

    def __init__(self) -> None:
        super().__init__({"fully_qualified_modules": True, "standard": "python3"})

    def _print_Float(self, expr: sp.Float) -> str:
        value = float(expr)
        if value != value:
            return "math.nan"
        if value in (float("inf"), float("-inf")):
            return "math.inf" if value > 0 else "(-math.inf)"
        return repr(value)

    def _print_ProtectedDiv(self, expr: ProtectedDiv) -> str:
        return "_pdiv({}, {})".format(*(self._print(a) for a in expr.args))

    def _print_ProtectedLog(self, expr: ProtectedLog) -> str:
        return f"_plog({self._print(expr.args[0])})"

    def _print_Sign(self, expr: Sign) -> str:
        return f"_sign({self._print(expr.args[0])})"

    def _print_IfPositive(self, expr: IfPositive) -> str:
        c, a, b = (self._print(x) for x in expr.args)
        return f"({a} if {c} > 0 else {b})"

    def _print_Pow(self, expr: sp.Pow, rational: bool = False) -> str:
        # x**2 as x*x: Python's float ** raises OverflowError where IEEE gives inf.
        base, exp = expr.args
        if exp.is_Integer and 2 <= int(exp) <= 4:
            factor = self.parenthesize(base, PRECEDENCE["Mul"] + 1)
            return "(" + "*".join([factor] * int(exp)) + ")"
        return super()._print_Pow(expr, rational=rational)

    def _fold_pairs(self, name: str, args: tuple[sp.Expr, ...]) -> str:
        text = self._print(args[0])
        for arg in args[1:]:
            text = f"{name}({text}, {self._print(arg)})"
        return text

    def _print_Max(self, expr: sp.Max) -> str:
        return self._fold_pairs("_max", expr.args)

    def _print_Min(self, expr: sp.Min) -> str:
        return self._fold_pairs("_min", expr.args)
