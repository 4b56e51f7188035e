"""Tree builders: full, grow and ramped half-and-half (SPEC §4 and §5b).

Heights count nodes, so a leaf has height 1. The builders emit prefix lists directly.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from currigen.gp._opcodes import ARITY, CONST, N_INPUTS, N_OPERATORS, VAR
from currigen.gp._tree import Tree


@dataclass(frozen=True)
class TreeShape:
    """Parameters of the tree language and its builders.

    Attributes:
        min_height: Smallest height used by ramped half-and-half.
        max_height: Largest height of any tree, enforced by every operator.
        constant_range: Ephemeral constants are drawn uniformly from this interval.
        constant_probability: Chance that a terminal is a constant rather than an input.
    """

    min_height: int = 4
    max_height: int = 10
    constant_range: tuple[float, float] = (-5.0, 5.0)
    constant_probability: float = 0.5

    def __post_init__(self) -> None:
        if not 1 <= self.min_height <= self.max_height:
            raise ValueError(
                f"need 1 <= min_height <= max_height, got {self.min_height} and {self.max_height}"
            )


def _terminal(rng: np.random.Generator, shape: TreeShape, ops: list[int], vals: list[float]):
    if rng.random() < shape.constant_probability:
        lo, hi = shape.constant_range
        ops.append(CONST)
        vals.append(float(rng.uniform(lo, hi)))
    else:
        ops.append(VAR)
        vals.append(float(rng.integers(N_INPUTS)))


def _full(rng, shape, height, ops, vals) -> None:
    if height <= 1:
        _terminal(rng, shape, ops, vals)
        return
    op = int(rng.integers(N_OPERATORS))
    ops.append(op)
    vals.append(0.0)
    for _ in range(ARITY[op]):
        _full(rng, shape, height - 1, ops, vals)


def _grow(rng, shape, height, ops, vals) -> None:
    if height <= 1:
        _terminal(rng, shape, ops, vals)
        return
    op = int(rng.integers(N_OPERATORS))
    ops.append(op)
    vals.append(0.0)
    arity = int(ARITY[op])
    heights = rng.integers(1, height, size=arity)  # uniform in 1..h-1
    heights[rng.integers(arity)] = height - 1  # one child keeps the tree at height h
    for h in heights:
        _grow(rng, shape, int(h), ops, vals)


def full_tree(rng: np.random.Generator, height: int, shape: TreeShape = TreeShape()) -> Tree:
    """Builds a tree whose every leaf lies at depth ``height - 1``."""
    ops: list[int] = []
    vals: list[float] = []
    _full(rng, shape, height, ops, vals)
    return Tree(np.array(ops, dtype=np.int8), np.array(vals))


def grow_tree(rng: np.random.Generator, height: int, shape: TreeShape = TreeShape()) -> Tree:
    """Builds a tree of exactly ``height`` with random child heights."""
    ops: list[int] = []
    vals: list[float] = []
    _grow(rng, shape, height, ops, vals)
    return Tree(np.array(ops, dtype=np.int8), np.array(vals))


def grow_prefix(rng: np.random.Generator, height: int, shape: TreeShape) -> tuple[list, list]:
    """Like ``grow_tree`` but returns the raw prefix lists (used by mutation)."""
    ops: list[int] = []
    vals: list[float] = []
    _grow(rng, shape, height, ops, vals)
    return ops, vals


def ramped_half_and_half(
    rng: np.random.Generator, n: int, shape: TreeShape = TreeShape()
) -> list[Tree]:
    """Builds ``n`` trees: the first half full, the second half grow, heights cycling.

    Heights cycle through ``min_height .. max_height`` within each half (SPEC §5b).
    """
    heights = list(range(shape.min_height, shape.max_height + 1))
    n_full = n // 2
    trees = []
    for i in range(n):
        if i < n_full:
            trees.append(full_tree(rng, heights[i % len(heights)], shape))
        else:
            trees.append(grow_tree(rng, heights[(i - n_full) % len(heights)], shape))
    return trees
