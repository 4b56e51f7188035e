"""Nested, hashable nodes for printing and rewriting a prefix program.

The simulator works on flat prefix arrays; printers and the display rewrites need children by
name and structural equality ("are these two subtrees the same?"), so they use nested tuples:
``Node(op, value, children)``. Two nodes are equal exactly when their subtrees are identical,
and an identical subtree computes identical bits on the same inputs.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from currigen.gp._opcodes import ARITY, CONST, VAR


class Node(NamedTuple):
    """One node: opcode, value (the constant of ``CONST``, the input index of ``VAR``, else 0)
    and its children in order."""

    op: int
    value: float
    children: tuple[Node, ...] = ()

    @property
    def is_const(self) -> bool:
        return self.op == CONST

    def size(self) -> int:
        return 1 + sum(child.size() for child in self.children)


def to_node(ops: np.ndarray, vals: np.ndarray) -> Node:
    """The nested form of the prefix program ``(ops, vals)``.

    Walks from the end like the interpreter, so no recursion limit applies to deep trees.
    """
    stack: list[Node] = []
    for i in range(len(ops) - 1, -1, -1):
        op = int(ops[i])
        if op in (CONST, VAR):
            stack.append(Node(op, float(vals[i])))
            continue
        arity = int(ARITY[op])
        children = tuple(stack.pop() for _ in range(arity))
        stack.append(Node(op, 0.0, children))
    if len(stack) != 1:
        raise ValueError(f"the prefix program leaves {len(stack)} values, not one tree")
    return stack[0]


def to_program(node: Node) -> tuple[np.ndarray, np.ndarray]:
    """The prefix arrays ``(ops int8, vals float64)`` of ``node``."""
    ops: list[int] = []
    vals: list[float] = []
    pending = [node]
    while pending:
        current = pending.pop()
        ops.append(current.op)
        vals.append(current.value)
        pending.extend(reversed(current.children))
    return np.array(ops, dtype=np.int8), np.array(vals, dtype=np.float64)
