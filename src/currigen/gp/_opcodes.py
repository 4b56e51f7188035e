"""Opcodes of the GP tree language (design §4).

A tree is a flat prefix array of these opcodes plus a parallel array of float values: the
constant of a ``CONST`` leaf, the input index of a ``VAR`` leaf, and 0 for operators.
"""

from __future__ import annotations

import numpy as np

ADD, SUB, MUL, DIV, LOG, MAX, MIN, TANH, GT, LT, IF, CONST, VAR = range(13)

#: Number of operator (non-terminal) opcodes; operators are ``0 .. N_OPERATORS - 1``.
N_OPERATORS = 11

#: Arity of every opcode, indexed by opcode.
ARITY = np.array([2, 2, 2, 2, 1, 2, 2, 1, 2, 2, 3, 0, 0], dtype=np.int8)

#: Readable names, indexed by opcode (used in JSON and formulas).
NAMES = ("add", "sub", "mul", "div", "log", "max", "min", "tanh", "gt", "lt", "if", "const", "var")

NAME_TO_OP = {name: op for op, name in enumerate(NAMES)}

#: Number of controller inputs: 7 readings, their 7 trends and their 7 means (design §3).
N_INPUTS = 21

_READINGS = ("ray_m90", "ray_m45", "ray_0", "ray_p45", "ray_p90", "target_dist", "target_angle")

#: Input names in input order, used when printing formulas.
INPUT_NAMES = tuple(
    [f"{r}" for r in _READINGS] + [f"d_{r}" for r in _READINGS] + [f"m_{r}" for r in _READINGS]
)
