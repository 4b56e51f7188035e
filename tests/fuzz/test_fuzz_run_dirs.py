"""Fuzz: run directories whose files were tampered with, cut off or written by another version.

A real run (navigation, a few evaluations) is interrupted after its first stage, then one of
its files is damaged: ``summary.json``, ``transcript.jsonl``, ``config.json``, a stage's
``case.json`` or ``archive.json`` (cut at any byte, a byte changed, a JSON value replaced, a
format version changed, a huge number or deep nesting put in, or the file removed).

Invariant: ``currigen resume`` either completes the run or stops with exit code 1 or 2 and a
short ``Error:`` message naming the damaged file (or the run directory); never a traceback,
never an internal error.

Two suites hold it. The first resumes with the real optimizer (so a stage is really run after
the damaged files are read back), which costs seconds per example: a few in CI, 100 in long
mode. The second is the same test with the stand-in optimizer of the crash trials, which keeps
an example to milliseconds, so long mode reads 10,000 damaged run directories.
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest
from click.testing import CliRunner
from hypothesis import given
from hypothesis import strategies as st
from strategies import huge_numbers, json_values

from currigen.cli.main import cli
from currigen.curriculum import RunConfig, run_curriculum
from reliability import checked, count, fuzz_settings
from teachers.llm_fakes import fast_plugin

QUICK = 6  # each example resumes a real (tiny) run; long mode tries 100
FILES = [
    "summary.json",
    "transcript.jsonl",
    "config.json",
    "stages/stage_01/case.json",
    "stages/stage_01/archive.json",
]


def _stop_after_stage_one(run: Path) -> None:
    """Leave a finished 2-stage run as a kill between its stages leaves it."""
    summary = json.loads((run / "summary.json").read_text())
    summary["stages"], summary["status"] = summary["stages"][:1], "running"
    (run / "summary.json").write_text(json.dumps(summary))
    shutil.rmtree(run / "stages" / "stage_02")


@pytest.fixture(scope="module")
def interrupted(tmp_path_factory):
    """A run stopped after stage 1 of 2 (as a kill between stages leaves it)."""
    root = tmp_path_factory.mktemp("rundirs")
    run = root / "base"
    from currigen.domains.navigation.arena import load_builtin

    one = load_builtin("expert")[0]  # one small test set keeps every resume quick
    (root / "test.txt").write_text(f"{one.name} {one.grid}\n")
    args = ["run", "--out", str(run), "--teacher", "expert", "--stages", "2", "--evals", "4"]
    args += ["--test-arenas", str(root / "test.txt")]
    result = CliRunner().invoke(cli, [*args, "--quiet", "--no-report"])
    assert result.exit_code == 0, result.output
    _stop_after_stage_one(run)
    return root


#: What the stand-in optimizer writes in place of the archive: its state and the metrics.
STAND_IN_FILES = [*FILES[:4], "stages/stage_01/state.json", "stages/stage_01/metrics.json",
                  "best.json"]  # fmt: skip


@st.composite
def damage(draw, files=FILES):
    name = draw(st.sampled_from(files))
    kind = draw(st.sampled_from(["cut", "byte", "value", "version", "huge", "deep", "remove"]))
    return name, kind, draw(st.integers(0, 2**32)), draw(json_values), draw(huge_numbers)


def _damaged(raw: bytes, kind: str, seed: int, value, huge: str) -> bytes | None:
    if kind == "remove":
        return None
    if kind == "cut":
        return raw[: seed % (len(raw) + 1)]
    if kind == "byte":
        at = seed % max(len(raw), 1)
        return raw[:at] + bytes([seed % 256]) + raw[at + 1 :]
    text = raw.decode()
    # A .jsonl file: damage its first line; a .json file: the whole document.
    lines = text.splitlines() if text.lstrip().startswith('{"seq"') else [text]
    first = json.loads(lines[0]) if lines and lines[0].strip() else {}
    if kind == "version" and isinstance(first, dict):
        for key in ("format", "backend", "currigen_version", "status"):
            if key in first:
                first[key] = "currigen-run/99" if key == "format" else "other"
                break
    elif kind == "value" and isinstance(first, dict) and first:
        key = sorted(first)[seed % len(first)]
        first[key] = value
    elif kind == "huge":
        text = json.dumps(first)
        return (text.replace("1", huge, 1) + "\n" + "\n".join(lines[1:])).encode()
    elif kind == "deep":
        return b'{"a":' * 5000 + b"1" + b"}" * 5000
    return ("\n".join([json.dumps(first), *lines[1:]]) + "\n").encode()


def _damage_a_copy(root: Path, case) -> Path:
    name, kind, seed, value, huge = case
    run = root / "run"
    shutil.rmtree(run, ignore_errors=True)
    shutil.copytree(root / "base", run)
    path = run / name
    new = _damaged(path.read_bytes(), kind, seed, value, huge)
    if new is None:
        path.unlink()
    else:
        path.write_bytes(new)
    return run


def _resume_completes_or_names_the_file(run: Path, suite: str, files=FILES) -> None:
    with checked(suite):
        result = CliRunner().invoke(cli, ["resume", str(run), "--quiet", "--no-report"])
        if result.exit_code == 0:
            assert json.loads((run / "summary.json").read_text())["status"] == "complete"
            count(suite, resumed=1)
            return
        if not isinstance(result.exception, SystemExit):
            raise result.exception  # an untranslated error: counted as a traceback
        assert result.exit_code in (1, 2), result.output
        assert "Traceback" not in result.output
        assert "internal error" not in result.output, result.output
        assert result.output.startswith("Error:"), result.output
        assert len(result.output.splitlines()) <= 12, result.output
        named = [str(run / n) for n in files] + [str(run)]
        assert any(n in result.output for n in named), f"no file named: {result.output}"
        count(suite, stopped=1)


@fuzz_settings(QUICK, long=100)
@given(damage())
def test_resume_of_a_damaged_run_directory_completes_or_names_the_file(interrupted, case):
    _resume_completes_or_names_the_file(_damage_a_copy(interrupted, case), "fuzz.run_dirs")


@pytest.fixture(scope="module")
def interrupted_stand_in(tmp_path_factory):
    """The same interrupted run, made and resumed with the stand-in optimizer (milliseconds)."""
    root = tmp_path_factory.mktemp("rundirs_stand_in")
    run = root / "base"
    config = RunConfig(teacher="expert", stages=2, evaluations=4, seed=1)
    run_curriculum(config, run, plugin=fast_plugin())
    _stop_after_stage_one(run)
    with pytest.MonkeyPatch.context() as patch:
        # `currigen resume` looks the domain up by name; hand it the stand-in optimizer.
        patch.setattr("currigen.curriculum._runner.resolve_plugin", lambda config: fast_plugin())
        yield root


@fuzz_settings(QUICK * 20)
@given(damage(STAND_IN_FILES))
def test_resume_with_a_stand_in_optimizer_completes_or_names_the_damaged_file(
    interrupted_stand_in, case
):
    run = _damage_a_copy(interrupted_stand_in, case)
    _resume_completes_or_names_the_file(run, "fuzz.run_dirs_stand_in", STAND_IN_FILES)
