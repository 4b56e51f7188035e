"""``currigen selftest``: the quick reliability suites, summed up in one table.

It runs the project's own fuzz suites, fault suite and crash trials (``tests/fuzz``,
``tests/faults``, ``tests/crash`` of a source checkout) in their quick profile, in a child
``pytest`` process, all against the loopback fake LLM server. The suites plant a fresh fake
API key; afterwards every file they wrote and everything they printed is searched for it.
The fakes live with the tests, never in the package, so an installed copy without the tests
says where to get them instead of pretending.
"""

from __future__ import annotations

import json
import os
import secrets
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import click

SUITES = ("fuzz", "faults", "crash")
#: Counter names of ``tests/reliability.py`` that are failures.
FAILURES = ("tracebacks", "violations")


def _find_tests(given: Path | None) -> Path | None:
    candidates = [given] if given else [Path.cwd() / "tests", Path(__file__).parents[3] / "tests"]
    for folder in candidates:
        if folder and all((folder / s).is_dir() for s in SUITES):
            return folder
    return None


def _key_holders(root: Path, key: str) -> list[str]:
    needle = key.encode()
    found = []
    for path in root.rglob("*"):
        try:
            if path.is_file() and needle in path.read_bytes():
                found.append(str(path))
        except OSError:
            continue
    return found


def _rows(counts: dict[str, dict[str, int]]) -> list[tuple[str, ...]]:
    rows = []
    for suite, c in sorted(counts.items()):
        failures = sum(c.get(k, 0) for k in FAILURES)
        faults = "-"
        if "faulty_exchanges" in c:
            faults = f"{c['faulty_exchanges']} ({c.get('runs_lost', 0)} runs lost)"
        crash = f"{c.get('identical', 0)}/{c.get('trials', 0)}" if "trials" in c else "-"
        rows.append((suite, str(c.get("inputs", 0)), str(failures), faults, crash))
    return rows


def _run_saying_so(command: list[str], env: dict) -> subprocess.CompletedProcess:
    """Run the suites; a line every 30 s says they are still running (a log never goes
    silent for two minutes)."""
    from currigen._clock import clock
    from currigen.cli._heartbeat import Heartbeat, Ticker

    ticker = Ticker(lambda s: click.echo(f"  ... still running, {clock(s)} so far", err=True))
    beat = Heartbeat(ticker.beat).start()
    try:
        return subprocess.run(command, env=env, capture_output=True, text=True, check=False)
    finally:
        beat.stop()


@click.command("selftest")
@click.option(
    "--tests",
    "tests_dir",
    type=click.Path(file_okay=False, exists=True, path_type=Path),
    default=None,
    help="The tests/ folder of a currigen checkout (default: ./tests or the package's).",
)
def selftest(tests_dir: Path | None) -> None:
    """Run the quick fuzz, fault and crash suites and print what they found.

    Inputs tried and failures (tracebacks or broken invariants) per suite, faulty exchanges
    survived, crash trials that resumed to an identical result, and how many files or log
    lines hold the planted API key (must be 0). Needs a source checkout with its tests and
    the dev extra (pytest, hypothesis).
    """
    from rich.table import Table

    from currigen.cli._common import console
    from currigen.cli._errors import USAGE, CommandError

    folder = _find_tests(tests_dir)
    if folder is None:
        raise CommandError(
            "selftest runs the suites in tests/fuzz, tests/faults and tests/crash of a "
            "currigen checkout; run it from the checkout or pass --tests DIR "
            '(git clone the project and pip install -e ".[dev]")',
            USAGE,
        )
    key = f"sk-selftest-{secrets.token_hex(12)}"
    with tempfile.TemporaryDirectory(prefix="currigen-selftest-") as scratch:
        report = Path(scratch) / "counts.jsonl"
        env = {
            **os.environ,
            "CURRIGEN_FUZZ": "quick",
            "CURRIGEN_RELIABILITY_REPORT": str(report),
            "CURRIGEN_SELFTEST_SECRET": key,
        }
        command = [
            sys.executable,
            "-m",
            "pytest",
            *(str(folder / s) for s in SUITES),
            "-q",
            "-p",
            "no:cacheprovider",
            f"--basetemp={Path(scratch) / 'work'}",
        ]
        click.echo(f"running the quick suites in {folder} (about two minutes) ...", err=True)
        started = time.perf_counter()
        result = _run_saying_so(command, env)
        elapsed = time.perf_counter() - started
        counts: dict[str, dict[str, int]] = {}
        if report.exists():
            for line in report.read_text().splitlines():
                for suite, c in json.loads(line)["suites"].items():
                    merged = counts.setdefault(suite, {})
                    for name, value in c.items():
                        merged[name] = merged.get(name, 0) + value
        holders = _key_holders(Path(scratch) / "work", key)
        leaked_output = key in result.stdout or key in result.stderr
    table = Table(title=f"currigen selftest (quick profile, {elapsed:.0f} s)")
    table.add_column("suite", no_wrap=True)
    for column in ("inputs tried", "failures", "faults survived", "crash trials identical"):
        table.add_column(column, justify="right")
    for row in _rows(counts):
        table.add_row(*row)
    out = console()
    out.print(table)
    keys = len(holders) + int(leaked_output)
    out.print(f"keys found: {keys} (files and output searched for the planted fake key)")
    for path in holders[:5]:
        out.print(f"  key in {path}")
    if result.returncode != 0 or keys:
        tail = "\n".join(result.stdout.strip().splitlines()[-15:])
        raise CommandError(f"selftest failed (pytest exit code {result.returncode}):\n{tail}")
    out.print("all suites passed")
