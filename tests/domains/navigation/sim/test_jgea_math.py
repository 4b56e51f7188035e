"""Java's math in the jgea kernel: fdlibm ports bit for bit, and java.lang.Math's rules."""

from __future__ import annotations

import json
import math

import numba
import numpy as np
import pytest
from jgea_oracle_data import ORACLE

from currigen.domains.navigation.sim._jgea_math import (
    _bits,
    java_asin,
    java_atan2,
    java_clip,
    java_max,
    java_min,
    java_rem,
    java_same,
    java_signum,
    java_tanh,
)

_TABLE = json.loads((ORACLE / "java_strictmath.json").read_text(encoding="utf-8"))
_FUNCTIONS = {"atan2": java_atan2, "asin": java_asin, "tanh": java_tanh}


def _same_bits(a: float, b: float) -> bool:
    return (math.isnan(a) and math.isnan(b)) or np.float64(a).tobytes() == np.float64(b).tobytes()


@pytest.mark.parametrize("name", sorted(_FUNCTIONS))
def test_the_fdlibm_ports_give_javas_strictmath_bits(name):
    function = _FUNCTIONS[name]
    wrong = []
    for row in _TABLE[name]:
        *args, expected = (float.fromhex(v) for v in row)
        got = function(*args)
        if not _same_bits(got, expected):
            wrong.append((row, float.hex(got)))
    assert not wrong, f"{len(wrong)} of {len(_TABLE[name])} differ from Java, e.g. {wrong[:3]}"
    assert len(_TABLE[name]) == 420


def test_min_and_max_follow_java_on_nan_and_signed_zeros():
    assert math.isnan(java_min(1.0, math.nan)) and math.isnan(java_min(math.nan, 1.0))
    assert math.isnan(java_max(1.0, math.nan)) and math.isnan(java_max(math.nan, 1.0))
    assert math.copysign(1.0, java_min(0.0, -0.0)) == -1.0
    assert math.copysign(1.0, java_min(-0.0, 0.0)) == -1.0
    assert math.copysign(1.0, java_max(-0.0, 0.0)) == 1.0
    assert math.copysign(1.0, java_max(0.0, -0.0)) == 1.0
    assert java_min(2.0, 3.0) == 2.0 and java_max(2.0, 3.0) == 3.0


def test_signum_keeps_the_sign_of_zero_and_nan():
    assert math.copysign(1.0, java_signum(-0.0)) == -1.0
    assert math.copysign(1.0, java_signum(0.0)) == 1.0
    assert math.isnan(java_signum(math.nan))
    assert java_signum(-3.0) == -1.0 and java_signum(1e-300) == 1.0


def test_clip_passes_nan_through_as_jnb_does():
    assert math.isnan(java_clip(math.nan, -1.0, 1.0))
    assert java_clip(math.inf, -1.0, 1.0) == 1.0 and java_clip(-2.0, -1.0, 1.0) == -1.0


def test_the_remainder_takes_the_sign_of_the_dividend_like_javas_percent():
    assert java_rem(-7.5, 2.0) == -1.5
    assert java_rem(7.5, -2.0) == 1.5
    assert math.copysign(1.0, java_rem(-0.0, 2.0)) == -1.0


def test_the_remainder_is_cs_fmod_bit_for_bit_on_both_of_its_paths():
    rng = np.random.default_rng(5)
    b = 2.0 * math.pi
    values = np.concatenate(
        [
            rng.uniform(-3 * b, 3 * b, 2000),
            rng.normal(0, 300, 500),
            [b, -b, 2 * b, -2 * b, np.nextafter(b, 0), np.nextafter(-b, 0), 0.0, -0.0],
        ]
    )
    for a in values:
        assert _same_bits(java_rem(a, b), math.fmod(a, b)), a
        assert _same_bits(java_rem(a, 0.02), math.fmod(a, 0.02)), a


def test_record_equality_tells_signed_zeros_apart_and_equates_nans():
    assert java_same(math.nan, math.nan)
    assert not java_same(0.0, -0.0)
    assert java_same(0.5, 0.5) and not java_same(0.5, 0.25)


def test_the_bit_cast_is_the_raw_ieee_pattern():
    @numba.njit
    def bits(x):
        return _bits(x)

    for x in (0.0, -0.0, 1.0, -2.5, math.inf, 5e-324):
        assert bits(x) == np.array([x]).view(np.int64)[0]
