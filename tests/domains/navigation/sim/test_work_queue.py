"""The batch kernel's work queue: every program is claimed once, whoever claims it.

The kernel's threads take programs from a shared atomic counter (``_work_queue``) instead of
fixed blocks. These tests check the counter itself under real contention and that the batch
kernel writes the same records, bit for bit, whatever the number of workers.
"""

from __future__ import annotations

import numba
import numpy as np
import pytest

import currigen.domains.navigation.sim._evaluate as evaluate_module
from currigen.domains.navigation.arena import random_arena
from currigen.domains.navigation.sim import Evaluator
from currigen.domains.navigation.sim._episodes import _simulate_batch
from currigen.domains.navigation.sim._work_queue import claim_next
from currigen.gp import ramped_half_and_half


@numba.njit(parallel=True)
def _claim_all(n_items, n_workers, claimed_by, counter):
    for w in numba.prange(n_workers):
        while True:
            i = claim_next(counter)
            if i >= n_items:
                break
            claimed_by[i] += w + 1  # a double claim would show as a sum of two workers


@pytest.mark.parametrize("n_workers", [1, 2, 7])
def test_each_item_is_claimed_exactly_once(n_workers):
    n_items = 200_000
    claimed_by = np.zeros(n_items, dtype=np.int64)
    counter = np.zeros(1, dtype=np.int64)
    _claim_all(n_items, n_workers, claimed_by, counter)
    assert counter[0] == n_items + n_workers  # each worker's last claim finds the queue empty
    assert claimed_by.min() >= 1 and claimed_by.max() <= n_workers
    counts = np.bincount(claimed_by, minlength=n_workers + 1)
    assert counts[0] == 0 and counts.sum() == n_items


def test_claim_next_refuses_anything_but_an_int64_array():
    @numba.njit
    def claim_float(counter):
        return claim_next(counter)

    with pytest.raises(numba.TypingError):
        claim_float(np.zeros(1))


def _recorded_batch(monkeypatch):
    """The arguments of one real kernel call: 40 random trees of mixed size on 3 arenas."""
    calls = []
    original = evaluate_module.simulate_batch

    def record(*args):
        calls.append(args)
        original(*args)

    monkeypatch.setattr(evaluate_module, "simulate_batch", record)
    rng = np.random.default_rng(5)
    trees = ramped_half_and_half(rng, 40)
    arenas = [random_arena(np.random.default_rng(s)) for s in range(3)]
    Evaluator(cache_size=0).evaluate(trees, arenas)
    assert len(calls) == 1
    return calls[0]


def test_records_do_not_depend_on_how_many_workers_claim_the_programs(monkeypatch):
    args = list(_recorded_batch(monkeypatch))
    outputs = list(args[-1][:6])  # final, mean and min distance, collisions, position, steps
    results = []
    for n_workers in (1, 2, 3, 64):  # 64: far more workers than programs or threads
        for out in outputs:
            out[...] = -1  # anything left unwritten shows
        _simulate_batch(n_workers, *args)
        results.append([out.copy() for out in outputs])
    assert all((out != -1).all() for out in results[0])
    for other in results[1:]:
        for a, b in zip(results[0], other, strict=True):
            assert np.array_equal(a, b)
