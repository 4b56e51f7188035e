"""Around the formulas: the time limit (navigation's input glossary is tested in
tests/domains/navigation/test_inputs.py)."""

from __future__ import annotations

import signal
import sys
import threading
import time

import pytest

from currigen.gp._timelimit import TimeLimitExceeded, call_with_time_limit


def test_the_time_limit_stops_a_long_computation_on_the_main_thread():
    started = time.monotonic()
    with pytest.raises(TimeLimitExceeded):
        call_with_time_limit(0.2, lambda: time.sleep(5))
    assert time.monotonic() - started < 2


@pytest.mark.filterwarnings("ignore::pytest.PytestUnraisableExceptionWarning")
def test_the_time_limit_holds_when_its_first_interrupt_lands_in_a_finalizer():
    # CPython prints and drops an exception raised inside __del__ (or a weakref or gc
    # callback). An alarm that fires there must not be the last word: the computation that
    # goes on afterwards is still stopped.
    class SlowToDie:
        def __del__(self):
            until = time.monotonic() + 0.3
            while time.monotonic() < until:
                pass

    def work() -> str:
        SlowToDie()  # dropped at once: its __del__ runs through the limit
        until = time.monotonic() + 3.0
        while time.monotonic() < until:
            sum(range(100))
        return "ran to the end"

    reported = []
    outer_hook = sys.unraisablehook
    sys.unraisablehook = reported.append
    try:
        started = time.monotonic()
        with pytest.raises(TimeLimitExceeded):
            call_with_time_limit(0.1, work)
        assert time.monotonic() - started < 2
        # Nothing is left armed: a later pause is not interrupted.
        time.sleep(0.2)
        # The dropped interrupt was expected, so it is not reported as an ignored exception;
        # and the hook in place before is back.
        assert sys.unraisablehook == reported.append
    finally:
        sys.unraisablehook = outer_hook
    assert [r.exc_type for r in reported] == []


def test_the_time_limit_stops_a_long_computation_on_another_thread():
    def busy() -> None:
        while True:
            sum(range(100))

    outcome: list[str] = []

    def worker() -> None:
        try:
            call_with_time_limit(0.2, busy)
        except TimeLimitExceeded:
            outcome.append("stopped")

    thread = threading.Thread(target=worker, daemon=True)
    thread.start()
    thread.join(timeout=10)
    assert outcome == ["stopped"]


def test_the_time_limit_returns_the_value_and_keeps_an_outer_alarm():
    previous = signal.signal(signal.SIGALRM, lambda *a: None)
    signal.setitimer(signal.ITIMER_REAL, 100.0)
    try:
        assert call_with_time_limit(5, lambda: 42) == 42
        left, _ = signal.getitimer(signal.ITIMER_REAL)
        assert 90 < left <= 100
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)
