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

#: Number of navigation's controller inputs: 7 readings, their 7 trends and their 7 means
#: (design §3). The default of ``TreeShape.n_inputs``; navigation's kernel in
#: ``domains/navigation/sim`` imports it from here.
N_INPUTS = 21
