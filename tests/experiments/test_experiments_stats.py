import math

import numpy as np
import pytest
from scipy.stats import mannwhitneyu

from currigen.experiments import a12_magnitude, holm, pairwise, vargha_delaney_a12
from currigen.experiments._stats import batch_vs_progressive, compare, significance_matrix


def test_a12_matches_hand_counted_pairs():
    # pairs (a, b): (1,1) tie, (1,2) loss, (2,1) win, (2,2) tie, (3,1) win, (3,2) win
    # -> (3 wins + 0.5 * 2 ties) / 6 pairs = 4/6
    assert vargha_delaney_a12([1, 2, 3], [1, 2]) == pytest.approx(4 / 6)
    assert vargha_delaney_a12([1, 2], [1, 2, 3]) == pytest.approx(2 / 6)


def test_a12_extremes_ties_and_empty_groups():
    assert vargha_delaney_a12([5, 6], [1, 2]) == 1.0
    assert vargha_delaney_a12([1, 2], [5, 6]) == 0.0
    assert vargha_delaney_a12([3, 3], [3, 3, 3]) == 0.5
    assert math.isnan(vargha_delaney_a12([], [1.0]))


def test_a12_equals_mann_whitney_u_over_mn():
    rng = np.random.default_rng(0)
    a, b = rng.normal(0, 1, 7).round(1), rng.normal(0.5, 1, 9).round(1)  # rounding makes ties
    u = mannwhitneyu(a, b).statistic
    assert vargha_delaney_a12(a, b) == pytest.approx(u / (len(a) * len(b)))


@pytest.mark.parametrize(
    ("a12", "word"),
    [(0.5, "negligible"), (0.6, "small"), (0.35, "medium"), (0.9, "large"), (math.nan, "n/a")],
)
def test_a12_magnitude_uses_vargha_delaney_thresholds(a12, word):
    assert a12_magnitude(a12) == word


def test_holm_matches_hand_computation():
    # sorted: 0.01*4=0.04, 0.02*3=0.06, 0.03*2=0.06 (monotone), 0.5*1=0.5
    adjusted = holm([0.03, 0.01, 0.5, 0.02])
    np.testing.assert_allclose(adjusted, [0.06, 0.04, 0.5, 0.06])


def test_holm_caps_at_one_and_skips_nan():
    adjusted = holm([0.6, math.nan, 0.9])  # 2 * 0.6 = 1.2 -> 1; then max(1, 0.9) = 1
    assert math.isnan(adjusted[1])
    np.testing.assert_allclose(adjusted[[0, 2]], [1.0, 1.0])
    np.testing.assert_allclose(holm([0.4, math.nan, 0.9])[[0, 2]], [0.8, 0.9])
    assert holm([]).shape == (0,)


def test_degenerate_comparisons_give_nan_with_a_note_not_an_error():
    tied = compare([0.2, 0.2, 0.2], [0.2, 0.2])
    assert math.isnan(tied["p"]) and "tied" in tied["note"] and tied["A12"] == 0.5
    small = compare([0.1], [0.2, 0.3])
    assert math.isnan(small["p"]) and "fewer than 2" in small["note"]
    empty = compare([], [])
    assert math.isnan(empty["A12"]) and math.isnan(empty["median_a"])


def test_pairwise_corrects_over_all_pairs_and_flags_significance():
    groups = {
        "a": [0.1, 0.11, 0.12, 0.13, 0.14, 0.15],
        "b": [0.5, 0.51, 0.52, 0.53, 0.54, 0.55],
        "c": [0.1, 0.5, 0.12, 0.52, 0.14, 0.54],
    }
    table = pairwise(groups)
    assert list(zip(table.method_a, table.method_b, strict=True)) == [
        ("a", "b"),
        ("a", "c"),
        ("b", "c"),
    ]
    np.testing.assert_allclose(table.p_holm, holm(table.p))
    assert table.significant.tolist() == [True, False, False]
    assert table.A12[0] == 0.0


def test_significance_matrix_is_mirrored_with_complementary_a12():
    table = pairwise({"a": [1, 2, 3, 4], "b": [5, 6, 7, 8]})
    matrix = significance_matrix(table, ["a", "b"])
    assert matrix.loc["a", "a"] == "-"
    assert "A12 0.00" in matrix.loc["a", "b"] and "A12 1.00" in matrix.loc["b", "a"]


def test_pairwise_with_a_single_repetition_is_all_nan_and_never_significant():
    table = pairwise({"a": [0.1], "b": [0.2], "c": [0.3]})
    assert table.p_holm.isna().all() and not table.significant.any()


def test_batch_comparison_handles_methods_without_batch_runs():
    table = batch_vs_progressive({"a": [1, 2, 3], "b": [4, 5, 6]}, {"a": [7, 8, 9]})
    assert table.n_batch.tolist() == [3, 0]
    assert math.isnan(table.p[1]) and "fewer than 2" in table.note[1]
