"""JGEA's tree operators transcribed from its Java code, on nested nodes, as the test oracle.

Each function follows the Java it names at JGEA 15a32de1 (``jgea.core/.../representation/
tree``) statement by statement, with NumPy's generator in place of Java's: ``Tree.topSubtrees``
(pre-order), ``Tree.equals``, ``Tree.depth``, ``GrowTreeBuilder.build``, ``FullTreeBuilder
.build``, ``RampedHalfAndHalf.build``, ``SubtreeMutation.mutate``, ``TreeUtils.replaceAll`` and
``ConstantsMutation.mutate`` with ``TreeUtils.replaceFirst``. ``currigen.gp._jgea_variation``
runs them compiled on prefix arrays; the tests check both give the same trees from the same
draws.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from currigen.gp import ARITY, CONST, N_INPUTS, VAR, TreeShape

N_OPERATORS = 11


@dataclass(eq=False)
class Node:
    op: int
    val: float = 0.0
    children: list[Node] = field(default_factory=list)

    def equals(self, other: Node) -> bool:  # Tree.equals with Double.equals on the value
        same = (math.isnan(self.val) and math.isnan(other.val)) or (
            self.val == other.val and math.copysign(1, self.val) == math.copysign(1, other.val)
        )
        return (
            self.op == other.op
            and same
            and len(self.children) == len(other.children)
            and all(a.equals(b) for a, b in zip(self.children, other.children, strict=True))
        )

    def height(self) -> int:
        return 1 + max((c.height() for c in self.children), default=0)

    def copy(self) -> Node:
        return Node(self.op, self.val, [c.copy() for c in self.children])


def top_subtrees(t: Node, depth: int = 0) -> list[tuple[Node, int]]:
    out = [(t, depth)]
    for c in t.children:
        out += top_subtrees(c, depth + 1)
    return out


def _terminal(rng, shape) -> Node:
    if rng.random() < shape.constant_probability:
        lo, hi = shape.constant_range
        return Node(CONST, float(rng.uniform(lo, hi)))
    return Node(VAR, float(rng.integers(N_INPUTS)))


def grow(rng, h, shape) -> Node:
    if h == 1:
        return _terminal(rng, shape)
    t = Node(int(rng.integers(N_OPERATORS)))
    n_children = int(ARITY[t.op])
    heights = rng.integers(1, h, size=n_children)  # random.nextInt(h - 1) + 1, each child
    if heights.max() < h - 1:
        heights[rng.integers(n_children)] = h - 1
    t.children = [grow(rng, int(hc), shape) for hc in heights]
    return t


def full(rng, h, shape) -> Node:
    if h == 1:
        return _terminal(rng, shape)
    t = Node(int(rng.integers(N_OPERATORS)))
    t.children = [full(rng, h - 1, shape) for _ in range(ARITY[t.op])]
    return t


def ramped(rng, n, shape) -> list[Node]:
    trees, height = [], shape.min_height
    while len(trees) < n // 2:
        trees.append(full(rng, height, shape))
        height = shape.min_height if height + 1 > shape.max_height else height + 1
    while len(trees) < n:
        trees.append(grow(rng, height, shape))
        height = shape.min_height if height + 1 > shape.max_height else height + 1
    return trees


def replace_all(t: Node, old: Node, new: Node) -> Node:
    if t.equals(old):
        return new.copy()
    return Node(t.op, t.val, [replace_all(c, old, new) for c in t.children])


def replace_first(t: Node, old: Node, new: Node) -> Node:
    if t.equals(old):
        return new.copy()
    rebuilt, replaced = Node(t.op, t.val), False
    for c in t.children:
        new_c = c if replaced else replace_first(c, old, new)
        replaced = replaced or not new_c.equals(c)
        rebuilt.children.append(new_c)
    return rebuilt


def subtree_mutation(rng, parent, shape, replace_all_copies=True) -> Node:
    if parent.height() > shape.max_height:
        return parent
    subtrees = top_subtrees(parent)
    chosen = subtrees[rng.integers(len(subtrees))][0]
    depths = [d for s, d in subtrees if s.equals(chosen)]
    max_depth = max(depths) if replace_all_copies else depths[0]
    new = grow(rng, int(rng.integers(1, shape.max_height - max_depth + 1)), shape)
    if replace_all_copies:
        return replace_all(parent.copy(), chosen, new)
    return replace_first(parent.copy(), chosen, new)


def constants_mutation(rng, parent, sigma) -> Node:
    constants = [s for s, _ in top_subtrees(parent) if not s.children and s.op == CONST]
    if not constants:
        return parent
    chosen = constants[rng.integers(len(constants))]
    new = Node(CONST, chosen.val * (1.0 + rng.standard_normal() * sigma))
    return replace_first(parent, chosen, new)


def mutate_any(rng, parent, shape, sigma) -> Node:
    if rng.integers(2) == 1:
        return constants_mutation(rng, parent, sigma)
    return subtree_mutation(rng, parent, shape)


def to_prefix(t: Node) -> tuple[np.ndarray, np.ndarray]:
    ops, vals = [], []

    def walk(n: Node) -> None:
        ops.append(n.op)
        vals.append(n.val)
        for c in n.children:
            walk(c)

    walk(t)
    return np.array(ops, dtype=np.int8), np.array(vals)


def from_prefix(ops, vals) -> Node:
    pos = 0

    def build() -> Node:
        nonlocal pos
        node = Node(int(ops[pos]), float(vals[pos]))
        pos += 1
        node.children = [build() for _ in range(ARITY[node.op])]
        return node

    return build()


__all__ = ["TreeShape"]
