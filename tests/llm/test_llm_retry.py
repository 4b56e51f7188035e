"""Backoff and Retry-After parsing."""

from __future__ import annotations

import email.utils

import numpy as np
import pytest

from currigen.llm import LLMUnavailable, RetryPolicy, backoff_delay, retry_after
from currigen.llm._retry import TransientFailure, call_with_retries


def test_retry_after_reads_seconds_milliseconds_and_http_dates() -> None:
    assert retry_after({"Retry-After": "3"}) == 3.0
    assert retry_after({"retry-after": "3", "retry-after-ms": "250"}) == 0.25
    date = email.utils.formatdate(1_000_010.0, usegmt=True)
    assert retry_after({"Retry-After": date}, now=1_000_000.0) == pytest.approx(10.0)
    assert retry_after({"Retry-After": "soon"}) is None
    assert retry_after({}) is None


def test_backoff_doubles_with_jitter_and_is_capped() -> None:
    policy = RetryPolicy(max_attempts=10, base_s=1.0, max_s=8.0)
    rng = np.random.default_rng(0)
    for retry, ceiling in [(1, 1.0), (2, 2.0), (3, 4.0), (4, 8.0), (9, 8.0)]:
        delay = backoff_delay(retry, policy, rng)
        assert ceiling / 2 <= delay <= ceiling


def test_backoff_is_reproducible_from_the_seed() -> None:
    policy = RetryPolicy(max_attempts=5, base_s=1.0, max_s=30.0)
    a = [backoff_delay(k, policy, np.random.default_rng(7)) for k in range(1, 5)]
    b = [backoff_delay(k, policy, np.random.default_rng(7)) for k in range(1, 5)]
    assert a == b


def test_server_requested_wait_is_honoured_up_to_the_cap() -> None:
    policy = RetryPolicy(max_attempts=3, base_s=1.0, max_s=10.0)
    rng = np.random.default_rng(0)
    assert backoff_delay(1, policy, rng, server_wait_s=4.0) == 4.0
    assert backoff_delay(1, policy, rng, server_wait_s=99.0) == 10.0


def test_retry_loop_gives_up_after_max_attempts_with_the_last_status() -> None:
    calls: list[int] = []

    def always_busy() -> None:
        calls.append(1)
        raise TransientFailure("HTTP 503: busy", status=503)

    slept: list[float] = []
    with pytest.raises(LLMUnavailable, match="HTTP 503") as info:
        call_with_retries(
            always_busy,
            policy=RetryPolicy(3, 0.01, 0.01),
            rng=np.random.default_rng(0),
            sleep=slept.append,
        )
    assert len(calls) == 3 and len(slept) == 2
    assert info.value.attempts == 3 and info.value.last_status == 503


def test_other_exceptions_are_not_retried() -> None:
    calls: list[int] = []

    def broken() -> None:
        calls.append(1)
        raise KeyError("bug")

    with pytest.raises(KeyError):
        call_with_retries(broken, policy=RetryPolicy(5, 0, 0), rng=np.random.default_rng(0))
    assert calls == [1]
