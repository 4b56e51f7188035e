"""JGEA's tree syntax: read a ``Tree.toString()`` string into a :class:`Tree`, and write one.

JGEA (the authors' GP library) prints a tree as ``op(child;child;...)``: ``+(x3;*(0.5;x20))``.
Its operator names for the 11 operators of design §4 are ``+ - * p÷ plog max min tanh > <
ternary``. Its inputs are named ``i01`` .. ``i21`` (``MultivariateRealFunction.varNames``);
the oracle files write them ``x0`` .. ``x20``. Both are read; input k is currigen's input k,
whose order under the ``jgea`` profile is JGEA's: 7 readings ``[target distance, target
angle, rays -1.57 .. 1.57]``, then their 7 trends, then their 7 means.

Constants are written in plain decimal (``0.001``, ``1000000000.0``, never ``1.0E9``), with the
shortest digits that read back to the same double. That is what JGEA's own parser
(``NumericTreeUtils.parse``, pattern ``-?[0-9]+(\\.[0-9]+)?``) accepts; ``Double.toString``
writes the same for values from 1e-3 up to 1e7. The reader also accepts exponents.
"""

from __future__ import annotations

import re
from decimal import Decimal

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
from currigen.gp._tree import MAX_NODES, Tree, TreeFormatError

#: JGEA's name of each operator (``Element.Operator.toString``).
JGEA_NAMES = {
    ADD: "+",
    SUB: "-",
    MUL: "*",
    DIV: "p÷",
    LOG: "plog",
    MAX: "max",
    MIN: "min",
    TANH: "tanh",
    GT: ">",
    LT: "<",
    IF: "ternary",
}
_NAME_TO_OP = {name: op for op, name in JGEA_NAMES.items()}
# Longest names first, so that "plog" is not read as something shorter.
_OPERATOR = re.compile(
    r"\s*(" + "|".join(re.escape(n) for n in sorted(_NAME_TO_OP, key=len, reverse=True)) + r")\s*\("
)
_NUMBER = re.compile(r"\s*(-?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][+-]?[0-9]+)?)\s*")
_NAME = re.compile(r"\s*([A-Za-z][A-Za-z0-9_]*)\s*")
_SEPARATOR = re.compile(r"\s*;")
_CLOSE = re.compile(r"\s*\)")
_UNSUPPORTED = ("÷", "log", "exp", "sin", "cos", "1÷", "_", "√", "²", "relu", "^")

#: The two ways of naming input k: ``"x"`` writes ``x{k}``, ``"i"`` writes JGEA's ``i{k+1:02}``.
INPUT_STYLES = ("x", "i")


def parse_jgea_tree(text: str) -> Tree:
    """Reads a JGEA tree string (``Tree.toString()``) into a :class:`Tree`.

    Raises:
        TreeFormatError: the text is not a tree of the 11 operators, the inputs ``x0..x20`` /
            ``i01..i21`` and finite constants; the message names the position and the fix.
    """
    if not isinstance(text, str) or not text.strip():
        raise TreeFormatError("the JGEA tree is empty; write one such as '+(x0;*(0.5;x1))'")
    ops: list[int] = []
    vals: list[float] = []
    pending: list[int] = []  # per open operator, the operands it still expects
    pos = 0
    while True:
        pos, op, val = _read_node(text, pos)
        ops.append(op)
        vals.append(val)
        if len(ops) > MAX_NODES:
            raise TreeFormatError(f"the JGEA tree has more than {MAX_NODES:,} nodes")
        if op not in (CONST, VAR):
            pending.append(int(ARITY[op]))
            continue
        pos = _after_operand(text, pos, pending)
        if not pending:
            break
    if text[pos:].strip():
        raise _error(text, pos, "text after the end of the tree")
    return Tree(np.array(ops, dtype=np.int8), np.array(vals, dtype=np.float64))


def _read_node(text: str, pos: int) -> tuple[int, int, float]:
    """One operator head ``name(`` or one leaf at ``pos``: ``(next position, op, value)``."""
    m = _OPERATOR.match(text, pos)
    if m:
        return m.end(), _NAME_TO_OP[m.group(1)], 0.0
    m = _NUMBER.match(text, pos)
    if m and not _NAME.match(text, m.end()):
        value = float(m.group(1))
        if not np.isfinite(value):
            raise _error(text, pos, f"the constant {m.group(1)} is not a finite double")
        return m.end(), CONST, value
    m = _NAME.match(text, pos)
    if m:
        return m.end(), VAR, float(_input_index(text, pos, m.group(1)))
    raise _error(text, pos, "expected an operator such as '+(', an input such as x3, or a number")


def _after_operand(text: str, pos: int, pending: list[int]) -> int:
    """After a complete operand: closes the operators it completes, or steps over the ``;``
    before the next operand."""
    while pending:
        pending[-1] -= 1
        if pending[-1] > 0:
            m = _SEPARATOR.match(text, pos)
            if not m:
                raise _error(text, pos, "expected ';' before the next operand")
            return m.end()
        m = _CLOSE.match(text, pos)
        if not m:
            if not text[pos:].strip():
                raise _error(text, pos, "expected ')': the text ends inside an operator")
            raise _error(text, pos, "expected ')' after the operator's last operand")
        pos = m.end()
        pending.pop()
    return pos


def _input_index(text: str, pos: int, name: str) -> int:
    m = re.fullmatch(r"x([0-9]+)", name)
    if m and int(m.group(1)) < N_INPUTS:
        return int(m.group(1))
    m = re.fullmatch(r"i([0-9]{2})", name)
    if m and 1 <= int(m.group(1)) <= N_INPUTS:
        return int(m.group(1)) - 1
    if name in _UNSUPPORTED:
        raise _error(text, pos, f"JGEA's operator {name!r} is not one of the 11 of design §4")
    raise _error(text, pos, f"unknown input {name!r}; the inputs are x0..x20 (or JGEA's i01..i21)")


def _error(text: str, pos: int, what: str) -> TreeFormatError:
    shown = text[max(0, pos - 20) : pos + 20]
    return TreeFormatError(f"JGEA tree, character {pos}: {what} (near {shown!r})")


def java_plain_double(value: float) -> str:
    """A double in plain decimal with its shortest round-trip digits: ``2.5``, ``-0.0``,
    ``0.00012``, ``1000000000.0``; JGEA's parser reads it back exactly."""
    value = float(value)
    if not np.isfinite(value):
        raise ValueError(f"{value!r} has no JGEA tree syntax (constants are finite)")
    text = format(Decimal(repr(value)), "f")
    if "." not in text:
        text += ".0"
    return text


def to_jgea_string(tree: Tree, *, inputs: str = "x") -> str:
    """The tree in JGEA's ``Tree.toString()`` syntax.

    Args:
        tree: any :class:`Tree`.
        inputs: ``"x"`` writes input k as ``x{k}`` (the oracle's naming); ``"i"`` as JGEA's
            own ``i01`` .. ``i21``.
    """
    if inputs not in INPUT_STYLES:
        raise ValueError(f"inputs must be one of {INPUT_STYLES}, not {inputs!r}")
    parts: list[str] = []
    # The children still to close, per open operator (a prefix walk keeps them in a stack).
    pending: list[int] = []
    for op, val in zip(tree.ops.tolist(), tree.vals.tolist(), strict=True):
        if op == CONST:
            parts.append(java_plain_double(val))
        elif op == VAR:
            parts.append(f"x{int(val)}" if inputs == "x" else f"i{int(val) + 1:02d}")
        else:
            parts.append(JGEA_NAMES[op] + "(")
            pending.append(int(ARITY[op]))
            continue
        while pending:
            pending[-1] -= 1
            if pending[-1] > 0:
                parts.append(";")
                break
            parts.append(")")
            pending.pop()
    return "".join(parts)
