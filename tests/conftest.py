"""Shared fixtures for every test folder: the fake LLM server (``fake_llm``).

pytest puts this folder (``tests/``) on ``sys.path`` because this conftest lives here, so
``tests/fake_llm`` imports as ``fake_llm`` from any test module.
"""

import os
import secrets
import shutil
import tempfile
from pathlib import Path

import pytest

from fake_llm import fake_llm  # noqa: F401  (fixture re-export)

_RAY_TOKEN = pytest.StashKey[Path]()


def pytest_configure(config):
    """One Ray authentication token for the whole session, in a file of its own.

    Ray 2.61 turned token authentication on by default: every node and driver of a cluster
    must hold the same token. A bare local ``ray.init()`` would write one to ``~/.ray`` and
    the test cluster's ``ray start --head`` would refuse to start without one; one file named
    by ``RAY_AUTH_TOKEN_PATH``, inherited by every node and worker started from here, serves
    both and keeps the tests out of the home directory. Older Ray versions ignore it.
    """
    if os.environ.get("RAY_AUTH_TOKEN_PATH") or os.environ.get("RAY_AUTH_TOKEN"):
        return
    path = Path(tempfile.mkdtemp(prefix="crg-ray-token-")) / "auth_token"
    path.write_text(secrets.token_hex(32), encoding="utf-8")
    path.chmod(0o600)
    os.environ["RAY_AUTH_TOKEN_PATH"] = str(path)
    config.stash[_RAY_TOKEN] = path


def pytest_unconfigure(config):
    path = config.stash.get(_RAY_TOKEN, None)
    if path is not None:
        shutil.rmtree(path.parent, ignore_errors=True)


def pytest_terminal_summary(terminalreporter):
    """After a run that played reliability suites, one line of counters per suite; after the
    JGEA oracle tests, their match counts (``oracle_report``)."""
    import oracle_report
    import reliability

    oracle_lines = oracle_report.lines()
    if oracle_lines:
        terminalreporter.section("JGEA oracle: the jgea kernel against the authors' simulator")
        for line in oracle_lines:
            terminalreporter.write_line(line)
    counts = reliability.snapshot()
    if not counts:
        return
    terminalreporter.section(f"reliability counters ({reliability.MODE} profile)")
    for suite, counter in sorted(counts.items()):
        fields = ", ".join(f"{k}={v}" for k, v in sorted(counter.items()))
        terminalreporter.write_line(f"{suite}: {fields}")
