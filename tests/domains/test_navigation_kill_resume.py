"""A run killed with SIGKILL in the middle of a stage, then resumed, ends identical."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

ARGS = ["--stages", "3", "--evals", "300", "--seed", "7", "--quiet"]


def _currigen(*args: str) -> list[str]:
    return [sys.executable, "-c", "from currigen.cli.main import main; main()", *args]


def _committed(run: Path) -> int:
    try:
        return len(json.loads((run / "summary.json").read_text())["stages"])
    except (FileNotFoundError, json.JSONDecodeError):
        return 0


def _kill_during_stage_2(run: Path) -> None:
    proc = subprocess.Popen(_currigen("run", *ARGS, "--out", str(run)),
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)  # fmt: skip
    deadline = time.monotonic() + 240
    try:
        while time.monotonic() < deadline and proc.poll() is None:
            if (run / "stages/stage_02/case.json").exists() and _committed(run) == 1:
                time.sleep(0.2)  # well into the optimization of stage 2
                os.kill(proc.pid, signal.SIGKILL)
                break
            time.sleep(0.01)
    finally:
        proc.wait(timeout=60)
    assert proc.returncode == -signal.SIGKILL, "the run ended before it could be killed"


@pytest.mark.slow
def test_a_run_killed_mid_stage_and_resumed_ends_identical_to_a_straight_run(tmp_path):
    killed, straight = tmp_path / "killed", tmp_path / "straight"
    _kill_during_stage_2(killed)
    assert _committed(killed) == 1

    subprocess.run(_currigen("resume", str(killed), "--quiet"), check=True,
                   capture_output=True)  # fmt: skip
    subprocess.run(_currigen("run", *ARGS, "--out", str(straight)), check=True,
                   capture_output=True)  # fmt: skip

    a = json.loads((killed / "summary.json").read_text())
    b = json.loads((straight / "summary.json").read_text())
    assert a["status"] == b["status"] == "complete"
    assert [s["case"] for s in a["stages"]] == [s["case"] for s in b["stages"]]
    assert [s["metrics"] for s in a["stages"]] == [s["metrics"] for s in b["stages"]]
    assert [s["reasoning"] for s in a["stages"]] == [s["reasoning"] for s in b["stages"]]
    assert (killed / "best.json").read_bytes() == (straight / "best.json").read_bytes()
    for k in (1, 2, 3):
        stage = f"stages/stage_{k:02d}/archive.json"
        assert (killed / stage).read_bytes() == (straight / stage).read_bytes()
    assert not list(killed.rglob("*.tmp"))
