"""Feedback modality v: s* and the archive on a validation bag that is never trained on."""

from __future__ import annotations

import json

import pytest
from toy_number_domain import number_plugin

from currigen.curriculum import NullProgress, RunConfig, resume_run, run_curriculum
from currigen.curriculum._feedback import feedback_text
from currigen.curriculum._validation import ValidationBagError, ValidationRecord
from currigen.domains import make_plugin
from currigen.domains.navigation import NavigationDomain
from currigen.domains.navigation.arena import load_builtin
from currigen.teachers.random_teacher import RandomTeacher


class SpyRandom(RandomTeacher):
    """The random teacher, keeping every feedback it is given."""

    def __init__(self):
        super().__init__(seed=5)
        self.feedbacks = []

    def next_case(self, feedback):
        self.feedbacks.append(feedback)
        return super().next_case(feedback)


class _Crash(Exception):
    pass


class _CrashAt(NullProgress):
    def stage_started(self, stage, case_names, budget):
        if stage == 3:
            raise _Crash


def _config(feedback: str = "npbv", **kw) -> RunConfig:
    # A name the registry does not know: the run keeps its modality (offline teachers record none).
    return RunConfig(teacher="spy-random", feedback=feedback, stages=3, evaluations=150, seed=4,
                     validation_size=5, **kw)  # fmt: skip


def _run(out, config, **kw):
    plugin = make_plugin("navigation", config.test_cases, config.optimizer)
    teacher = SpyRandom()
    return run_curriculum(config, out, plugin=plugin, teacher=teacher, **kw), teacher


@pytest.fixture(scope="module")
def v_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("v") / "run"
    summary, teacher = _run(out, _config())
    return out, summary, teacher


def test_every_stage_records_s_star_and_the_archive_on_the_validation_bag(v_run):
    out, summary, _ = v_run
    for stage in summary.stages:
        folder = out / f"stages/stage_{stage.stage:02d}"
        record = ValidationRecord.model_validate_json((folder / "validation.json").read_text())
        assert record == stage.validation
        assert len(record.case_names) == len(record.quality) == 5
        assert record.quality_mean == pytest.approx(sum(record.quality) / 5)
        assert record.archive_best_mean <= record.quality_mean  # s* is in the archive
        assert record.archive_size >= 1
        assert record.solved == [q < 0.1 for q in record.quality]
        assert stage.images.validation == f"stages/stage_{stage.stage:02d}/validation.png"
        assert (folder / "validation.png").read_bytes().startswith(b"\x89PNG")


def test_the_teacher_is_told_the_validation_numbers_and_gets_the_third_picture(v_run):
    out, summary, teacher = v_run
    assert [fb.stage for fb in teacher.feedbacks] == [1, 2]
    for fb in teacher.feedbacks:
        assert fb.validation == summary.stages[fb.stage - 1].validation
        assert len(fb.images()) == 3 and fb.images()[2] == fb.validation_png
        assert f"best policy mean {fb.validation.quality_mean:.3f}" in feedback_text(fb)
    transcript = (out / "transcript.jsonl").read_text()
    assert "validation cases never trained on" in transcript


def test_the_validation_bag_is_the_domains_own_draw_never_a_training_or_test_arena(v_run):
    out, summary, _ = v_run
    names = summary.stages[-1].validation.case_names
    assert names == ["v0_open", "v1_barrier", "v2_u_trap", "v3_cups", "v4_corridor"]
    recorded = json.loads((out / "config.json").read_text())
    assert recorded["validation_size"] == 5 and recorded["validation_seed"] is None
    from currigen.curriculum._seeding import validation_seed

    bag = NavigationDomain().validation_cases(seed=validation_seed(4), n=5)
    grids = {a.grid for a in bag}
    assert not grids & {a.grid for a in load_builtin("test")}
    assert not grids & {s.case for s in summary.stages}


def test_without_v_nothing_of_the_validation_signal_is_computed_or_written(tmp_path):
    summary, teacher = _run(tmp_path / "r", _config("npb"))
    assert all(s.validation is None and s.images.validation is None for s in summary.stages)
    assert not list((tmp_path / "r").rglob("validation.*"))
    assert all(fb.validation is None and len(fb.images()) == 2 for fb in teacher.feedbacks)


def test_a_run_killed_in_stage_3_resumes_and_tells_the_teacher_the_same_numbers(tmp_path, v_run):
    _, straight, _ = v_run
    with pytest.raises(_Crash):
        _run(tmp_path / "k", _config(), progress=_CrashAt())
    resumed = resume_run(tmp_path / "k", teacher=SpyRandom())
    assert [s.validation for s in resumed.stages] == [s.validation for s in straight.stages]
    assert [s.case for s in resumed.stages] == [s.case for s in straight.stages]


def test_modality_v_on_a_domain_that_draws_no_cases_fails_before_any_work(tmp_path):
    config = RunConfig(teacher="scripted", domain="number", feedback="nv", stages=2,
                       evaluations=10, seed=1)  # fmt: skip
    from loop_helpers import ScriptedTeacher

    with pytest.raises(ValidationBagError, match="choose a feedback without 'v'"):
        run_curriculum(
            config, tmp_path / "n", plugin=number_plugin(), teacher=ScriptedTeacher("12")
        )
    assert not list((tmp_path / "n").rglob("archive.json"))  # no optimizer work was done
