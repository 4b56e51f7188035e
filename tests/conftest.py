"""Shared fixtures for every test folder: the fake LLM server (``fake_llm``).

pytest puts this folder (``tests/``) on ``sys.path`` because this conftest lives here, so
``tests/fake_llm`` imports as ``fake_llm`` from any test module.

The suite runs on two pytest-xdist workers (``addopts`` in pyproject.toml). Each test file is
one xdist group, so a file's module and session fixtures are built once, on one worker; files
that must not run at the same time share a named group (``SERIAL_GROUPS``). The counters the
workers gather (reliability suites, JGEA oracle matches) travel back to the controller, which
prints them in the terminal summary as a single run would.
"""

import os
import secrets
import shutil
import tempfile
from pathlib import Path

import pytest

from fake_llm import fake_llm  # noqa: F401  (fixture re-export)

_RAY_TOKEN = pytest.StashKey[Path]()
_FROM_WORKERS = pytest.StashKey[list]()

#: Test files that must not run at the same time as each other, by xdist group: the Ray tests
#: each start Ray processes sized for the whole machine (a local ``ray.init`` and a two-node
#: cluster), which starve or time out when they overlap.
SERIAL_GROUPS = {
    "ray": ("experiments/test_experiments_ray.py", "experiments/test_ray_cluster.py"),
}
_SERIAL = {path: group for group, paths in SERIAL_GROUPS.items() for path in paths}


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


def pytest_collection_modifyitems(config, items):
    """Under xdist (``--dist loadgroup``): one group per test file unless ``SERIAL_GROUPS``
    names another, and the groups marked slow first so the longest ones do not end the run
    alone on one worker."""
    here = Path(__file__).parent
    for item in items:
        if item.get_closest_marker("xdist_group") is None:
            path = item.path.relative_to(here).as_posix() if item.path.is_relative_to(here) else ""
            item.add_marker(pytest.mark.xdist_group(_SERIAL.get(path, path or item.nodeid)))
    if hasattr(config, "workerinput"):  # collected on an xdist worker
        slow_files = {item.path for item in items if item.get_closest_marker("slow")}
        items.sort(key=lambda item: item.path not in slow_files)  # stable: order kept within


def pytest_sessionfinish(session):
    """On an xdist worker: hand the counters to the controller (``pytest_testnodedown``)."""
    import oracle_report
    import reliability

    output = getattr(session.config, "workeroutput", None)
    if output is not None:
        counts = {"reliability": reliability.snapshot(), "oracle": oracle_report.snapshot()}
        output["currigen_counts"] = counts


@pytest.hookimpl(optionalhook=True)
def pytest_testnodedown(node, error):
    """On the xdist controller: keep what a finished worker counted."""
    counts = getattr(node, "workeroutput", {}).get("currigen_counts")
    if counts is not None:
        node.config.stash.setdefault(_FROM_WORKERS, []).append(counts)


def pytest_unconfigure(config):
    path = config.stash.get(_RAY_TOKEN, None)
    if path is not None:
        shutil.rmtree(path.parent, ignore_errors=True)


def pytest_terminal_summary(terminalreporter):
    """After a run that played reliability suites, one line of counters per suite; after the
    JGEA oracle tests, their match counts (``oracle_report``)."""
    import oracle_report
    import reliability

    workers = terminalreporter.config.stash.get(_FROM_WORKERS, [])
    oracle_lines = oracle_report.lines([w["oracle"] for w in workers])
    if oracle_lines:
        terminalreporter.section("JGEA oracle: the jgea kernel against the authors' simulator")
        for line in oracle_lines:
            terminalreporter.write_line(line)
    counts = reliability.merged([w["reliability"] for w in workers])
    if not counts:
        return
    terminalreporter.section(f"reliability counters ({reliability.MODE} profile)")
    for suite, counter in sorted(counts.items()):
        fields = ", ".join(f"{k}={v}" for k, v in sorted(counter.items()))
        terminalreporter.write_line(f"{suite}: {fields}")
