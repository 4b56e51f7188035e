"""Ctrl-C that is never lost: the interrupt is remembered, and raised again at safe points.

Python turns SIGINT into a ``KeyboardInterrupt`` wherever the main thread happens to be. When
that is a finaliser (a ``WeakKeyDictionary`` callback, a ``__del__`` run by the garbage
collector), Python prints "Exception ignored in ..." and carries on, and the run went on as if
nothing happened (issue 28). :func:`install` keeps the default behaviour and also records the
request; :func:`check`, called by the progress sinks at every event and by the commands
between their phases, raises it again if it was swallowed. :func:`requested` tells a command
at its end that it must not report success.
"""

from __future__ import annotations

import signal
import threading

_requested = threading.Event()


def _on_sigint(signum, frame) -> None:
    _requested.set()
    raise KeyboardInterrupt


def install() -> None:
    """Route SIGINT through :func:`_on_sigint` (main thread only; elsewhere a no-op)."""
    if threading.current_thread() is threading.main_thread():
        signal.signal(signal.SIGINT, _on_sigint)


def requested() -> bool:
    """Whether Ctrl-C was pressed in this process (and not yet :func:`clear`-ed)."""
    return _requested.is_set()


def check() -> None:
    """Raise ``KeyboardInterrupt`` if Ctrl-C was pressed: a safe point to stop at."""
    if _requested.is_set():
        raise KeyboardInterrupt


def clear() -> None:
    """Forget a request (tests; a command that handled it)."""
    _requested.clear()
