"""The stage loop on the toy number domain (design §1)."""

from __future__ import annotations

import json

import pytest
from loop_helpers import ScriptedTeacher

from currigen.curriculum import (
    CurriculumStopped,
    RunConfig,
    RunDirectoryError,
    StageFeedback,
    resume_run,
    run_curriculum,
)


def test_cases_accumulate_and_feedback_follows_every_stage_but_the_last(
    tmp_path, plugin, small_config
):
    teacher = ScriptedTeacher(["10", "50", "90"])
    summary = run_curriculum(small_config, tmp_path / "run", plugin=plugin, teacher=teacher)

    assert summary.status == "complete"
    assert [s.case for s in summary.stages] == ["10", "50", "90"]
    assert [len(s.metrics.train) for s in summary.stages] == [1, 2, 3]
    feedbacks = [x for x in teacher.seen if isinstance(x, StageFeedback)]
    assert [f.stage for f in feedbacks] == [1, 2]
    assert feedbacks[1].case_names == ("s0", "s1")
    assert feedbacks[1].case_texts == ("10", "50")
    assert feedbacks[1].newest_quality == feedbacks[1].quality[-1]
    assert feedbacks[0].progression_png.startswith(b"\x89PNG")


def test_stage_k_warm_starts_from_what_stage_k_minus_1_saved(tmp_path, plugin, small_config):
    seen = []
    real = plugin.optimizer.run_stage

    def spy(cases, **kw):
        seen.append(kw["warm_start"])
        return real(cases, **kw)

    plugin.optimizer.run_stage = spy
    run_curriculum(small_config, tmp_path / "r", plugin=plugin, teacher=ScriptedTeacher("123"))
    assert seen[0] is None
    assert seen[1].elites == plugin.optimizer.load_state(tmp_path / "r/stages/stage_01").elites


def test_an_invalid_case_goes_back_to_the_teacher_before_any_repair(tmp_path, plugin, small_config):
    teacher = ScriptedTeacher(["oops", "20", "30"], revisions=["still bad", "44"])
    summary = run_curriculum(small_config, tmp_path / "r", plugin=plugin, teacher=teacher)
    assert summary.stages[0].case == "44"
    assert summary.stages[0].source == "teacher"
    case = json.loads((tmp_path / "r/stages/stage_01/case.json").read_text())
    assert case["attempts"] == 3
    assert case["problems"][0]["code"] == "not-a-number"


def test_a_case_still_invalid_after_the_revisions_is_repaired_or_replaced(
    tmp_path, plugin, small_config
):
    teacher = ScriptedTeacher(["about 120", "no digits", "30"])
    summary = run_curriculum(small_config, tmp_path / "r", plugin=plugin, teacher=teacher)
    assert [s.source for s in summary.stages] == ["repaired", "fallback", "teacher"]
    assert summary.stages[0].case == "100"


def test_a_run_configured_to_stop_fails_with_the_problems(tmp_path, plugin, small_config):
    config = small_config.model_copy(update={"repair_fallback": "stop"})
    with pytest.raises(CurriculumStopped, match="not an integer"):
        run_curriculum(config, tmp_path / "r", plugin=plugin, teacher=ScriptedTeacher(["x"]))
    summary = json.loads((tmp_path / "r/summary.json").read_text())
    assert summary["status"] == "failed"
    assert "not an integer" in summary["error"]


def test_the_same_seed_gives_the_same_run(tmp_path, plugin, small_config):
    a = run_curriculum(small_config, tmp_path / "a", plugin=plugin, teacher=ScriptedTeacher("123"))
    b = run_curriculum(small_config, tmp_path / "b", plugin=plugin, teacher=ScriptedTeacher("123"))
    assert [s.metrics for s in a.stages] == [s.metrics for s in b.stages]
    assert (tmp_path / "a/best.json").read_text() == (tmp_path / "b/best.json").read_text()


def test_a_run_refuses_a_directory_that_holds_a_different_run(tmp_path, plugin, small_config):
    run_curriculum(small_config, tmp_path / "r", plugin=plugin, teacher=ScriptedTeacher("123"))
    other = small_config.model_copy(update={"seed": 4})
    with pytest.raises(RunDirectoryError, match="currigen resume"):
        run_curriculum(other, tmp_path / "r", plugin=plugin, teacher=ScriptedTeacher("123"))
    (tmp_path / "junk").mkdir()
    (tmp_path / "junk/file.txt").write_text("x")
    with pytest.raises(RunDirectoryError, match="new directory"):
        run_curriculum(small_config, tmp_path / "junk", plugin=plugin, teacher=ScriptedTeacher(""))


def test_batch_administration_trains_once_on_the_whole_curriculum(tmp_path, plugin, small_config):
    config = small_config.model_copy(update={"administration": "batch", "batch_evaluations": 60})
    teacher = ScriptedTeacher(["5", "55", "95"])
    summary = run_curriculum(config, tmp_path / "r", plugin=plugin, teacher=teacher)
    assert len(summary.stages) == 1
    stage = summary.stages[0]
    assert stage.evaluations == 60
    assert [c.case for c in stage.curriculum] == ["5", "55", "95"]
    assert len(stage.metrics.train) == 3
    assert not [x for x in teacher.seen if isinstance(x, StageFeedback)]


def test_batch_budget_defaults_to_as_many_episodes_as_progressive():
    config = RunConfig(administration="batch")
    assert config.batch_evaluations == 45_000  # sum 10,000*k over 8 stages / 8 cases


def test_run_config_rejects_unknown_fields_and_stored_secrets():
    with pytest.raises(ValueError, match="extra"):
        RunConfig(stagez=3)
    with pytest.raises(ValueError, match="api_key_env"):
        RunConfig(provider={"name": "openai", "api_key": "sk-123"})


def test_resume_continues_a_run_that_failed_midway(tmp_path, plugin, small_config):
    class Boom(Exception):
        pass

    calls = {"n": 0}
    real = plugin.optimizer.run_stage

    def flaky(cases, **kw):
        calls["n"] += 1
        if calls["n"] == 2:
            raise Boom("disk on fire")
        return real(cases, **kw)

    plugin.optimizer.run_stage = flaky
    with pytest.raises(Boom):
        run_curriculum(small_config, tmp_path / "r", plugin=plugin, teacher=ScriptedTeacher("123"))
    plugin.optimizer.run_stage = real
    resumed = resume_run(tmp_path / "r", plugin=plugin, teacher=ScriptedTeacher(["9", "9", "3"]))
    straight = run_curriculum(
        small_config, tmp_path / "s", plugin=plugin, teacher=ScriptedTeacher("123")
    )
    # Stage 2's case was recorded before the failure, so the new teacher's "9" is not used.
    assert [s.case for s in resumed.stages] == ["1", "2", "3"]
    assert [s.metrics for s in resumed.stages] == [s.metrics for s in straight.stages]


@pytest.mark.parametrize(
    ("feedback", "drawn"),
    [("npb", {"progression.png", "behaviour.png"}), ("np", {"progression.png"}), ("n", set())],
)
def test_a_run_with_pictures_sent_draws_what_its_teacher_is_sent_and_no_test_sheet(
    tmp_path, plugin, small_config, feedback, drawn
):
    config = small_config.model_copy(update={"feedback": feedback, "pictures": "sent"})
    summary = run_curriculum(config, tmp_path, plugin=plugin, teacher=ScriptedTeacher("123"))
    for stage in summary.stages:
        folder = tmp_path / "stages" / f"stage_{stage.stage:02d}"
        assert {p.name for p in folder.glob("*.png")} == drawn
        recorded = {k for k, v in stage.images.model_dump().items() if v}
        assert recorded == {name.removesuffix(".png") for name in drawn}
        assert stage.metrics.f_test is not None  # the numbers are measured all the same
