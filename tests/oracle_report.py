"""Lines that tests want shown after a run, whatever ``-s`` says: ``tests/conftest.py``
prints them in a terminal-summary section (the JGEA oracle tests report their match counts
here)."""

from __future__ import annotations

_LINES: dict[str, str] = {}


def report(key: str, line: str) -> None:
    """Keeps ``line`` under ``key`` (a later report with the same key replaces it)."""
    _LINES[key] = line


def lines() -> list[str]:
    return [_LINES[k] for k in sorted(_LINES)]
