"""Run a SymPy computation under a wall-clock limit, on any thread.

SymPy is pure Python, so it can be interrupted between bytecodes. On the main thread a
``SIGALRM`` timer does it (and also cuts a blocking call short); on any other thread (a report
built in a worker, say) a timer thread raises the interrupt in the computing thread with
CPython's ``PyThreadState_SetAsyncExc``. Either way the interrupt is a ``BaseException``, so
SymPy's own ``except Exception`` blocks cannot swallow it, and the caller gets
:class:`TimeLimitExceeded`.
"""

from __future__ import annotations

import contextlib
import ctypes
import signal
import sys
import threading
import time
from collections.abc import Callable
from typing import TypeVar

T = TypeVar("T")


class TimeLimitExceeded(Exception):
    """The computation did not finish within its time limit."""


class _Expired(BaseException):
    """Raised inside the computation when its time is up."""


def call_with_time_limit(seconds: float, func: Callable[[], T]) -> T:
    """Returns ``func()``, or raises :class:`TimeLimitExceeded` after ``seconds``.

    A pending alarm of the caller (pytest-timeout, an outer limit) is re-armed afterwards.
    """
    if seconds <= 0:
        raise TimeLimitExceeded("no time left")
    on_main = threading.current_thread() is threading.main_thread()
    runner = _with_alarm if on_main and hasattr(signal, "setitimer") else _with_thread_timer
    try:
        with _dropped_interrupts_unreported():
            return runner(seconds, func)
    except _Expired:
        raise TimeLimitExceeded(f"not finished after {seconds:g} s") from None


@contextlib.contextmanager
def _dropped_interrupts_unreported():
    """Keeps CPython from reporting an interrupt it dropped inside a finalizer.

    Such a drop is expected (the alarm comes again, see :func:`_with_alarm`), so it is no
    "exception ignored" for ``sys.unraisablehook`` (which pytest turns into a warning); any
    other unraisable exception still reaches the hook that was in place.
    """
    previous = sys.unraisablehook

    def hook(unraisable) -> None:
        if unraisable.exc_type is not _Expired:
            previous(unraisable)

    sys.unraisablehook = hook
    try:
        yield
    finally:
        sys.unraisablehook = previous


#: After the first interrupt, how soon the alarm comes again (see :func:`_with_alarm`).
_AGAIN_S = 0.05


def _with_alarm(seconds: float, func: Callable[[], T]) -> T:
    armed = [True]

    def on_alarm(signum, frame):
        if armed[0]:
            # An exception raised while CPython runs a __del__, weakref or gc callback is
            # printed and dropped, and the computation would then run on past its limit. So
            # the alarm comes again until the interrupt gets through.
            signal.setitimer(signal.ITIMER_REAL, _AGAIN_S)
            raise _Expired

    previous = signal.signal(signal.SIGALRM, on_alarm)
    outer, _ = signal.setitimer(signal.ITIMER_REAL, seconds)
    started = time.monotonic()
    try:
        return func()
    finally:
        # A repeated alarm may still land here, before the handler is disarmed: it can only
        # raise _Expired, so catch that until disarming has happened, then clean up.
        while True:
            try:
                armed[0] = False
                break
            except _Expired:
                continue
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)
        if outer > 0:
            left = outer - (time.monotonic() - started)
            signal.setitimer(signal.ITIMER_REAL, max(left, 0.001))


def _with_thread_timer(seconds: float, func: Callable[[], T]) -> T:
    target = threading.get_ident()
    lock = threading.Lock()
    finished = False

    def expire() -> None:
        with lock:  # never interrupt a computation that has already returned
            if not finished:
                ctypes.pythonapi.PyThreadState_SetAsyncExc(
                    ctypes.c_ulong(target), ctypes.py_object(_Expired)
                )

    timer = threading.Timer(seconds, expire)
    timer.daemon = True
    timer.start()
    try:
        return func()
    finally:
        with lock:
            finished = True
        timer.cancel()
