"""Resume: reuse what is recorded, redo only what was not committed."""

from __future__ import annotations

import json

import pytest
from loop_helpers import ScriptedTeacher

from currigen.curriculum import NullProgress, resume_run, run_curriculum


class _Crash(BaseException):
    """Stands in for SIGKILL: not an Exception, so the loop records nothing on the way out."""


class _CrashAt(NullProgress):
    def __init__(self, stage):
        self.stage = stage

    def stage_started(self, stage, case_names, budget):
        if stage == self.stage:
            raise _Crash


def _snapshot(root):
    return {p.relative_to(root).as_posix(): p.read_bytes() for p in root.rglob("*") if p.is_file()}


def test_resuming_a_complete_run_changes_nothing(tmp_path, plugin, small_config):
    run_curriculum(small_config, tmp_path, plugin=plugin, teacher=ScriptedTeacher("123"))
    before = _snapshot(tmp_path)
    summary = resume_run(tmp_path, plugin=plugin, teacher=ScriptedTeacher("999"))
    assert summary.status == "complete"
    assert _snapshot(tmp_path) == before


def test_a_crash_mid_stage_resumes_with_the_recorded_case_and_ends_identical(
    tmp_path, plugin, small_config
):
    straight = run_curriculum(small_config, tmp_path / "a", plugin=plugin,
                              teacher=ScriptedTeacher("123"))  # fmt: skip
    with pytest.raises(_Crash):
        run_curriculum(small_config, tmp_path / "b", plugin=plugin,
                       teacher=ScriptedTeacher("123"), progress=_CrashAt(2))  # fmt: skip
    assert json.loads((tmp_path / "b/summary.json").read_text())["status"] == "running"
    teacher = ScriptedTeacher("193")  # its stage-2 answer "9" must not be used
    resumed = resume_run(tmp_path / "b", plugin=plugin, teacher=teacher)
    assert [s.case for s in resumed.stages] == ["1", "2", "3"]
    assert [getattr(x, "stage", None) for x in teacher.seen] == [2]  # asked once, after stage 2
    assert [s.metrics for s in resumed.stages] == [s.metrics for s in straight.stages]
    assert (tmp_path / "a/best.json").read_bytes() == (tmp_path / "b/best.json").read_bytes()


def test_resume_drops_the_messages_of_an_unanswered_exchange(tmp_path, plugin, small_config):
    class _CrashAsking(NullProgress):
        def teacher_asked(self, stage):
            if stage == 2:
                raise _Crash

    with pytest.raises(_Crash):
        run_curriculum(small_config, tmp_path, plugin=plugin, teacher=ScriptedTeacher("123"),
                       progress=_CrashAsking())  # fmt: skip
    # Simulate a teacher that logged its feedback message before the crash.
    with open(tmp_path / "transcript.jsonl", "a") as handle:
        handle.write(json.dumps({"seq": 2, "stage": 1, "role": "user", "kind": "feedback",
                                 "text": "lost", "images": [], "usage": None, "attempt": 1,
                                 "time": 0.0}) + "\n")  # fmt: skip
    resume_run(tmp_path, plugin=plugin, teacher=ScriptedTeacher("123"))
    texts = [json.loads(x)["text"] for x in (tmp_path / "transcript.jsonl").read_text().split("\n")
             if x]  # fmt: skip
    assert "lost" not in texts
    assert len(texts) == 6
