"""Crash trials: runs and campaigns killed with SIGKILL at random instants, then resumed.

Each trial forks a child that runs a curriculum (or a campaign, with its analysis and report)
and kills it with ``SIGKILL``, either at a random time or at a random file write: before a
write reaches the disk (a temporary file or a JSONL line written but not yet synced), or just
after a file was replaced. The random write index covers start-up (``config.json``), every
stage, the state file of a campaign and its results, statistics, figures and report. The run
is then resumed in this process, and the trial checks three things against an uninterrupted
run: the outcome is the same (every file, with wall-clock fields left out), no file is cut off
(every JSON file parses, every PNG ends), and the transcript has no duplicated or missing turn.

Runs use the navigation domain with a stand-in optimizer (milliseconds per stage) and an LLM
teacher over the loopback fake server, or the offline procedural teacher; campaigns use the
synthetic test backend. A trial is bounded: a child that does not finish in 60 s is killed.
"""

from __future__ import annotations

import json
import multiprocessing
import os
import random
import re
import shutil
import signal
import time
from pathlib import Path

import pytest

from currigen.curriculum import RunConfig, resume_run, run_curriculum
from currigen.experiments import parse_campaign, run_campaign
from fake_llm import FakeLLMServer, Reply
from reliability import checked, count, pick
from teachers.llm_fakes import GRIDS, KEY_ENV, SECRET, answer, fast_plugin, provider

RUN_TRIALS = pick(3, 24)  # per teacher
CAMPAIGN_TRIALS = pick(2, 20)
VOLATILE = re.compile(r"time|wall|elapsed|updated|created|latency|duration|date", re.I)
_FORK = multiprocessing.get_context("fork")


# What a run directory holds, without its wall-clock fields ------------------------------------
def _strip(value):
    if isinstance(value, dict):
        return {k: _strip(v) for k, v in value.items() if not VOLATILE.search(str(k))}
    if isinstance(value, list):
        return [_strip(v) for v in value]
    return value


def snapshot(root: Path, *, skip: tuple[str, ...] = ()) -> dict[str, object]:
    """Every file under ``root`` by relative path: JSON parsed and stripped, other bytes."""
    out: dict[str, object] = {}
    for path in sorted(p for p in root.rglob("*") if p.is_file()):
        rel = path.relative_to(root).as_posix()
        if any(rel.endswith(s) for s in skip):
            continue
        # Paths inside files name the folder the run is in, which differs between trials.
        data = path.read_bytes().replace(str(root).encode(), b"<ROOT>")
        if path.suffix == ".json":
            out[rel] = _strip(json.loads(data))
        elif path.suffix == ".jsonl":
            out[rel] = [_strip(json.loads(line)) for line in data.decode().splitlines()]
        else:
            out[rel] = data
    return out


def truncated_files(root: Path, *, temporaries: bool = True) -> list[str]:
    """Files cut off, and (with ``temporaries``) temporary files left behind; right after a
    kill, temporaries are expected (the writer died before moving them into place)."""
    bad = []
    for path in root.rglob("*"):
        if not path.is_file():
            continue
        data = path.read_bytes()
        try:
            if path.name.endswith(".tmp"):
                pass
            elif path.suffix == ".json":
                json.loads(data)
            elif path.suffix == ".jsonl":
                [json.loads(line) for line in data.decode().splitlines()]
            elif path.suffix == ".png":
                assert data.startswith(b"\x89PNG") and data[-8:-4] == b"IEND"
            elif path.suffix == ".html":
                assert data.rstrip().endswith(b"</html>")
        except (ValueError, AssertionError):
            bad.append(str(path))
        if path.name.endswith(".tmp"):
            if not temporaries:
                continue
            bad.append(f"{path} (temporary file left)")
    return bad


def transcript_problems(run: Path) -> list[str]:
    path = run / "transcript.jsonl"
    if not path.exists():
        return []
    entries = [json.loads(line) for line in path.read_text().splitlines()]
    problems = []
    if [e["seq"] for e in entries] != list(range(len(entries))):
        problems.append("transcript sequence numbers have a gap or a repeat")
    turns = [(e["stage"], e["role"], e["kind"], e["attempt"], e["text"]) for e in entries]
    if len(set(turns)) != len(turns):
        problems.append("a transcript turn appears twice")
    return problems


# Killing a child at a chosen instant -----------------------------------------------------------
def _arm(kill_at: int, when: str) -> None:
    """In the child: SIGKILL itself at the ``kill_at``-th fsync (``"before"``: the temporary
    file or JSONL line is written but not synced or moved into place) or right after the
    next ``os.replace`` (``"after"``: that file is complete)."""
    real_fsync, real_replace = os.fsync, os.replace
    state = {"n": 0, "armed": False}

    def fsync(fd):
        state["n"] += 1
        if state["n"] == kill_at:
            if when == "before":
                os.kill(os.getpid(), signal.SIGKILL)
            state["armed"] = True
        return real_fsync(fd)

    def replace(src, dst):
        real_replace(src, dst)
        if state["armed"]:
            os.kill(os.getpid(), signal.SIGKILL)

    os.fsync, os.replace = fsync, replace


def _count_fsyncs(work) -> int:
    real = os.fsync
    calls = [0]

    def counting(fd):
        calls[0] += 1
        return real(fd)

    os.fsync = counting
    try:
        work()
    finally:
        os.fsync = real
    return calls[0]


def _child(work, kill_at: int, when: str) -> None:
    try:
        if kill_at:
            _arm(kill_at, when)
        work()
    finally:
        os._exit(0)


def kill_during(work, *, kill_at: int = 0, when: str = "before", after_s: float | None = None):
    """Run ``work`` in a forked child and SIGKILL it at a file write or after ``after_s``."""
    child = _FORK.Process(target=_child, args=(work, kill_at, when))
    child.start()
    child.join(after_s if after_s is not None else 60)
    if child.is_alive():
        os.kill(child.pid, signal.SIGKILL)
        child.join(10)
    return child.exitcode


def _instant(rng: random.Random, writes: int, duration: float) -> dict:
    """A random kill instant: a random write (before or after it), or a random time."""
    kind = rng.choice(["before", "after", "time"])
    if kind == "time":
        return {"after_s": rng.uniform(0.0, duration)}
    return {"kill_at": rng.randint(1, writes), "when": kind}


def _record_trial(suite: str, trial: int, instant: dict, problems: list[str], failures: list[str]):
    """Count one trial of ``suite``; a trial with problems is listed in ``failures``."""
    count(suite, trials=1, identical=int(not problems))
    if problems:
        failures.append(f"trial {trial} {instant}: {'; '.join(problems)}")


# Runs --------------------------------------------------------------------------------------------
@pytest.fixture
def server(monkeypatch):
    monkeypatch.setenv(KEY_ENV, SECRET)
    stage_answers = [Reply(answer(g)) for g in GRIDS]
    with FakeLLMServer(default=stage_answers[0]) as fake:
        yield fake


def _run_config(teacher: str, fake) -> RunConfig:
    settings = provider(fake, "openai") if teacher == "llm" else None
    return RunConfig(teacher=teacher, provider=settings, stages=4, evaluations=6, seed=11)


@pytest.mark.parametrize("teacher", ["llm", "procedural"])
def test_a_run_killed_at_any_instant_resumes_to_the_uninterrupted_result(tmp_path, server, teacher):
    config = _run_config(teacher, server)
    reference, again = tmp_path / "reference", tmp_path / "again"
    started = time.perf_counter()
    writes = _count_fsyncs(lambda: run_curriculum(config, reference, plugin=fast_plugin()))
    duration = time.perf_counter() - started
    run_curriculum(config, again, plugin=fast_plugin())
    assert snapshot(reference) == snapshot(again), "two uninterrupted runs must be identical"
    expected = snapshot(reference)
    rng = random.Random(f"runs-{teacher}")
    failures = []
    for trial in range(RUN_TRIALS):
        run = tmp_path / f"trial_{trial:02d}"
        instant = _instant(rng, writes, duration)
        with checked("crash.runs"):
            kill_during(
                lambda run=run: run_curriculum(config, run, plugin=fast_plugin()), **instant
            )
            if run.exists() and (run / "config.json").exists():
                problems = truncated_files(run, temporaries=False)  # what the kill left
                resume_run(run, plugin=fast_plugin())
            else:
                problems = []
                run_curriculum(config, run, plugin=fast_plugin())  # killed before it started
            problems += truncated_files(run) + transcript_problems(run)
            if snapshot(run) != expected:
                problems.append("the resumed run differs from the uninterrupted one")
            _record_trial("crash.runs", trial, instant, problems, failures)
        shutil.rmtree(run, ignore_errors=True)
    assert not failures, "\n".join(failures)


# Campaigns --------------------------------------------------------------------------------
#: The test-only backend of made-up runs (tests/synthetic_backend.py).
SYNTHETIC = "synthetic_backend"


def _campaign_work(out: Path):
    campaign = parse_campaign(
        {
            "campaign": {"name": "crash", "repetitions": 2, "seed": 7, "stages": 3,
                         "evaluations": 50},
            "methods": [{"name": "expert", "teacher": "expert"},
                        {"name": "random", "teacher": "random"}],
        }
    )  # fmt: skip

    def work():
        from currigen.report import write_report

        run_campaign(campaign, out, backend=SYNTHETIC, executor="serial", progress=False)
        write_report(out, analyse=False)

    return work


def _campaign_view(out: Path) -> dict:
    view = snapshot(out, skip=(".png", "report.html", ".parquet", ".pdf", ".svg"))
    state = view.get("campaign_state.json")
    assert isinstance(state, dict)
    return view


def test_a_campaign_killed_at_any_instant_resumes_to_the_uninterrupted_result(tmp_path):
    reference = tmp_path / "reference"
    started = time.perf_counter()
    writes = _count_fsyncs(_campaign_work(reference))
    duration = time.perf_counter() - started
    expected = _campaign_view(reference)
    rng = random.Random("campaigns")
    failures = []
    for trial in range(CAMPAIGN_TRIALS):
        out = tmp_path / f"trial_{trial:02d}"
        instant = _instant(rng, writes, duration)
        with checked("crash.campaigns"):
            kill_during(_campaign_work(out), **instant)
            problems = truncated_files(out, temporaries=False) if out.exists() else []
            _campaign_work(out)()  # the same command again resumes
            problems += truncated_files(out)
            for run in (out / "runs").glob("*/*"):
                problems += transcript_problems(run)
            if _campaign_view(out) != expected:
                problems.append("the resumed campaign differs from the uninterrupted one")
            _record_trial("crash.campaigns", trial, instant, problems, failures)
        shutil.rmtree(out, ignore_errors=True)
    assert not failures, "\n".join(failures)
