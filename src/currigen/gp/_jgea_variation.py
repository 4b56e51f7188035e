"""JGEA's tree builders and mutations, as the authors' code ran them (the ``jgea`` profile).

Read from JGEA 15a32de1 (elsalibymichel/jgea, the jar of 2026-01-11), ``jgea.core``'s
``representation/tree``: ``GrowTreeBuilder``, ``FullTreeBuilder``, ``RampedHalfAndHalf``,
``SubtreeMutation`` with its default ``replaceAll = true``, ``TreeUtils.replaceAll`` and
``numeric/ConstantsMutation``; and ``Representations.srTree`` in ``jgea.experimenter``, which
lists the two mutations in that order. How they differ from design §4 and §5b:

- *Grow*: child heights are uniform in 1..h-1, and one child drawn at random is set to h-1
  only when none of them already is (design §5b always sets one).
- *Ramped half-and-half*: the height cycle goes on from the full half into the grow half
  instead of starting again.
- *Subtree mutation*: every subtree structurally equal to the chosen one is replaced by the
  same new subtree, whose height is uniform in 1..(max height - the deepest copy's depth);
  a tree already over the height limit is returned unchanged.
- *Constant mutation* multiplies ONE constant, drawn uniformly among the constant leaves, by
  ``1 + sigma * N(0, 1)``; the new value goes to the first leaf (in prefix order) holding the
  same value, as ``TreeUtils.replaceFirst`` does. A tree without constants is unchanged.
- MAP-Elites mutates with subtree mutation only (``Solvers.mapElites`` takes the
  representation's first mutation); the seeded warm start draws one of the two for each
  mutant (``Representation.seeded``), which is :meth:`JgeaTreeGenotype.mutate_any_all`.

Java's random numbers cannot be reproduced, so the draws come from NumPy's generator; the
distributions and the order of the choices are JGEA's. Structural equality is JGEA's
``Tree.equals``: same opcodes and bit-identical values (input index or constant).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numba
import numpy as np

from currigen.gp._builders import (
    TreeShape,
    _append,
    _terminal,
    concatenate_programs,
    max_nodes,
    split_concatenated,
)
from currigen.gp._opcodes import ARITY, CONST, N_OPERATORS
from currigen.gp._structure import node_depths
from currigen.gp._tree import Tree

_ARITY = ARITY


@numba.njit(cache=True)
def _build_jgea(rng, height, grow, p_const, lo, hi, ops, vals, m0):
    """JGEA's full (``grow=False``) or grow tree of ``height`` at ``ops[m0:]``; returns the end.

    Pre-order with an explicit stack, so the draws come in the recursive builders' order.
    """
    pending = np.empty(5 * height, dtype=np.int64)
    pending[0] = height
    sp = 1
    m = m0
    while sp > 0:
        sp -= 1
        h = pending[sp]
        if h <= 1:
            _terminal(rng, p_const, lo, hi, ops, vals, m)
            m += 1
            continue
        op = rng.integers(0, N_OPERATORS)
        ops[m] = op
        vals[m] = 0.0
        m += 1
        arity = int(_ARITY[op])
        if grow:
            heights = rng.integers(1, h, size=arity)  # uniform in 1..h-1
            if heights.max() < h - 1:  # only when no child keeps the height already
                heights[rng.integers(0, arity)] = h - 1
        else:
            heights = np.full(arity, h - 1)
        for c in range(arity - 1, -1, -1):  # first child on top
            pending[sp] = heights[c]
            sp += 1
    return m


@numba.njit(cache=True)
def _ramped_jgea(rng, n, min_h, max_h, p_const, lo, hi):
    buf_ops = np.empty(1024, dtype=np.int8)
    buf_vals = np.empty(1024)
    ptr = np.zeros(n + 1, dtype=np.int64)
    m = 0
    height = min_h
    for i in range(n):
        size = (3**height - 1) // 2
        ops = np.empty(size, dtype=np.int8)
        vals = np.empty(size)
        k = _build_jgea(rng, height, i >= n // 2, p_const, lo, hi, ops, vals, 0)
        buf_ops, buf_vals, m = _append(buf_ops, buf_vals, m, ops[:k], vals[:k])
        ptr[i + 1] = m
        height += 1  # one cycle through both halves
        if height > max_h:
            height = min_h
    return buf_ops[:m].copy(), buf_vals[:m].copy(), ptr


@numba.njit(cache=True)
def _subtree_ends(ops):
    """One past the last node of every node's subtree, ``(n,)``, in one backward pass."""
    n = ops.shape[0]
    ends = np.empty(n, dtype=np.int64)
    stack = np.empty(n, dtype=np.int64)  # ends of the subtrees to the right, nearest on top
    sp = 0
    for i in range(n - 1, -1, -1):
        end = i + 1
        for _ in range(_ARITY[ops[i]]):
            sp -= 1
            end = stack[sp]
        ends[i] = end
        stack[sp] = end
        sp += 1
    return ends


@numba.njit(cache=True)
def _same_value(x, y):
    """Java's ``Double.equals``: the same bits, so -0.0 differs from 0.0 and NaN equals NaN."""
    if np.isnan(x) or np.isnan(y):
        return np.isnan(x) and np.isnan(y)
    return x == y and np.signbit(x) == np.signbit(y)


@numba.njit(cache=True)
def _equal_subtrees(ops, vals, ends, a, b):
    """Whether the subtrees at ``a`` and ``b`` are equal as JGEA's ``Tree.equals`` says."""
    size = ends[a] - a
    if ends[b] - b != size:
        return False
    for k in range(size):
        if ops[a + k] != ops[b + k] or not _same_value(vals[a + k], vals[b + k]):
            return False
    return True


@numba.njit(cache=True)
def _subtree_mutation_jgea(rng, ops, vals, max_height, p_const, lo, hi, replace_all):
    depths = node_depths(ops)
    if depths.max() + 1 > max_height:
        return ops.copy(), vals.copy()
    n = ops.shape[0]
    ends = _subtree_ends(ops)
    node = rng.integers(0, n)
    # The copies to replace: every subtree equal to the chosen one, or the first (prefix
    # order) with replaceFirst; the new height leaves room below the deepest of them.
    copies = np.zeros(n, dtype=np.bool_)
    n_copies = 0
    deepest = 0
    for j in range(n):
        if _equal_subtrees(ops, vals, ends, node, j):
            copies[j] = True
            n_copies += 1
            deepest = max(deepest, depths[j])
            if not replace_all:
                break
    new_height = rng.integers(1, max_height - deepest + 1)
    largest = (3**new_height - 1) // 2  # a full ternary tree
    new_ops = np.empty(largest, dtype=np.int8)
    new_vals = np.empty(largest)
    k = _build_jgea(rng, new_height, True, p_const, lo, hi, new_ops, new_vals, 0)
    # Copies never nest (a proper subtree is smaller than its ancestor), so one pass replaces
    # each of them, left to right.
    out_ops = np.empty(n + n_copies * k, dtype=np.int8)
    out_vals = np.empty(n + n_copies * k)
    m = 0
    i = 0
    while i < n:
        if copies[i]:
            out_ops[m : m + k] = new_ops[:k]
            out_vals[m : m + k] = new_vals[:k]
            m += k
            i = ends[i]
        else:
            out_ops[m] = ops[i]
            out_vals[m] = vals[i]
            m += 1
            i += 1
    return out_ops[:m].copy(), out_vals[:m].copy()


@numba.njit(cache=True)
def _constant_mutation_jgea(rng, ops, vals, sigma):
    n_const = 0
    for i in range(ops.shape[0]):
        if ops[i] == CONST:
            n_const += 1
    out = vals.copy()
    if n_const == 0:
        return ops.copy(), out
    pick = rng.integers(0, n_const)
    k = -1
    chosen = 0
    for i in range(ops.shape[0]):
        if ops[i] == CONST:
            k += 1
            if k == pick:
                chosen = i
                break
    new = vals[chosen] * (1.0 + rng.standard_normal() * sigma)
    for i in range(ops.shape[0]):  # replaceFirst: the first leaf equal to the chosen one
        if ops[i] == CONST and _same_value(vals[i], vals[chosen]):
            out[i] = new
            break
    return ops.copy(), out


@numba.njit(cache=True)
def _mutate_all_jgea(
    rng, ops, vals, ptr, any_operator, sigma, max_height, p_const, lo, hi, replace_all
):
    n = ptr.shape[0] - 1
    buf_ops = np.empty(2 * ops.shape[0] + 64, dtype=np.int8)
    buf_vals = np.empty(2 * ops.shape[0] + 64)
    out_ptr = np.zeros(n + 1, dtype=np.int64)
    m = 0
    for i in range(n):
        a, b = ptr[i], ptr[i + 1]
        if any_operator and rng.integers(0, 2) == 1:  # [subtree, constants], drawn uniformly
            new_ops, new_vals = _constant_mutation_jgea(rng, ops[a:b], vals[a:b], sigma)
        else:
            new_ops, new_vals = _subtree_mutation_jgea(
                rng, ops[a:b], vals[a:b], max_height, p_const, lo, hi, replace_all
            )
        buf_ops, buf_vals, m = _append(buf_ops, buf_vals, m, new_ops, new_vals)
        out_ptr[i + 1] = m
    return buf_ops[:m].copy(), buf_vals[:m].copy(), out_ptr


def jgea_ramped_half_and_half(
    rng: np.random.Generator, n: int, shape: TreeShape = TreeShape()
) -> list[Tree]:
    """JGEA's ``RampedHalfAndHalf``: ``n // 2`` full trees, then grow trees, heights cycling
    through ``min_height .. max_height`` across both halves."""
    lo, hi = shape.constant_range
    ops, vals, ptr = _ramped_jgea(
        rng, n, shape.min_height, shape.max_height, shape.constant_probability, lo, hi
    )
    return split_concatenated(ops, vals, ptr)


def jgea_grow_tree(rng: np.random.Generator, height: int, shape: TreeShape = TreeShape()) -> Tree:
    """JGEA's ``GrowTreeBuilder``: a tree of exactly ``height``."""
    ops = np.empty(max_nodes(height), dtype=np.int8)
    vals = np.empty(max_nodes(height))
    lo, hi = shape.constant_range
    m = _build_jgea(rng, height, True, shape.constant_probability, lo, hi, ops, vals, 0)
    return Tree._built(ops[:m].copy(), vals[:m].copy())


def _mutate_batch(rng, trees, shape, sigma, any_operator, replace_all) -> list[Tree]:
    if not trees:
        return []
    ops, vals, ptr = concatenate_programs([t.ops for t in trees], [t.vals for t in trees])
    lo, hi = shape.constant_range
    out = _mutate_all_jgea(
        rng,
        ops,
        vals,
        ptr,
        any_operator,
        sigma,
        shape.max_height,
        shape.constant_probability,
        lo,
        hi,
        replace_all,
    )
    return split_concatenated(*out)


def jgea_subtree_mutation(
    rng: np.random.Generator, tree: Tree, shape: TreeShape = TreeShape(), replace_all=True
) -> Tree:
    """JGEA's ``SubtreeMutation`` (``replaceAll`` by default)."""
    return _mutate_batch(rng, [tree], shape, 0.0, False, replace_all)[0]


def jgea_constant_mutation(rng: np.random.Generator, tree: Tree, sigma: float = 0.25) -> Tree:
    """JGEA's ``ConstantsMutation``: one constant times ``1 + sigma * N(0, 1)``."""
    return Tree._built(*_constant_mutation_jgea(rng, tree.ops, tree.vals, sigma))


@dataclass(frozen=True)
class JgeaTreeGenotype:
    """GP trees varied as JGEA's ``srTree`` representation does (see the module docstring).

    Attributes:
        shape: Tree language and builder parameters (JGEA's srTree defaults are design §4's:
            heights 4..10, constants uniform in [-5, 5], half of the terminals constants).
        constant_sigma: ``sigma`` of the multiplicative constant mutation (JGEA's
            ``ephemeralSigmaMut``, 0.25).
        replace_all: Subtree mutation replaces every equal copy (JGEA's default) or only the
            first.
    """

    shape: TreeShape = field(default_factory=TreeShape)
    constant_sigma: float = 0.25
    replace_all: bool = True

    def random(self, rng: np.random.Generator, n: int) -> list[Tree]:
        return jgea_ramped_half_and_half(rng, n, self.shape)

    def mutate(self, rng: np.random.Generator, parent: Tree) -> Tree:
        return self.mutate_all(rng, [parent])[0]

    def mutate_all(self, rng: np.random.Generator, parents: Sequence[Tree]) -> list[Tree]:
        """Subtree mutation of each parent: MAP-Elites' only operator in JGEA."""
        return _mutate_batch(
            rng, list(parents), self.shape, self.constant_sigma, False, self.replace_all
        )

    def mutate_any_all(self, rng: np.random.Generator, parents: Sequence[Tree]) -> list[Tree]:
        """Subtree or constant mutation, drawn uniformly for each parent (the seeded start)."""
        return _mutate_batch(
            rng, list(parents), self.shape, self.constant_sigma, True, self.replace_all
        )

    def to_json(self, solution: Tree) -> dict[str, Any]:
        return solution.to_dict()

    def from_json(self, data: Any) -> Tree:
        return Tree.from_dict(data, n_inputs=self.shape.n_inputs)
