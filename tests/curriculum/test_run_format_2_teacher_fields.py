"""A run directory written before the teacher fields moved into ``teacher_options`` loads with
them in their new place, is the same run as its new-style configuration, and resumes to what
that version computed."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from currigen.curriculum import RunConfig, resume_run
from currigen.curriculum._rundir import RunDirectory
from currigen.gp import load_policy
from currigen.report import write_report

OLD = Path(__file__).parents[1] / "data" / "run_format_2_teacher_fields"

#: Stage metrics added after the fixture was written (issue 27: s_v's fitness).
ADDED_METRICS = ("f_val", "f_val_test")


@pytest.fixture
def old_run(tmp_path) -> Path:
    shutil.copytree(OLD / "run_hybrid", tmp_path / "run")
    return tmp_path / "run"


def _recorded(run: Path) -> dict:
    return json.loads((run / "config.json").read_text())


def test_the_old_top_level_teacher_fields_load_as_the_teachers_options(old_run):
    old = _recorded(old_run)
    config = RunDirectory(old_run).load_config()
    assert config.teacher_options == {
        "provider": old["provider"],
        "prompt": "guided",
        "candidates": 3,
    }  # manual_timeout_s was None: the teacher's default, so it has no entry
    assert not {"provider", "prompt", "candidates", "manual_timeout_s"} & set(config.model_dump())


def test_the_same_run_written_the_new_way_is_recognised_as_this_one(old_run):
    old = _recorded(old_run)
    options = {"provider": old["provider"], "prompt": "guided", "candidates": 3}
    fields = {k: old[k] for k in ("teacher", "feedback", "stages", "evaluations", "seed",
                                  "optimizer", "pictures")}  # fmt: skip
    same = RunConfig(**fields, teacher_options=options)
    assert RunDirectory(old_run).check(same) is True
    other = RunConfig(**fields, teacher_options={**options, "candidates": 4})
    with pytest.raises(Exception, match="holds a different run"):
        RunDirectory(old_run).check(other)


def test_an_interrupted_old_run_resumes_to_what_that_version_computed(old_run):
    summary = resume_run(old_run)  # both answers are recorded: no model is asked
    expected = json.loads((OLD / "expected_complete_summary.json").read_text())
    assert summary.status == "complete" and len(summary.stages) == 2
    for mine, theirs in zip(summary.stages, expected["stages"], strict=True):
        assert mine.case == theirs["case"] and mine.evaluations == theirs["evaluations"]
        metrics = mine.metrics.model_dump(mode="json")
        assert {k: v for k, v in metrics.items() if k not in ADDED_METRICS} == theirs["metrics"]
    best = json.loads((OLD / "expected_complete_best.json").read_text())
    assert load_policy(old_run / "best.json").tree.to_dict() == best["tree"]
    assert write_report(old_run).is_file()
