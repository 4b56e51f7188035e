"""How large a difference is, how sure we are of it, and what the campaign could have seen.

A p-value alone cannot tell "no difference" from "not enough data". For a pair of methods
(``a``, ``b``) on one metric this module gives:

* ``diff``: ``median(a) - median(b)``. Every metric is a cost, so a negative ``diff`` means
  ``a`` is better.
* A 95 % BCa bootstrap interval of ``diff`` (``scipy.stats.bootstrap``, 9,999 resamples, a
  fixed seed so the tables are reproducible). The resampling is *paired* when both groups hold
  the same seeds: a campaign gives repetition ``k`` of every method the same seed (common
  random numbers), so the runs are matched by seed and resampled together. Otherwise (a failed
  run on one side) each group is resampled on its own.
* The 90 % interval of the same bootstrap distribution, for the equivalence test: two one-sided
  tests at 5 % each reject "``diff <= -m``" and "``diff >= m``" exactly when the 90 % interval
  lies inside ``(-m, m)``. ``m`` is the campaign's ``equivalence_margin`` (default 0.03).
* A verdict (:func:`verdict`), for ``a`` against ``b``:

  - ``equivalent``: the 90 % interval lies inside ``(-m, m)``. This wins over a detected
    difference: a real difference smaller than the margin is a difference nobody cares about
    (the note says so).
  - ``better`` / ``worse``: the Holm-corrected two-sided Mann-Whitney p is below 0.05 *and*
    the 95 % interval lies wholly below / above 0 (both tests must agree).
  - ``inconclusive``: anything else. Neither a difference nor an equivalence is shown; more
    repetitions (see ``campaign --plan``) may settle it.

**The detectable difference** of a metric (:func:`detectable_difference`) is the smallest shift
of the median that this campaign's design would detect with 80 % power. It is estimated by
resampling the campaign's own runs: (1) every method's final values are centred on their
median and the residuals of all methods are pooled (the noise of this metric, whatever its
shape); (2) 400 simulated comparisons draw two groups of ``n`` residuals with replacement
(``n``: the median group size), add ``delta`` to the second, and run the two-sided Mann-Whitney
test at ``0.05 / k`` (``k``: the number of pairs; Holm's first step, so a conservative bound);
(3) the power at ``delta`` is the fraction of rejections, and bisection finds the smallest
``delta`` whose power reaches 0.8. The same draws serve every ``delta`` (common random numbers),
so the power rises smoothly with it.

**The repetitions a pair needs** (:func:`repetitions_needed`, for ``campaign --plan``) come from
the same simulation, drawing each group from that method's own values (so the observed
difference and spreads are kept), and searching the smallest ``n`` whose power reaches 0.8.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Mapping, Sequence

import numpy as np
from scipy.stats import DegenerateDataWarning, bootstrap, mannwhitneyu

#: The campaign default of ``equivalence_margin`` (in the metric's own unit).
DEFAULT_MARGIN = 0.03
POWER = 0.8
CONFIDENCE = 0.95
EQUIVALENCE_CONFIDENCE = 0.90
#: Resamples of the BCa intervals and simulated comparisons of the power estimates.
RESAMPLES = 9_999
SIMULATIONS = 400
#: Fixed seeds: the same campaign always gets the same intervals and power estimates.
_BOOTSTRAP_SEED = 2027_01_01
_POWER_SEED = 2027_01_02
#: The largest design ``repetitions_needed`` searches (the campaign loader's limit too).
MAX_REPETITIONS = 1000

VERDICTS = ("better", "worse", "equivalent", "inconclusive")


def _median_shift(a: np.ndarray, b: np.ndarray, axis: int = -1) -> np.ndarray:
    return np.median(a, axis=axis) - np.median(b, axis=axis)


def shift_intervals(
    a: Sequence[float], b: Sequence[float], *, paired: bool
) -> tuple[tuple[float, float], tuple[float, float], str]:
    """95 % and 90 % BCa intervals of ``median(a) - median(b)``, and a note.

    Args:
        a: ``(m,)`` values of the first group.
        b: ``(n,)`` values of the second; with ``paired``, ``n == m`` and ``b[i]`` matches
            ``a[i]``.
        paired: Resample the pairs ``(a[i], b[i])`` together.

    Returns:
        ``((low95, high95), (low90, high90), note)``; NaN bounds (and a note saying why) when
        a group has fewer than 3 values or the bootstrap distribution is degenerate.
    """
    x, y = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    nan = (math.nan, math.nan)
    if min(len(x), len(y)) < 3:
        return nan, nan, "fewer than 3 values in a group; no interval"
    if np.unique(np.concatenate([x, y])).size == 1:
        return (0.0, 0.0), (0.0, 0.0), "all values tied"
    common = {"paired": paired, "vectorized": True, "method": "BCa"}
    # A degenerate bootstrap distribution gives NaN bounds, which are handled below.
    with np.errstate(invalid="ignore", divide="ignore"), warnings.catch_warnings():
        warnings.simplefilter("ignore", DegenerateDataWarning)
        wide = bootstrap(
            (x, y),
            _median_shift,
            n_resamples=RESAMPLES,
            confidence_level=CONFIDENCE,
            random_state=np.random.default_rng(_BOOTSTRAP_SEED),
            **common,
        )
        # The same bootstrap distribution, read at another level (no new resamples).
        narrow = bootstrap(
            (x, y),
            _median_shift,
            n_resamples=0,
            bootstrap_result=wide,
            confidence_level=EQUIVALENCE_CONFIDENCE,
            random_state=np.random.default_rng(_BOOTSTRAP_SEED),
            **common,
        )
    ci95 = (float(wide.confidence_interval.low), float(wide.confidence_interval.high))
    ci90 = (float(narrow.confidence_interval.low), float(narrow.confidence_interval.high))
    if any(math.isnan(v) for v in (*ci95, *ci90)):
        return nan, nan, "degenerate bootstrap distribution; no interval"
    return ci95, ci90, ""


def verdict(
    *,
    p_holm: float,
    ci95: tuple[float, float],
    ci90: tuple[float, float],
    margin: float,
    alpha: float = 0.05,
) -> tuple[str, str]:
    """``(verdict, note)`` of ``a`` against ``b``; see the module docstring for the rules.

    Args:
        p_holm: Holm-corrected p of the two-sided Mann-Whitney test (NaN: no test).
        ci95: 95 % interval of ``median(a) - median(b)``.
        ci90: 90 % interval of the same.
        margin: The equivalence margin ``m`` (> 0).
        alpha: Significance level of ``p_holm``.
    """
    low90, high90 = ci90
    equivalent = -margin < low90 and high90 < margin  # NaN compares False
    significant = p_holm < alpha
    low95, high95 = ci95
    if equivalent:
        note = "a difference was detected, but it lies within the margin" if significant else ""
        return "equivalent", note
    if significant and high95 < 0:
        return "better", ""
    if significant and low95 > 0:
        return "worse", ""
    if significant:
        return "inconclusive", "the test and the interval disagree"
    return "inconclusive", ""


def _power_draws(values: np.ndarray, n: int, rng: np.random.Generator) -> np.ndarray:
    """``(SIMULATIONS, n)`` draws with replacement from ``values``."""
    return values[rng.integers(len(values), size=(SIMULATIONS, n))]


def _power(x: np.ndarray, y: np.ndarray, level: float) -> float:
    """Fraction of the simulated comparisons (rows) that the two-sided test rejects."""
    with np.errstate(invalid="ignore", divide="ignore"):
        p = mannwhitneyu(x, y, axis=1, alternative="two-sided").pvalue
    return float(np.mean(np.nan_to_num(p, nan=1.0) < level))


def detectable_difference(
    groups: Mapping[str, Sequence[float]], *, n_tests: int, alpha: float = 0.05
) -> float:
    """The smallest median shift this design detects with 80 % power (module docstring).

    Args:
        groups: Final values of one metric for each method.
        n_tests: Comparisons of the metric that Holm corrects over (the pairs).

    Returns:
        The shift, in the metric's unit; NaN when fewer than two methods have 2+ values, or
        when all values are tied.
    """
    samples = [np.asarray(v, dtype=float) for v in groups.values()]
    samples = [v[~np.isnan(v)] for v in samples]
    samples = [v for v in samples if len(v) >= 2]
    if len(samples) < 2:
        return math.nan
    residuals = np.concatenate([v - np.median(v) for v in samples])
    spread = float(np.ptp(residuals))
    if spread == 0:
        return math.nan
    n = int(np.median([len(v) for v in samples]))
    rng = np.random.default_rng(_POWER_SEED)
    x, y = _power_draws(residuals, n, rng), _power_draws(residuals, n, rng)
    level = alpha / max(1, n_tests)
    low, high = 0.0, spread
    while _power(x, y + high, level) < POWER:
        high *= 2
        if high > 1e3 * spread:  # even a huge shift is missed: the design is too small
            return math.inf
    for _ in range(30):
        mid = (low + high) / 2
        low, high = (low, mid) if _power(x, y + mid, level) >= POWER else (mid, high)
    return float(high)


def power_at(
    a: Sequence[float], b: Sequence[float], n: int, *, n_tests: int, alpha: float = 0.05
) -> float:
    """Power of a design of ``n`` repetitions per method to tell ``a`` from ``b``, each drawn
    from its own observed values."""
    rng = np.random.default_rng(_POWER_SEED)
    x = _power_draws(np.asarray(a, dtype=float), n, rng)
    y = _power_draws(np.asarray(b, dtype=float), n, rng)
    return _power(x, y, alpha / max(1, n_tests))


def repetitions_needed(
    a: Sequence[float], b: Sequence[float], *, n_tests: int, alpha: float = 0.05
) -> int | None:
    """The fewest repetitions per method that detect the observed difference of ``a`` and
    ``b`` with 80 % power, or None when even :data:`MAX_REPETITIONS` do not (or when a group
    has fewer than 2 values)."""
    x, y = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    x, y = x[~np.isnan(x)], y[~np.isnan(y)]
    if min(len(x), len(y)) < 2:
        return None

    def enough(n: int) -> bool:
        return power_at(x, y, n, n_tests=n_tests, alpha=alpha) >= POWER

    if not enough(MAX_REPETITIONS):
        return None
    low, high = 2, 4
    while not enough(high):
        low, high = high, min(2 * high, MAX_REPETITIONS)
    if enough(low):
        return low
    while high - low > 1:  # enough(high) and not enough(low)
        mid = (low + high) // 2
        low, high = (low, mid) if enough(mid) else (mid, high)
    return high
