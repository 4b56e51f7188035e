"""Lines that tests want shown after a run, whatever ``-s`` says: ``tests/conftest.py``
prints them in a terminal-summary section (the JGEA oracle tests report their match counts
here)."""

from __future__ import annotations

_LINES: dict[str, str] = {}


def report(key: str, line: str) -> None:
    """Keeps ``line`` under ``key`` (a later report with the same key replaces it)."""
    _LINES[key] = line


def snapshot() -> dict[str, str]:
    """The lines kept so far, by key (an xdist worker sends them to the controller)."""
    return dict(_LINES)


def lines(others: list[dict[str, str]] = ()) -> list[str]:
    """The lines kept here and in ``others`` (the snapshots of xdist workers), by key."""
    merged = dict(_LINES)
    for other in others:
        merged.update(other)
    return [merged[k] for k in sorted(merged)]
