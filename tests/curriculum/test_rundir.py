"""The run directory follows docs/architecture.md ("Run directory")."""

from __future__ import annotations

import hashlib
import json

import pytest
from loop_helpers import ScriptedTeacher

from currigen import __version__
from currigen.curriculum import RunConfig, resume_run, run_curriculum
from currigen.curriculum._rundir import PROVENANCE_KEYS, RunDirectory
from currigen.curriculum._transcript import Transcript

STAGE_FILES = {"case.json", "archive.json", "best.json", "progression.json", "progression.png",
               "behaviour.png", "test.png", "metrics.json"}  # fmt: skip
TRANSCRIPT_KEYS = {"seq", "stage", "role", "kind", "text", "images", "image_sizes", "usage",
                   "attempt", "time"}  # fmt: skip
STAGE_KEYS = {"stage", "case_name", "case", "understood", "reasoning", "source", "metrics",
              "evaluations", "wall_time_s", "teacher_time_s", "usage", "images",
              "validation"}  # fmt: skip
METRIC_KEYS = {
    "f_train",
    "f_test",
    "archive_best_test",
    "quality_mean",
    "train",
    "test",
    "f_val",
    "f_val_test",
}  # s_v (issue 27)


def test_a_run_directory_holds_exactly_the_documented_files(tmp_path, plugin, small_config):
    run_curriculum(small_config, tmp_path, plugin=plugin, teacher=ScriptedTeacher("123"))
    top = {p.name for p in tmp_path.iterdir()}
    # No images/ folder: this teacher was sent no image (the folder comes with the first one).
    assert top == {"config.json", "transcript.jsonl", "stages", "summary.json",
                   "best.json"}  # fmt: skip
    for k in (1, 2, 3):
        assert {p.name for p in (tmp_path / f"stages/stage_{k:02d}").iterdir()} == STAGE_FILES
    assert not list(tmp_path.rglob("*.tmp"))


def test_summary_and_transcript_use_the_documented_keys(tmp_path, plugin, small_config):
    run_curriculum(small_config, tmp_path, plugin=plugin, teacher=ScriptedTeacher("123"))
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert set(summary) == {"format", "status", "error", "config", "stages", "totals",
                            "estimate"}  # fmt: skip
    assert summary["estimate"] is None  # an offline teacher: nothing to estimate
    assert summary["format"] == "currigen-run/2"
    recorded = json.loads((tmp_path / "config.json").read_text())
    assert list(recorded)[:3] == ["format", "currigen_version", "backend"]
    assert recorded["backend"] == "currigen" and recorded["currigen_version"] == __version__
    assert {k: v for k, v in recorded.items() if k not in PROVENANCE_KEYS} == summary["config"]
    assert set(summary["totals"]) == {"wall_time_s", "teacher_time_s", "evaluations",
                                      "input_tokens", "output_tokens", "cost_usd"}  # fmt: skip
    assert summary["totals"]["evaluations"] == 3 * small_config.evaluations
    teacher_times = [stage["teacher_time_s"] for stage in summary["stages"]]
    assert all(t > 0 for t in teacher_times)
    assert summary["totals"]["teacher_time_s"] == pytest.approx(sum(teacher_times))
    case_json = json.loads((tmp_path / "stages/stage_02/case.json").read_text())
    assert case_json["teacher_time_s"] == summary["stages"][1]["teacher_time_s"]
    for stage in summary["stages"]:
        assert set(stage) == STAGE_KEYS
        assert set(stage["metrics"]) == METRIC_KEYS
        assert set(stage["metrics"]["train"][0]) == {"name", "fitness", "quality", "solved",
                                                     "extras"}  # fmt: skip
        assert stage["validation"] is None and stage["images"]["validation"] is None  # no v
        for rel in stage["images"].values():
            assert rel is None or (tmp_path / rel).is_file()
    lines = (tmp_path / "transcript.jsonl").read_text().splitlines()
    entries = [json.loads(line) for line in lines]
    assert [e["seq"] for e in entries] == list(range(len(entries)))
    assert all(set(e) == TRANSCRIPT_KEYS for e in entries)
    assert [(e["role"], e["kind"], e["stage"]) for e in entries] == [
        ("user", "context", 0), ("assistant", "response", 0),
        ("user", "feedback", 1), ("assistant", "response", 1),
        ("user", "feedback", 2), ("assistant", "response", 2),
    ]  # fmt: skip


def test_transcript_images_are_stored_once_by_sha256(tmp_path):
    rd = RunDirectory(tmp_path)
    log = Transcript(rd)
    png = b"\x89PNG fake"
    log.append(stage=1, role="user", kind="feedback", text="a", images=[png, png])
    log.append(stage=1, role="user", kind="repair", text="b", images=[png])
    digest = hashlib.sha256(png).hexdigest()
    assert [p.name for p in (tmp_path / "images").iterdir()] == [f"{digest}.png"]
    assert log.entries()[0].images == (f"images/{digest}.png", f"images/{digest}.png")


def test_a_torn_last_transcript_line_is_ignored(tmp_path):
    rd = RunDirectory(tmp_path)
    log = Transcript(rd)
    log.append(stage=0, role="user", kind="context", text="hello")
    with open(rd.transcript_path, "a") as handle:
        handle.write('{"seq": 1, "stage": 0, "ro')  # a crash in the middle of a write
    assert [e.text for e in Transcript(rd).entries()] == ["hello"]


def _offline_config(**changes) -> RunConfig:
    # "random" is a registered offline teacher; the scripted teacher object stands in for it.
    fields = {"teacher": "random", "domain": "number", "stages": 3, "evaluations": 40, "seed": 3}
    return RunConfig(**{**fields, **changes})


def test_an_offline_teacher_records_no_feedback_modality_and_no_image_folder(tmp_path, plugin):
    summary = run_curriculum(
        _offline_config(feedback="np"), tmp_path, plugin=plugin, teacher=ScriptedTeacher("123")
    )
    assert json.loads((tmp_path / "config.json").read_text())["feedback"] is None
    assert summary.config["feedback"] is None
    assert not (tmp_path / "images").exists()


def test_an_llm_teacher_keeps_its_feedback_modality(tmp_path):
    from currigen.curriculum._runner import truthful_config

    cases = [("llm", "np"), ("hybrid", "np"), ("manual", "np"), ("replay:r", "np")]
    cases += [("expert", None), ("procedural", None), ("file:c.txt", None)]
    for spec, kept in cases:
        assert truthful_config(RunConfig(teacher=spec, feedback="np")).feedback == kept


def test_a_run_that_recorded_npb_for_an_offline_teacher_still_continues(tmp_path, plugin):
    """Directories written before offline teachers stopped recording a modality still run."""
    run_curriculum(_offline_config(), tmp_path / "s", plugin=plugin, teacher=ScriptedTeacher("123"))
    old = tmp_path / "old"
    with pytest.raises(RuntimeError, match="stop"):
        run_curriculum(
            _offline_config(), old, plugin=plugin, teacher=_StopsAfter(2, "123"), progress=None
        )
    config_path = old / "config.json"
    recorded = json.loads(config_path.read_text())
    config_path.write_text(json.dumps({**recorded, "feedback": "npb"}))  # as an old run wrote it
    (old / "images").mkdir()
    continued = run_curriculum(
        _offline_config(), old, plugin=plugin, teacher=ScriptedTeacher("123")
    )
    assert len(continued.stages) == 3
    assert resume_run(old, plugin=plugin, teacher=ScriptedTeacher("123")).status == "complete"
    straight = json.loads((tmp_path / "s" / "summary.json").read_text())
    assert [s["metrics"] for s in continued.model_dump(mode="json")["stages"]] == [
        s["metrics"] for s in straight["stages"]
    ]


class _StopsAfter(ScriptedTeacher):
    """Fails when asked for case ``n + 1``, as a crash between stages would."""

    def __init__(self, n, texts):
        super().__init__(texts)
        self.n = n

    def next_case(self, feedback):
        if feedback.stage >= self.n:
            raise RuntimeError("stop")
        return super().next_case(feedback)


def test_a_transcript_line_that_is_not_utf8_names_the_file_the_line_and_the_fix(tmp_path):
    from currigen.curriculum._rundir import RunDirectoryError
    from currigen.curriculum._transcript import Transcript

    rd = RunDirectory(tmp_path)
    rd.transcript_path.write_bytes(b'{"seq": 0}\n{"seq": \xff1}\n{"seq": 2}\n')
    with pytest.raises(RunDirectoryError) as error:
        Transcript(rd)
    text = str(error.value)
    assert str(rd.transcript_path) in text and "line 2" in text
    assert "delete line 2" in text and "new directory" in text
    assert "codec" not in text


def test_a_last_transcript_line_cut_inside_a_character_is_torn_not_damaged(tmp_path):
    from currigen.curriculum._transcript import Transcript

    rd = RunDirectory(tmp_path)
    rd.transcript_path.write_bytes(b'{"seq": "\xc3')
    assert Transcript(rd).entries() == []


@pytest.mark.parametrize("name", ["summary.json", "config.json"])
def test_a_run_file_of_an_unknown_format_is_refused_by_name(tmp_path, name):
    from currigen.curriculum._rundir import RunDirectoryError

    rd = RunDirectory(tmp_path)
    rd.prepare(RunConfig(teacher="expert", stages=1, evaluations=3))
    if name == "summary.json":
        (tmp_path / name).write_text('{"format": "currigen-run/99", "status": "running"}')
        read = rd.read_summary
    else:
        data = json.loads((tmp_path / name).read_text())
        (tmp_path / name).write_text(json.dumps({**data, "format": "currigen-run/99"}))
        read = rd.load_config
    with pytest.raises(RunDirectoryError, match="currigen-run/99") as error:
        read()
    assert str(tmp_path / name) in str(error.value)
