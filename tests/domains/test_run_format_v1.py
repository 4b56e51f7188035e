"""A run directory of format 1 (written before the metrics contract) resumes, bit for bit."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from currigen.curriculum import RunDirectoryError, StageMetrics, resume_run
from currigen.curriculum._rundir import RunDirectory
from currigen.gp import load_policy
from currigen.report import write_report

V1 = Path(__file__).parents[1] / "data" / "run_format_v1"


def _as_format_1(metrics: StageMetrics) -> StageMetrics:
    """Only what format 1 kept: the extras beyond the final distance are new, and so is s_v,
    the policy chosen on the selection bag (``f_val``, ``f_val_test``), which a resumed stage
    now also records."""
    data = metrics.model_dump()
    data["f_val"] = data["f_val_test"] = None
    for row in data["train"] + data["test"]:
        row["extras"] = {"final_distance": row["extras"]["final_distance"]}
    return StageMetrics.model_validate(data)


@pytest.fixture
def old_run(tmp_path) -> Path:
    shutil.copytree(V1 / "run_v1", tmp_path / "run")
    return tmp_path / "run"


def test_an_interrupted_run_of_format_1_resumes_to_what_that_version_computed(old_run):
    summary = resume_run(old_run)
    expected = json.loads((V1 / "expected_complete_summary_v1.json").read_text())
    assert summary.status == "complete" and len(summary.stages) == 3
    for mine, theirs in zip(summary.stages, expected["stages"], strict=True):
        assert mine.case == theirs["case"] and mine.evaluations == theirs["evaluations"]
        assert _as_format_1(mine.metrics) == StageMetrics.model_validate(theirs["metrics"])
    # Same numbers to the last bit, written in the current format.
    row = mine.metrics.test[0]
    assert row.quality == theirs["metrics"]["test"][0]["final_distance"]
    assert row.extras["final_distance"] == row.quality
    best = json.loads((V1 / "expected_complete_best_v1.json").read_text())
    assert load_policy(old_run / "best.json").tree.to_dict() == best["tree"]
    written = json.loads((old_run / "summary.json").read_text())
    assert written["format"] == "currigen-run/2"
    assert set(written["stages"][0]["metrics"]["train"][0]) == {
        "name", "fitness", "quality", "solved", "extras"
    }  # fmt: skip


def test_a_run_of_format_1_reads_and_reports(old_run):
    summary = RunDirectory(old_run).read_summary()
    assert [s.stage for s in summary.stages] == [1, 2]
    assert summary.stages[1].metrics.train[1].quality > 0
    assert RunDirectory(old_run).provenance() == {}  # format 1 recorded none
    assert write_report(old_run).is_file()


def test_a_run_directory_written_by_another_backend_is_never_continued(old_run):
    config = json.loads((old_run / "config.json").read_text())
    (old_run / "config.json").write_text(json.dumps({"backend": "synthetic (tests)", **config}))
    with pytest.raises(RunDirectoryError, match="'synthetic \\(tests\\)' backend"):
        resume_run(old_run)
