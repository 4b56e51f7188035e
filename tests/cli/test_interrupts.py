"""Ctrl-C in every phase: a real SIGINT sent to a ``currigen`` process at a named point ends it
with exit code 130 and a word on what was kept, within a bounded time.

Each test starts the command in a child process through a small driver that prints a marker
when the phase begins (and, where the phase is short, holds it open); the test waits for the
marker, sends SIGINT to that process only (not to its group, as a terminal would: the command
must pass it on itself) and waits at most ``LIMIT_S`` for it to end.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

pytestmark = pytest.mark.slow

LIMIT_S = 60.0  # start-up, the interrupt and the way out; a hang is far longer
ROOT = Path(__file__).parents[2]


def _driver(patch: str, argv: list[str]) -> str:
    """A child that applies ``patch`` (code that prints the marker) and runs ``currigen``."""
    return textwrap.dedent(
        f"""
        import sys, time
        {textwrap.indent(textwrap.dedent(patch), "        ").strip()}
        from currigen.cli.main import main
        sys.argv = ["currigen", *{argv!r}]
        main()
        """
    )


def _interrupt_at(marker: str, code: str, cwd: Path, timeout: float = LIMIT_S):
    """Run ``code``, SIGINT it once ``marker`` is on stderr; (exit code, stderr, seconds)."""
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(sys.path), "PYTHONUNBUFFERED": "1"}
    env.pop("CURRIGEN_DEBUG", None)
    child = subprocess.Popen(
        [sys.executable, "-c", code],
        cwd=cwd,
        env=env,
        text=True,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
    )
    seen, started = [], time.monotonic()
    try:
        for line in child.stderr:
            seen.append(line)
            if marker in line:
                break
            assert time.monotonic() - started < timeout, "".join(seen)[-2000:]
        else:
            pytest.fail(f"the child ended before {marker!r}: {''.join(seen)[-2000:]}")
        sent = time.monotonic()
        child.send_signal(signal.SIGINT)
        out, rest = child.communicate(timeout=timeout)
        return child.returncode, "".join(seen) + rest + out, time.monotonic() - sent
    finally:
        if child.poll() is None:
            child.kill()


def test_ctrl_c_right_after_the_last_stage_stops_with_130_and_says_the_run_is_complete(tmp_path):
    patch = """
        from currigen.cli import _progress
        def held(self, summary):
            print("MARK last stage done", file=sys.stderr, flush=True)
            time.sleep(30)
        _progress.RunProgress.run_finished = held
    """
    args = ["run", "--teacher", "expert", "--stages", "1", "--evals", "3", "--out", "r"]
    code, err, took = _interrupt_at("MARK", _driver(patch, args), tmp_path)
    assert code == 130, err[-2000:]
    assert "the run in r is complete" in err and "currigen report r" in err
    assert "Traceback" not in err and "Exception ignored" not in err
    assert not (tmp_path / "r" / "report.html").exists()
    assert took < LIMIT_S


def test_ctrl_c_while_the_report_is_written_stops_with_130(tmp_path):
    patch = """
        import currigen.report
        def slow(path, **kw):
            print("MARK writing", file=sys.stderr, flush=True)
            time.sleep(30)
        currigen.report.write_report = slow
    """
    args = ["run", "--teacher", "expert", "--stages", "1", "--evals", "3", "--out", "r"]
    code, err, _ = _interrupt_at("MARK", _driver(patch, args), tmp_path)
    assert code == 130, err[-2000:]
    assert "currigen report r" in err and "Traceback" not in err


def test_ctrl_c_during_a_short_runs_stage_stops_it_and_says_how_to_resume(tmp_path):
    args = ["run", "--teacher", "expert", "--stages", "2", "--evals", "1000000", "--out", "r"]
    code, err, took = _interrupt_at("stage 1 of 2 ·", _driver("", args), tmp_path)
    assert code == 130, err[-2000:]
    assert "currigen resume r" in err and "Traceback" not in err
    assert took < LIMIT_S


def test_an_interrupt_a_finaliser_swallowed_still_ends_the_command_with_130(tmp_path):
    # What Python does with a KeyboardInterrupt raised inside a finaliser: it prints
    # "Exception ignored in ..." and goes on. The command must not then report success.
    code = textwrap.dedent(
        """
        import gc, os, signal, sys, time
        import click
        from currigen.cli._errors import run_main

        class Finalised:
            def __del__(self):
                os.kill(os.getpid(), signal.SIGINT)
                time.sleep(0.5)  # the handler runs here, inside the finaliser

        @click.command()
        def work():
            Finalised()
            gc.collect()
            print("WORK DONE", file=sys.stderr, flush=True)

        sys.argv = ["currigen"]
        run_main(work)
        """
    )
    done = subprocess.run(
        [sys.executable, "-c", code],
        capture_output=True,
        text=True,
        timeout=LIMIT_S,
        env={**os.environ, "PYTHONPATH": os.pathsep.join(sys.path)},
    )
    assert "WORK DONE" in done.stderr  # the interrupt was swallowed, as in the issue
    assert done.returncode == 130, done.stderr
    assert "interrupted" in done.stderr


def test_ctrl_c_in_a_campaign_stops_its_workers_and_says_rerunning_resumes(tmp_path):
    campaign = tmp_path / "c.toml"
    campaign.write_text(
        '[campaign]\nname = "ctrl-c"\nseed = 1\nrepetitions = 2\nstages = 2\n'
        "evaluations = 1000000\n"
        '[[methods]]\nname = "expert"\nteacher = "expert"\n'
    )
    patch = """
        from currigen.experiments import _runner
        original = _runner._Scheduler.submit
        def submit(self, job):
            original(self, job)
            print("MARK submitted", job.key, file=sys.stderr, flush=True)
        _runner._Scheduler.submit = submit
    """
    args = ["campaign", str(campaign), "--out", "out", "--workers", "2", "--no-analysis"]
    code, err, took = _interrupt_at("MARK submitted expert/rep_02", _driver(patch, args), tmp_path)
    assert code == 130, err[-2000:]
    assert "Rerun the same command to resume" in err and "Traceback" not in err
    assert took < LIMIT_S
