"""Shared by the reliability suites (tests/fuzz, tests/faults, tests/crash): size and counters.

Every suite runs in one of two sizes:

* ``quick`` (the default, part of every ``python -m pytest``): a few hundred inputs per parser,
  a few dozen faulty exchanges, a handful of crash trials;
* ``long`` (``CURRIGEN_FUZZ=long``): at least 10,000 inputs per fuzz suite, every fault script
  on both providers and all LLM teachers, at least 20 crash trials per suite.

Each input a suite tries is counted under the suite's name, with what went wrong, if anything:
``tracebacks`` (the code under test raised something other than its typed error) and
``violations`` (an invariant failed: an invalid input accepted, a wrong message, data lost).
When ``CURRIGEN_RELIABILITY_REPORT`` names a file, the pytest process appends its counters to it
as one JSON line when it exits; ``currigen selftest`` reads that file to print its table.
"""

from __future__ import annotations

import atexit
import json
import os
from collections import Counter, defaultdict
from collections.abc import Iterator
from contextlib import contextmanager

from hypothesis import HealthCheck, settings

MODE = os.environ.get("CURRIGEN_FUZZ", "quick").strip().lower() or "quick"
if MODE not in ("quick", "long"):
    raise RuntimeError(f"CURRIGEN_FUZZ must be 'quick' or 'long', not {MODE!r}")
LONG = MODE == "long"

#: Examples per fuzz suite in long mode (the issue asks for at least 10,000).
LONG_EXAMPLES = 10_000

REPORT_ENV = "CURRIGEN_RELIABILITY_REPORT"

_COUNTS: defaultdict[str, Counter] = defaultdict(Counter)


def fuzz_settings(quick: int, *, long: int = LONG_EXAMPLES) -> settings:
    """Hypothesis settings for a fuzz suite: ``quick`` examples, or ``long`` in long mode."""
    return settings(
        max_examples=long if LONG else quick,
        deadline=None,
        suppress_health_check=[
            HealthCheck.too_slow,
            HealthCheck.data_too_large,
            HealthCheck.filter_too_much,
            HealthCheck.large_base_example,
        ],
    )


def pick(quick: int, long: int) -> int:
    """A count (trials, scripts) for the current mode."""
    return long if LONG else quick


def count(suite: str, **increments: int) -> None:
    """Add to the counters of ``suite`` (e.g. ``count("faults", exchanges=3)``)."""
    _COUNTS[suite].update(increments)


@contextmanager
def checked(suite: str) -> Iterator[None]:
    """Count one input of ``suite``; an assertion failure is a violation, anything else a
    traceback. The exception is re-raised, so the test still fails."""
    _COUNTS[suite]["inputs"] += 1
    try:
        yield
    except AssertionError:
        _COUNTS[suite]["violations"] += 1
        raise
    except BaseException:
        _COUNTS[suite]["tracebacks"] += 1
        raise


def snapshot() -> dict[str, dict[str, int]]:
    """The counters so far, by suite."""
    return {suite: dict(counter) for suite, counter in _COUNTS.items()}


def merged(others: list[dict[str, dict[str, int]]] = ()) -> dict[str, dict[str, int]]:
    """The counters here plus those of ``others`` (the snapshots of xdist workers), by suite.

    Only the terminal summary uses the sum: each process still flushes its own counters to
    ``CURRIGEN_RELIABILITY_REPORT``, and ``currigen selftest`` adds up the lines."""
    total: defaultdict[str, Counter] = defaultdict(Counter)
    for counts in (snapshot(), *others):
        for suite, counter in counts.items():
            total[suite].update(counter)
    return {suite: dict(counter) for suite, counter in total.items()}


def _flush() -> None:
    path = os.environ.get(REPORT_ENV)
    if not path or not _COUNTS:
        return
    with open(path, "a", encoding="utf-8") as handle:
        handle.write(json.dumps({"mode": MODE, "suites": snapshot()}) + "\n")


atexit.register(_flush)
