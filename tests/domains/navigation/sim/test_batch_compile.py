"""The faster fold, the one-call preparation and the batch compile equal what they replace.

The oracles in ``reference_compile`` are the code as it was; every comparison is bit for bit
(NaN payloads and the sign of zero included).
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from reference_compile import (
    reference_fold_ranges,
    reference_pack_programs,
    reference_prepare_program,
)

from currigen.domains.navigation.sim._compile import (
    compile_program,
    pack_programs,
    prepare_and_compile_all,
    prepare_program,
)
from currigen.domains.navigation.sim._ranges import INPUT_HI, INPUT_LO, fold_ranges
from currigen.gp import (
    MutationConfig,
    TreeShape,
    mutate_all,
    ramped_half_and_half,
    simplify_program,
)
from currigen.gp._opcodes import ARITY, CONST, N_INPUTS, N_OPERATORS, VAR

# Constants that sit on the edges the fold decides on: zero of both signs, the input bounds,
# tiny, huge and non-finite values (a simplified program may hold inf and NaN).
SPECIAL = (0.0, -0.0, 1.0, -1.0, 2.0, -2.0, 0.5, 4.2, -4.2, 1e-300, 5e-324, 1e308, -1e308,
           np.inf, -np.inf, np.nan)  # fmt: skip


def _random_program(rng: np.random.Generator, depth: int) -> tuple[np.ndarray, np.ndarray]:
    ops: list[int] = []
    vals: list[float] = []
    pending = [depth]
    while pending:
        d = pending.pop()
        if d == 0 or rng.random() < 0.25:
            if rng.random() < 0.5:
                ops.append(CONST)
                pick = rng.integers(len(SPECIAL) + 1)
                vals.append(SPECIAL[pick] if pick < len(SPECIAL) else rng.uniform(-5, 5))
            else:
                ops.append(VAR)
                vals.append(float(rng.integers(N_INPUTS)))
            continue
        op = int(rng.integers(N_OPERATORS))
        ops.append(op)
        vals.append(0.0)
        pending.extend([d - 1] * int(ARITY[op]))
    return np.array(ops, dtype=np.int8), np.array(vals, dtype=np.float64)


def _same(a: tuple, b: tuple) -> bool:
    return all(
        x.dtype == y.dtype and x.shape == y.shape and x.tobytes() == y.tobytes()
        for x, y in zip(a, b, strict=True)
    )


def _trees(seed: int, n: int = 12) -> list:
    """Random trees as a run makes them: ramped half-and-half and two rounds of mutants."""
    rng = np.random.default_rng(seed)
    shape = TreeShape(min_height=1, max_height=int(rng.integers(2, 9)))
    trees = ramped_half_and_half(rng, n, shape)
    mutants = mutate_all(rng, trees, shape, MutationConfig())
    return trees + mutants + mutate_all(rng, mutants, shape, MutationConfig())


@settings(max_examples=60, deadline=None)
@given(st.integers(0, 2**32 - 1), st.integers(0, 7))
def test_the_fold_equals_the_fold_before_on_programs_full_of_edge_constants(seed, depth):
    rng = np.random.default_rng(seed)
    for _ in range(10):
        ops, vals = _random_program(rng, depth)
        want = reference_fold_ranges(ops, vals, INPUT_LO, INPUT_HI)
        assert _same(fold_ranges(ops, vals, INPUT_LO, INPUT_HI), want)
        # Narrow input ranges decide more comparisons, wider ones fewer.
        for scale in (0.01, 100.0):
            want = reference_fold_ranges(ops, vals, INPUT_LO * scale, INPUT_HI * scale)
            assert _same(fold_ranges(ops, vals, INPUT_LO * scale, INPUT_HI * scale), want)


@settings(max_examples=30, deadline=None)
@given(st.integers(0, 2**32 - 1))
def test_prepare_program_equals_the_three_passes_before_on_random_trees(seed):
    for tree in _trees(seed):
        want = reference_prepare_program(tree.ops, tree.vals)
        assert _same(prepare_program(tree.ops, tree.vals), want)


@settings(max_examples=60, deadline=None)
@given(st.integers(0, 2**32 - 1), st.integers(0, 7))
def test_the_fold_leaves_nothing_to_simplify_so_the_third_pass_could_go(seed, depth):
    rng = np.random.default_rng(seed)
    for _ in range(10):
        ops, vals = _random_program(rng, depth)
        folded = fold_ranges(ops, vals, INPUT_LO, INPUT_HI)
        assert _same(simplify_program(*folded), folded)
        assert _same(prepare_program(ops, vals), reference_prepare_program(ops, vals))


@settings(max_examples=30, deadline=None)
@given(st.integers(0, 2**32 - 1), st.integers(1, 40))
def test_the_batch_equals_prepare_then_compile_tree_by_tree(seed, n):
    trees = _trees(seed, n)
    got = prepare_and_compile_all([t.ops for t in trees], [t.vals for t in trees])
    assert len(got) == len(trees)
    for tree, (ops, vals, compiled) in zip(trees, got, strict=True):
        want_ops, want_vals = prepare_program(tree.ops, tree.vals)
        want = compile_program(want_ops, want_vals)
        assert _same((ops, vals), (want_ops, want_vals))
        assert _same(compiled[:2], want[:2])
        assert compiled[2:] == want[2:] and all(type(v) is int for v in compiled[2:])
    compiled = [c for _, _, c in got]
    assert _same(pack_programs(compiled), reference_pack_programs(compiled))


def test_the_batch_of_nothing_is_nothing():
    assert prepare_and_compile_all([], []) == []


@pytest.mark.parametrize("n", [0, 1, 5])
def test_packing_equals_the_packing_before(n):
    trees = _trees(3, 3)[:n]
    compiled = [compile_program(*prepare_program(t.ops, t.vals)) for t in trees]
    assert _same(pack_programs(compiled), reference_pack_programs(compiled))
