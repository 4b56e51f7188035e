"""A background thread that calls ``beat()`` every second, so that piped progress can print a
line during a long silent step (a stage compiling its kernels, a slow teacher).

The thread only calls; the caller decides, with its own clock, whether a line is due, so tests
drive ``beat()`` with a fake clock and need no thread at all.
"""

from __future__ import annotations

import threading
from collections.abc import Callable


class Heartbeat:
    """Calls ``beat`` every ``interval_s`` seconds until :meth:`stop` (a daemon thread: it
    never keeps the process alive, and a Ctrl-C in the main thread is not delayed by it)."""

    def __init__(self, beat: Callable[[], None], interval_s: float = 1.0) -> None:
        self._beat, self._interval = beat, interval_s
        self._stopped = threading.Event()
        self._thread = threading.Thread(target=self._loop, name="currigen-heartbeat", daemon=True)

    def start(self) -> Heartbeat:
        self._thread.start()
        return self

    def stop(self) -> None:
        self._stopped.set()

    def _loop(self) -> None:
        while not self._stopped.wait(self._interval):
            try:
                self._beat()
            except Exception:  # a progress line must never stop or break the run
                return


class Ticker:
    """Prints ``line(elapsed_s)`` whenever ``every_s`` seconds passed without a line: the
    plain-text progress of a long step whose output goes to a pipe or a log.

    Call :meth:`beat` (from a :class:`Heartbeat`, or from a progress callback); :meth:`said`
    when something else printed a line.
    """

    def __init__(self, line, *, every_s: float = 30.0, now=None) -> None:
        import time

        self._line, self.every_s = line, every_s
        self.now = now or time.monotonic
        self.started_at = self._last = self.now()

    def said(self) -> None:
        self._last = self.now()

    def beat(self) -> None:
        if self.now() - self._last >= self.every_s:
            self._last = self.now()
            self._line(self.now() - self.started_at)
