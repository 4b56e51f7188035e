"""Effect sizes, verdicts and power, checked on synthetic samples drawn here."""

import math

import numpy as np
import pandas as pd
import pytest

from currigen.experiments import pairwise
from currigen.experiments._effects import (
    detectable_difference,
    repetitions_needed,
    shift_intervals,
    verdict,
)
from currigen.experiments._stats import batch_vs_progressive


def _normal(mean: float, sd: float, n: int, seed: int) -> np.ndarray:
    return np.random.default_rng(seed).normal(mean, sd, n)


def test_a_clear_difference_is_better_for_the_lower_cost_and_worse_the_other_way():
    table = pairwise({"a": _normal(0.2, 0.03, 12, 1), "b": _normal(0.4, 0.03, 12, 2)})
    row = table.iloc[0]
    assert row.verdict == "better"
    assert row.ci_high < 0 and row["diff"] == pytest.approx(row.median_a - row.median_b)
    flipped = pairwise({"b": _normal(0.4, 0.03, 12, 2), "a": _normal(0.2, 0.03, 12, 1)})
    assert flipped.iloc[0].verdict == "worse"


def test_a_clear_equivalence_is_equivalent_within_the_margin():
    table = pairwise(
        {"a": _normal(0.3, 0.005, 30, 3), "b": _normal(0.3, 0.005, 30, 4)}, margin=0.03
    )
    row = table.iloc[0]
    assert row.verdict == "equivalent"
    assert -0.03 < row.ci90_low <= row.ci90_high < 0.03
    # The same samples are not equivalent within a margin smaller than their interval.
    tight = pairwise(
        {"a": _normal(0.3, 0.005, 30, 3), "b": _normal(0.3, 0.005, 30, 4)}, margin=1e-4
    )
    assert tight.iloc[0].verdict == "inconclusive"


def test_few_noisy_runs_with_a_small_difference_are_inconclusive():
    table = pairwise({"a": _normal(0.30, 0.1, 5, 5), "b": _normal(0.33, 0.1, 5, 6)})
    row = table.iloc[0]
    assert row.verdict == "inconclusive"
    assert row.ci_low < 0 < row.ci_high  # neither a difference ...
    assert row.ci90_low < -0.03 or row.ci90_high > 0.03  # ... nor an equivalence is shown


def test_equivalence_wins_over_a_difference_smaller_than_the_margin():
    word, note = verdict(p_holm=0.001, ci95=(0.004, 0.01), ci90=(0.005, 0.009), margin=0.03)
    assert word == "equivalent" and "within the margin" in note


def test_a_significant_test_whose_interval_holds_zero_is_inconclusive():
    word, note = verdict(p_holm=0.01, ci95=(-0.2, 0.01), ci90=(-0.15, -0.001), margin=0.03)
    assert word == "inconclusive" and "disagree" in note


def test_no_test_and_no_interval_is_inconclusive():
    nan = (math.nan, math.nan)
    assert verdict(p_holm=math.nan, ci95=nan, ci90=nan, margin=0.03)[0] == "inconclusive"


def test_groups_with_the_same_seeds_are_paired_and_others_are_not():
    seeds = [11, 12, 13, 14, 15]
    a = pd.Series([0.1, 0.2, 0.3, 0.4, 0.5], index=seeds)
    b = pd.Series([0.15, 0.25, 0.35, 0.45, 0.55], index=seeds[::-1])  # order does not matter
    assert bool(pairwise({"a": a, "b": b}).iloc[0].paired)
    c = pd.Series([0.15, 0.25, 0.35, 0.45], index=seeds[:4])  # one run missing
    assert not bool(pairwise({"a": a, "c": c}).iloc[0].paired)


def test_pairing_by_seed_narrows_the_interval_of_matched_runs():
    # b is a's runs plus a constant: paired, the shift is known almost exactly.
    seeds = list(range(20))
    base = _normal(0.3, 0.1, 20, 7)
    noise = _normal(0.0, 0.002, 20, 8)
    a, b = pd.Series(base, index=seeds), pd.Series(base + 0.05 + noise, index=seeds)
    paired = shift_intervals(a.to_numpy(), b.to_numpy(), paired=True)[0]
    unpaired = shift_intervals(a.to_numpy(), b.to_numpy(), paired=False)[0]
    assert paired[1] - paired[0] < unpaired[1] - unpaired[0]


def test_batch_table_carries_the_verdict_of_progressive_against_batch():
    seeds = list(range(10))
    prog = {"m": pd.Series(_normal(0.2, 0.02, 10, 9), index=seeds)}
    bat = {"m": pd.Series(_normal(0.4, 0.02, 10, 10), index=seeds)}
    row = batch_vs_progressive(prog, bat).iloc[0]
    assert row.verdict == "better" and bool(row.paired)


def test_the_detectable_difference_matches_the_textbook_size_and_shrinks_with_more_runs():
    # Normal noise of sd 1, 10 runs a side, one test at 5 %: a t-test needs a shift of about
    # 1.3 sd for 80 % power, and Mann-Whitney a little more.
    ten = detectable_difference({"a": _normal(0, 1, 10, 11), "b": _normal(0, 1, 10, 12)}, n_tests=1)
    assert 0.9 < ten < 1.9
    forty = detectable_difference(
        {"a": _normal(0, 1, 40, 13), "b": _normal(0, 1, 40, 14)}, n_tests=1
    )
    assert forty < ten
    # More pairs mean a stricter Holm threshold, hence a larger detectable difference.
    groups = {k: _normal(0, 1, 10, 20 + i) for i, k in enumerate("abcd")}
    assert detectable_difference(groups, n_tests=6) > detectable_difference(groups, n_tests=1)


def test_the_detectable_difference_is_nan_without_two_groups_of_values():
    assert math.isnan(detectable_difference({"a": [0.1, 0.2], "b": [0.3]}, n_tests=1))


def test_the_repetitions_needed_grow_as_the_difference_shrinks():
    big = repetitions_needed(_normal(0.0, 1, 20, 30), _normal(1.5, 1, 20, 31), n_tests=1)
    small = repetitions_needed(_normal(0.0, 1, 20, 30), _normal(0.6, 1, 20, 31), n_tests=1)
    assert big is not None and small is not None and 2 <= big < small
    same = np.array([0.1, 0.2, 0.3, 0.4])
    assert repetitions_needed(same, same, n_tests=1) is None
