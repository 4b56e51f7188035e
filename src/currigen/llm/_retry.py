"""Retries with capped exponential backoff, jitter and ``Retry-After``.

The SDKs' own retries are switched off (``max_retries=0``) so that one policy, with an explicit
random generator and an injectable sleep, governs both providers and can be tested without
waiting.
"""

from __future__ import annotations

import email.utils
import logging
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import TypeVar

import numpy as np

from currigen.llm._errors import LLMUnavailable

__all__ = ["RetryPolicy", "TransientFailure", "backoff_delay", "call_with_retries", "retry_after"]

logger = logging.getLogger("currigen.llm")

T = TypeVar("T")


@dataclass(frozen=True)
class RetryPolicy:
    """When and how long to retry.

    Attributes:
        max_attempts: Total number of attempts, the first included (>= 1).
        base_s: Backoff before the first retry, in seconds; doubled on each further retry.
        max_s: Cap on any single wait, in seconds (``Retry-After`` included).
    """

    max_attempts: int
    base_s: float
    max_s: float

    def __post_init__(self) -> None:
        if self.max_attempts < 1:
            raise ValueError(f"max_attempts must be >= 1, got {self.max_attempts}")


class TransientFailure(Exception):
    """A failed attempt worth retrying; providers raise it from their single-attempt code.

    Attributes:
        reason: Short, key-free description (e.g. ``"HTTP 429: rate limited"``).
        status: HTTP status, or ``None`` if no response arrived.
        retry_after_s: Server-requested wait in seconds, if any.
    """

    def __init__(
        self, reason: str, *, status: int | None = None, retry_after_s: float | None = None
    ):
        super().__init__(reason)
        self.reason = reason
        self.status = status
        self.retry_after_s = retry_after_s


def retry_after(headers: Mapping[str, str] | None, *, now: float | None = None) -> float | None:
    """Parse the server's requested wait from response headers.

    ``retry-after-ms`` (milliseconds, sent by OpenAI) wins over ``Retry-After``, which may be
    seconds or an HTTP date.

    Returns:
        Seconds to wait (>= 0), or ``None`` if the headers do not say.
    """
    if not headers:
        return None
    lower = {k.lower(): v for k, v in headers.items()}
    ms = _float(lower.get("retry-after-ms"))
    if ms is not None:
        return max(ms / 1000.0, 0.0)
    raw = lower.get("retry-after")
    if raw is None:
        return None
    seconds = _float(raw)
    if seconds is not None:
        return max(seconds, 0.0)
    try:
        when = email.utils.parsedate_to_datetime(raw).timestamp()
    except (TypeError, ValueError, IndexError):
        return None
    return max(when - (time.time() if now is None else now), 0.0)


def _float(value: str | None) -> float | None:
    try:
        out = float(value) if value is not None else None
    except ValueError:
        return None
    return out if out is not None and np.isfinite(out) else None


def backoff_delay(
    retry: int, policy: RetryPolicy, rng: np.random.Generator, server_wait_s: float | None = None
) -> float:
    """Seconds to wait before retry number ``retry`` (1 = first retry).

    A server-requested wait is honoured exactly (up to ``policy.max_s``). Otherwise the delay is
    ``base * 2**(retry-1)``, capped, with "equal jitter": uniform in ``[d/2, d]``, so concurrent
    clients spread out but never retry instantly.
    """
    if server_wait_s is not None:
        return min(server_wait_s, policy.max_s)
    ceiling = min(policy.base_s * 2.0 ** (retry - 1), policy.max_s)
    return ceiling * (0.5 + 0.5 * float(rng.random()))


def call_with_retries(
    attempt: Callable[[], T],
    *,
    policy: RetryPolicy,
    rng: np.random.Generator,
    sleep: Callable[[float], object] = time.sleep,
    what: str = "LLM request",
) -> tuple[T, int]:
    """Call ``attempt`` until it succeeds, retrying on :class:`TransientFailure`.

    Any other exception propagates at once.

    Args:
        attempt: One try; raises ``TransientFailure`` for retryable failures.
        policy: Attempt count and backoff.
        rng: Source of jitter.
        sleep: Called with the delay in seconds between attempts (inject a fake in tests).
        what: Label for log lines and the final error.

    Returns:
        The attempt's result and the number of attempts made.

    Raises:
        LLMUnavailable: When every attempt failed transiently.
    """
    last: TransientFailure | None = None
    for n in range(1, policy.max_attempts + 1):
        try:
            return attempt(), n
        except TransientFailure as failure:
            last = failure
            if n == policy.max_attempts:
                break
            delay = backoff_delay(n, policy, rng, failure.retry_after_s)
            logger.warning(
                "%s failed (%s); retry %d/%d in %.2f s",
                what,
                failure.reason,
                n,
                policy.max_attempts - 1,
                delay,
            )
            sleep(delay)
    assert last is not None
    raise LLMUnavailable(
        f"{what} failed after {policy.max_attempts} attempt(s); last error: {last.reason}. "
        "Check that the endpoint is reachable and not overloaded, or raise max_retries / "
        "timeout_s.",
        attempts=policy.max_attempts,
        last_status=last.status,
        last_reason=last.reason,
    ) from None
