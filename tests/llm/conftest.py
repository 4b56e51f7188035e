"""Fixtures for the provider tests: the fake server, a fake key and a recording sleep."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

# Make tests/fake_llm importable even before a tests/conftest.py exists (pytest only puts a
# conftest's own folder on sys.path).
_TESTS = str(Path(__file__).resolve().parents[1])
if _TESTS not in sys.path:
    sys.path.insert(0, _TESTS)

from llm_helpers import KEY_ENV, SECRET, SleepRecorder  # noqa: E402

from fake_llm import fake_llm  # noqa: E402, F401  (fixture re-export)


@pytest.fixture
def secret_key(monkeypatch: pytest.MonkeyPatch) -> str:
    """Put a recognisable fake key in ``CURRIGEN_TEST_KEY`` and return it."""
    monkeypatch.setenv(KEY_ENV, SECRET)
    return SECRET


@pytest.fixture
def sleeps() -> SleepRecorder:
    """A fresh :class:`SleepRecorder` to inject as the retry sleep."""
    return SleepRecorder()
