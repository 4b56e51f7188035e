"""Readable, exact formulas of a tree: text, LaTeX, SymPy and a standalone Python function.

:func:`readable_formula` is the entry point. It always succeeds, in two tiers:

1. **Exact rewriting** (:func:`currigen.gp._simplify.simplify_for_display`): constant folding,
   dead ternaries and IEEE identities. The result returns the interpreter's value bit for bit
   on every input, and prints in linear time, so this tier never fails.
2. **SymPy**, under a time limit: the rewritten tree becomes a SymPy expression with the
   protected operators as functions SymPy can reason with (:mod:`currigen.gp._sympy_ops`).
   SymPy's automatic simplification plus their exact rules (collecting terms, cancelling
   ``x - x``, dropping ternaries whose condition it can decide) usually shrink the formula;
   ``sympy.simplify`` then gets the time that is left. Every step is an identity on the reals.

The smaller of the two is shown (the exact one on a tie). The Python export is always the
exact tier, so it reproduces the simulator's tree output; currigen never evaluates generated
text itself.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from currigen.gp._input_space import InputSpace, space_for
from currigen.gp._intervals import INPUT_DOMAINS
from currigen.gp._nodes import Node, to_node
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
from currigen.gp._program_print import program_latex, program_python_expression, program_text
from currigen.gp._simplify import display_node
from currigen.gp._sympy_build import FormulaError, symbols, sympy_size, tidy, to_sympy
from currigen.gp._timelimit import TimeLimitExceeded, call_with_time_limit
from currigen.gp._tree import Tree

#: Where a formula equals its tree, for each input domain (see ``INPUT_DOMAINS``).
DOMAIN_TEXT = {
    "any": "on every input, NaN and infinities included",
    "finite": "on every finite input",
    "in-range": "on every input within its range",
}

#: Seconds SymPy may spend on one formula by default (building, simplifying and printing).
DEFAULT_TIME_LIMIT = 5.0

#: Above this many nodes ``sympy.simplify`` is not tried: on real policies it never finished
#: within 5 s past about 40 nodes, and never found a smaller form than building the
#: expression did (measured with ``currigen policy stats``, see docs/inputs.md).
SIMPLIFY_MAX_NODES = 40


@dataclass(frozen=True)
class Formula:
    """A tree's formula, ready to print.

    Attributes:
        text: One line, constants to ``digits`` significant digits.
        latex: The same formula as LaTeX.
        method: ``"sympy"`` or ``"exact rewriting"``: which tier produced ``text``.
        note: Why that tier (for example that SymPy ran out of time); empty if nothing to say.
        tree_nodes: Nodes of the tree as given.
        rewritten_nodes: Nodes after exact rewriting (constant folding, dead branches, ...).
        nodes: Nodes of the formula shown (operators plus leaves).
        seconds: Wall time spent.
        expression: The SymPy expression shown, or None for the exact tier.
        exact: The exactly rewritten program, as a nested node.
        digits: Significant digits of the constants in ``text`` and ``latex``.
        inputs: The input domain on which the formula equals the tree (``INPUT_DOMAINS``).
        space: The names, symbols and bounds of the inputs.
    """

    text: str
    latex: str
    method: str
    note: str
    tree_nodes: int
    rewritten_nodes: int
    nodes: int
    seconds: float
    expression: Any
    exact: Node
    digits: int
    inputs: str
    space: InputSpace

    @property
    def inputs_used(self) -> tuple[str, ...]:
        """Names of the inputs the formula reads, in input order."""
        if self.expression is not None:
            names = {str(s) for s in self.expression.free_symbols}
        else:
            names = {self.space.names[int(n.value)] for n in _walk(self.exact) if n.op == VAR}
        return tuple(name for name in self.space.names if name in names)


def readable_formula(
    tree: Tree | tuple[np.ndarray, np.ndarray],
    *,
    time_limit: float = DEFAULT_TIME_LIMIT,
    digits: int = 4,
    inputs: str = "finite",
    inline_ternary: bool = False,
    space: InputSpace | None = None,
) -> Formula:
    """The simplest exact formula of ``tree`` found within ``time_limit`` seconds.

    Args:
        tree: A tree, or a raw prefix program ``(ops, vals)`` (which may hold non-finite
            constants, as folded programs do).
        time_limit: Seconds for SymPy; 0 shows the exact rewriting only.
        digits: Significant digits of the constants shown (17 shows every double exactly).
        inputs: The input domain the formula must be exact on (``any``, ``finite`` or
            ``in-range``; see :data:`INPUT_DOMAINS`). SymPy reasons on the reals, so it is
            not tried for ``any``.
        inline_ternary: Print the ternary as ``(a if c else b)`` in LaTeX, not as ``cases``
            (matplotlib's mathtext cannot render ``cases``).
        space: The inputs' names, LaTeX symbols and bounds (the domain's); by default
            ``x0, x1, ...`` over every double.
    """
    if inputs not in INPUT_DOMAINS:
        raise ValueError(f"inputs={inputs!r}; choose one of {', '.join(INPUT_DOMAINS)}")
    started = time.monotonic()
    ops, vals = (tree.ops, tree.vals) if isinstance(tree, Tree) else tree
    space = space_for(ops, vals, space)
    exact = display_node(ops, vals, inputs, space)
    best = Formula(
        text=program_text(exact, space.names, digits=digits),
        latex=program_latex(exact, space.latex, digits=digits, inline_ternary=inline_ternary),
        method="exact rewriting",
        note="",
        tree_nodes=len(ops),
        rewritten_nodes=exact.size(),
        nodes=exact.size(),
        seconds=0.0,
        expression=None,
        exact=exact,
        digits=digits,
        inputs=inputs,
        space=space,
    )
    if inputs == "any":
        best = replace(best, note="SymPy not tried: its reals hold no NaN or infinite inputs")
    elif time_limit > 0:
        best = _try_sympy(best, started + time_limit, inline_ternary)
    else:
        best = replace(best, note="SymPy not tried (time limit 0)")
    return replace(best, seconds=time.monotonic() - started)


def _try_sympy(exact: Formula, deadline: float, inline: bool) -> Formula:
    """The SymPy formula if it is smaller than ``exact``; else ``exact`` with a note why not.

    Building the expression (where SymPy's automatic simplification and our operators' rules
    do most of the work) and ``sympy.simplify`` each run within what is left of the deadline.
    """
    from currigen.gp._sympy_print import FormulaLatexPrinter, FormulaStrPrinter

    latex_names = dict(zip(symbols(exact.space.names), exact.space.latex, strict=True))

    def render(expr: Any) -> Formula:
        expr = tidy(expr)
        return replace(
            exact,
            text=FormulaStrPrinter(exact.digits).doprint(expr),
            latex=FormulaLatexPrinter(exact.digits, latex_names, inline).doprint(expr),
            method="sympy",
            expression=expr,
            nodes=sympy_size(expr),
        )

    def left() -> float:
        return deadline - time.monotonic()

    try:
        built = call_with_time_limit(left(), lambda: render(to_sympy(exact.exact, exact.space)))
    except TimeLimitExceeded:
        return replace(exact, note="SymPy did not finish within the time limit")
    except FormulaError as exc:
        return replace(exact, note=str(exc))
    except (ArithmeticError, RecursionError, TypeError, ValueError, AttributeError) as exc:
        return replace(exact, note=f"SymPy failed ({type(exc).__name__}: {exc})")
    best = built if built.nodes < exact.nodes else exact
    if built.nodes > SIMPLIFY_MAX_NODES:
        note = f"sympy.simplify skipped ({built.nodes} nodes > {SIMPLIFY_MAX_NODES})"
    else:
        outcome = _simplified(built, left, render)
        note = outcome if isinstance(outcome, str) else ""
        if isinstance(outcome, Formula) and outcome.nodes < best.nodes:
            best = outcome
    if best is exact:
        note = "; ".join(filter(None, ["SymPy found nothing smaller", note]))
    return replace(best, note=note)


def _simplified(
    built: Formula, left: Callable[[], float], render: Callable[[Any], Formula]
) -> Formula | str:
    """``sympy.simplify`` of the built expression within the time left, or why not."""
    import sympy as sp

    try:
        return call_with_time_limit(left(), lambda: render(sp.simplify(built.expression)))
    except TimeLimitExceeded:
        return "sympy.simplify did not finish within the time limit"
    except (ArithmeticError, RecursionError, TypeError, ValueError, AttributeError) as exc:
        return f"sympy.simplify failed ({type(exc).__name__})"


def _walk(node: Node):
    pending = [node]
    while pending:
        current = pending.pop()
        yield current
        pending.extend(current.children)


def simplified_formula(
    tree: Tree, *, time_limit: float = DEFAULT_TIME_LIMIT, space: InputSpace | None = None
) -> Any:
    """The SymPy expression of :func:`readable_formula` (None if the exact tier won)."""
    return readable_formula(tree, time_limit=time_limit, space=space).expression


# --------------------------------------------------------------------------------------------
# Plain forms
# --------------------------------------------------------------------------------------------


def to_infix(tree: Tree, names: tuple[str, ...] | None = None) -> str:
    """The tree as given, fully parenthesized (``pdiv``/``plog`` name the protected forms).

    This is the ``formula`` field of policy files: no rewriting, one node per operator. Inputs
    are called ``names`` (the domain's), by default ``x0, x1, ...``.
    """
    if names is None:
        names = space_for(tree.ops, tree.vals, None).names
    templates = {
        ADD: "({0} + {1})",
        SUB: "({0} - {1})",
        MUL: "({0} * {1})",
        DIV: "pdiv({0}, {1})",
        LOG: "plog({0})",
        TANH: "tanh({0})",
        MAX: "max({0}, {1})",
        MIN: "min({0}, {1})",
        GT: "sign({0} - {1})",
        LT: "sign({1} - {0})",
        IF: "({1} if {0} > 0 else {2})",
    }

    def show(n: Node) -> str:
        if n.op == CONST:
            return f"({n.value:.4g})" if n.value < 0 else f"{n.value:.4g}"
        if n.op == VAR:
            return names[int(n.value)]
        return templates[n.op].format(*(show(child) for child in n.children))

    return show(to_node(tree.ops, tree.vals))


def to_latex(
    tree: Tree,
    *,
    simplify: bool = True,
    time_limit: float = DEFAULT_TIME_LIMIT,
    space: InputSpace | None = None,
) -> str:
    """LaTeX of the tree's readable formula (``simplify=False``: of its exact rewriting)."""
    return readable_formula(tree, time_limit=time_limit if simplify else 0.0, space=space).latex


def to_python(
    tree: Tree | tuple[np.ndarray, np.ndarray],
    name: str = "policy",
    inputs: str = "any",
    space: InputSpace | None = None,
) -> str:
    """The source of a standalone function ``name(inputs) -> float`` (needs only ``math``).

    It computes the exactly rewritten tree, so it returns the interpreter's value bit for bit
    on every input of the domain ``inputs`` (``any``: every double, NaN included); its
    docstring shows the formula. It unpacks the inputs under the names of ``space`` (by
    default ``x0, x1, ...``).
    """
    from currigen.gp._program_print import PYTHON_HELPERS
    from currigen.gp._wrap import wrap_formula

    ops, vals = (tree.ops, tree.vals) if isinstance(tree, Tree) else tree
    formula = readable_formula((ops, vals), time_limit=0.0, inputs=inputs, space=space)
    space = formula.space
    shown = wrap_formula(f"a' = {formula.text}", width=96, indent=4)
    body = wrap_formula(program_python_expression(formula.exact, space.names), width=92, indent=0)
    unpack = wrap_formula(", ".join(space.names), width=92, indent=0)
    lines = [
        "import math",
        "",
        "",
        PYTHON_HELPERS,
        "",
        f"def {name}(inputs):",
        f'    """GP policy exported by currigen: {space.summary} -> raw output a\'.',
        "",
        f"    ``inputs`` holds {space.n} floats in the order of {space.order}. Every division is",
        "    protected (1 where the divisor is 0), and so is log (0 where x <= 0). The result",
        f"    is the tree's value bit for bit {DOMAIN_TEXT[inputs]}.",
        "",
        *(f"    {line}" for line in shown),
        '    """',
        "    (",
        *(f"        {line}" for line in unpack),
        "    ) = inputs",
        "    return (",
        *(f"        {line}" for line in body),
        "    )",
    ]
    return "\n".join(lines) + "\n"
