"""Tree builders: full, grow and ramped half-and-half (design §4 and §5b).

Heights count nodes, so a leaf has height 1. The builders emit prefix lists directly.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numba
import numpy as np

from currigen.gp._opcodes import ARITY, CONST, N_INPUTS, N_OPERATORS, VAR
from currigen.gp._tree import Tree

_ARITY = ARITY


@dataclass(frozen=True)
class TreeShape:
    """Parameters of the tree language and its builders.

    Attributes:
        min_height: Smallest height used by ramped half-and-half.
        max_height: Largest height of any tree, enforced by every operator.
        constant_range: Ephemeral constants are drawn uniformly from this interval.
        constant_probability: Chance that a terminal is a constant rather than an input.
        n_inputs: Inputs a tree reads; an input leaf holds an index in ``0 .. n_inputs - 1``.
            The domain says how many (the default is the navigation plug-in's 21, which every
            tree of the records was built with).
    """

    min_height: int = 4
    max_height: int = 10
    constant_range: tuple[float, float] = (-5.0, 5.0)
    constant_probability: float = 0.5
    n_inputs: int = N_INPUTS

    def __post_init__(self) -> None:
        if isinstance(self.n_inputs, bool) or not isinstance(self.n_inputs, int):
            raise ValueError(f"n_inputs must be a whole number, got {self.n_inputs!r}")
        if self.n_inputs < 1:
            raise ValueError(f"a tree reads at least one input, got n_inputs={self.n_inputs}")
        if not 1 <= self.min_height <= self.max_height:
            raise ValueError(
                f"need 1 <= min_height <= max_height, got {self.min_height} and {self.max_height}"
            )


# The builders are numba kernels because mutation calls them about 80,000 times in a full run
# and Python-level draws cost a microsecond each. Numba's ``Generator`` methods draw exactly as
# NumPy's do and advance the caller's generator, so trees and later draws are the same as
# with the plain-Python statement of these algorithms (kept in the tests, which compare both).
# Trees are built with an explicit stack in pre-order: draws happen node by node, first child
# first, exactly as the recursive definition orders them.


def max_nodes(height: int) -> int:
    """Largest possible node count of a tree of ``height`` (a full ternary tree)."""
    return (3**height - 1) // 2


@numba.njit(cache=True)
def _leaf(rng, p_const, lo, hi, n_inputs, ops, vals, m):
    if rng.random() < p_const:
        ops[m] = CONST
        vals[m] = rng.uniform(lo, hi)
    else:
        ops[m] = VAR
        vals[m] = float(rng.integers(0, n_inputs))


@numba.njit(cache=True)
def _terminal(rng, p_const, lo, hi, ops, vals, m):
    """:func:`_leaf` of a tree with the default 21 inputs (the JGEA builders' terminal)."""
    _leaf(rng, p_const, lo, hi, N_INPUTS, ops, vals, m)


@numba.njit(cache=True)
def _build(rng, height, grow, p_const, lo, hi, n_inputs, ops, vals, m0):
    """Writes a full (``grow=False``) or grow tree of ``height`` at ``ops[m0:]``.

    Returns the index one past its last node.
    """
    pending = np.empty(2 * height + 3 * height, dtype=np.int64)  # heights still to build
    pending[0] = height
    sp = 1
    m = m0
    while sp > 0:
        sp -= 1
        h = pending[sp]
        if h <= 1:
            _leaf(rng, p_const, lo, hi, n_inputs, ops, vals, m)
            m += 1
            continue
        op = rng.integers(0, N_OPERATORS)
        ops[m] = op
        vals[m] = 0.0
        m += 1
        arity = int(_ARITY[op])
        if grow:
            heights = rng.integers(1, h, size=arity)  # uniform in 1..h-1
            heights[rng.integers(0, arity)] = h - 1  # one child keeps the tree at height h
        else:
            heights = np.full(arity, h - 1)
        for c in range(arity - 1, -1, -1):  # first child on top
            pending[sp] = heights[c]
            sp += 1
    return m


def _tree(rng: np.random.Generator, height: int, shape: TreeShape, grow: bool):
    ops = np.empty(max_nodes(height), dtype=np.int8)
    vals = np.empty(max_nodes(height))
    lo, hi = shape.constant_range
    m = _build(rng, height, grow, shape.constant_probability, lo, hi, shape.n_inputs, ops, vals, 0)
    return ops[:m].copy(), vals[:m].copy()


def full_tree(rng: np.random.Generator, height: int, shape: TreeShape = TreeShape()) -> Tree:
    """Builds a tree whose every leaf lies at depth ``height - 1``."""
    return Tree._built(*_tree(rng, height, shape, grow=False))


def grow_tree(rng: np.random.Generator, height: int, shape: TreeShape = TreeShape()) -> Tree:
    """Builds a tree of exactly ``height`` with random child heights."""
    return Tree._built(*_tree(rng, height, shape, grow=True))


def concatenate_programs(
    ops_list: Sequence[np.ndarray], vals_list: Sequence[np.ndarray]
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(ops, vals, ptr)``: prefix programs end to end for a batch kernel, program ``i`` at
    ``ptr[i]:ptr[i+1]`` (the inverse of :func:`split_concatenated`)."""
    ptr = np.zeros(len(ops_list) + 1, dtype=np.int64)
    np.cumsum([len(o) for o in ops_list], out=ptr[1:])
    ops = np.concatenate(ops_list).astype(np.int8, copy=False)
    vals = np.concatenate(vals_list).astype(np.float64, copy=False)
    return ops, vals, ptr


def split_concatenated(ops: np.ndarray, vals: np.ndarray, ptr: np.ndarray) -> list[Tree]:
    """Trees ``i`` = ``ops[ptr[i]:ptr[i+1]]`` (with ``vals``) of a batch kernel's output.

    The trees are views into ``ops`` and ``vals``, which only the batch kernels of this
    package make (well-formed, int8 and float64, C-contiguous), so they are not re-validated.
    """
    bounds = ptr.tolist()  # Python ints slice faster than NumPy integers
    built = Tree._built
    return [built(ops[a:b], vals[a:b]) for a, b in zip(bounds[:-1], bounds[1:], strict=True)]


@numba.njit(cache=True)
def _append(buf_ops, buf_vals, m, ops, vals):
    """Copies a tree to ``buf[m:]``, growing the buffers if needed; returns them and the end."""
    k = ops.shape[0]
    if m + k > buf_ops.shape[0]:
        size = 2 * (m + k)
        grown_ops = np.empty(size, dtype=np.int8)
        grown_vals = np.empty(size)
        grown_ops[:m] = buf_ops[:m]
        grown_vals[:m] = buf_vals[:m]
        buf_ops, buf_vals = grown_ops, grown_vals
    buf_ops[m : m + k] = ops
    buf_vals[m : m + k] = vals
    return buf_ops, buf_vals, m + k


@numba.njit(cache=True)
def _ramped(rng, heights, n_full, p_const, lo, hi, n_inputs):
    n = heights.shape[0]
    buf_ops = np.empty(1024, dtype=np.int8)
    buf_vals = np.empty(1024)
    ptr = np.zeros(n + 1, dtype=np.int64)
    m = 0
    for i in range(n):
        size = (3 ** heights[i] - 1) // 2
        ops = np.empty(size, dtype=np.int8)
        vals = np.empty(size)
        k = _build(rng, heights[i], i >= n_full, p_const, lo, hi, n_inputs, ops, vals, 0)
        buf_ops, buf_vals, m = _append(buf_ops, buf_vals, m, ops[:k], vals[:k])
        ptr[i + 1] = m
    return buf_ops[:m].copy(), buf_vals[:m].copy(), ptr


def ramped_half_and_half(
    rng: np.random.Generator, n: int, shape: TreeShape = TreeShape()
) -> list[Tree]:
    """Builds ``n`` trees: the first half full, the second half grow, heights cycling.

    Heights cycle through ``min_height .. max_height`` within each half (design §5b).
    """
    cycle = list(range(shape.min_height, shape.max_height + 1))
    n_full = n // 2
    heights = [cycle[i % len(cycle)] for i in range(n_full)]
    heights += [cycle[i % len(cycle)] for i in range(n - n_full)]
    lo, hi = shape.constant_range
    levels = np.array(heights, dtype=np.int64)
    p_const, n_inputs = shape.constant_probability, shape.n_inputs
    ops, vals, ptr = _ramped(rng, levels, n_full, p_const, lo, hi, n_inputs)
    return split_concatenated(ops, vals, ptr)
