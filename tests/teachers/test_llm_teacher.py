"""The interactive LLM teacher against the fake server: conversation, faults, repair, resume."""

from __future__ import annotations

import json

import pytest
from llm_fakes import (
    GRIDS,
    KEY_ENV,
    SECRET,
    answer,
    config,
    fast_plugin,
    image_counts,
    user_texts,
    walled_in_target,
    with_cell,
    with_short_rows,
)

from currigen.curriculum import (
    CurriculumStopped,
    NullProgress,
    RunConfig,
    TeacherError,
    TeacherOptions,
    resume_run,
    run_curriculum,
)
from currigen.teachers import make_teacher
from fake_llm import Reply, rate_limited, server_error, slow_reply


@pytest.fixture(autouse=True)
def _key(monkeypatch):
    monkeypatch.setenv(KEY_ENV, SECRET)


def _run(cfg, tmp_path, **kw):
    return run_curriculum(cfg, tmp_path / "run", plugin=fast_plugin(), **kw)


def _last_user(request) -> str:
    return user_texts(request)[-1]


@pytest.mark.parametrize("name", ["openai", "anthropic"])
@pytest.mark.parametrize("prompt", ["paper", "guided"])
def test_every_request_carries_the_whole_conversation_so_far(fake_llm, tmp_path, name, prompt):
    fake_llm.script(*(Reply(answer(g)) for g in GRIDS[:3]))
    summary = _run(config(fake_llm, name=name, prompt=prompt), tmp_path)
    assert summary.status == "complete"
    # openai sends the system prompt as a message; the paper preset has none (the paper's
    # authors used a chat window)
    system = 1 if (name, prompt) == ("openai", "guided") else 0
    assert [len(r.body["messages"]) for r in fake_llm.requests] == [n + system for n in (1, 3, 5)]
    first = {"paper": "# Designing the stages of a curriculum", "guided": "# A curriculum of 3"}
    assert user_texts(fake_llm.requests[-1])[0].startswith(first[prompt])
    assert [s.case for s in summary.stages] == GRIDS[:3]


@pytest.mark.parametrize(("feedback", "per_feedback"), [("n", 0), ("np", 1), ("npb", 2)])
def test_images_are_attached_only_to_feedback_turns_of_image_modalities(
    fake_llm, tmp_path, feedback, per_feedback
):
    fake_llm.script(*(Reply(answer(g)) for g in GRIDS[:3]))
    _run(config(fake_llm, feedback=feedback), tmp_path)
    last = fake_llm.requests[-1]
    # context, answer, feedback 1, answer, feedback 2 (the paper preset sends no system prompt)
    assert image_counts(last) == [0, 0, per_feedback, 0, per_feedback]


@pytest.mark.parametrize("prompt", ["paper", "guided"])
def test_feedback_states_exactly_the_recorded_qualities(fake_llm, tmp_path, prompt):
    fake_llm.script(*(Reply(answer(g)) for g in GRIDS[:3]))
    summary = _run(config(fake_llm, feedback="n", prompt=prompt), tmp_path)
    text = _last_user(fake_llm.requests[2])
    metrics = summary.stages[1].metrics
    newest, mean = metrics.train[-1].quality, metrics.quality_mean
    if prompt == "guided":
        for case in metrics.train:
            assert f"| {case.name} | {case.quality:.3f} |" in text
        assert f"newest arena (s1): {newest:.3f}" in text
        assert f"mean over the training set: {mean:.3f}" in text
    else:
        every = ", ".join(f"{c.name} {c.quality:.3f}" for c in metrics.train)
        assert f"on each stage so far: {every}\n" in text
        assert f"on the newest stage (s1): {newest:.3f}\n" in text
        assert f"average quality over all stages: {mean:.3f}\n" in text
    assert "fitness" not in text.lower()


def test_the_transcript_records_every_turn_with_usage_and_images(fake_llm, tmp_path):
    fake_llm.script(*(Reply(answer(g), input_tokens=100, output_tokens=20) for g in GRIDS[:3]))
    _run(config(fake_llm, feedback="npb"), tmp_path)
    lines = (tmp_path / "run/transcript.jsonl").read_text().splitlines()
    entries = [json.loads(line) for line in lines]
    assert [(e["role"], e["kind"]) for e in entries] == [
        ("system", "context"),
        ("user", "context"),
        ("assistant", "response"),
        ("user", "feedback"),
        ("assistant", "response"),
        ("user", "feedback"),
        ("assistant", "response"),
    ]
    assert [len(e["images"]) for e in entries] == [0, 0, 0, 2, 0, 2, 0]
    assert all((tmp_path / "run" / p).is_file() for e in entries for p in e["images"])
    assert [e["usage"]["output_tokens"] for e in entries if e["role"] == "assistant"] == [20] * 3


def test_a_rate_limit_and_a_server_error_are_retried_and_the_run_completes(fake_llm, tmp_path):
    fake_llm.script(
        rate_limited(retry_after=1),
        Reply(answer(GRIDS[0])),
        server_error(500),
        Reply(answer(GRIDS[1])),
    )
    summary = _run(config(fake_llm, stages=2), tmp_path)
    assert summary.status == "complete" and len(fake_llm.requests) == 4
    assert [s.source for s in summary.stages] == ["teacher", "teacher"]


def test_a_reply_slower_than_the_timeout_is_retried(fake_llm, tmp_path):
    fake_llm.script(slow_reply(1.5), Reply(answer(GRIDS[0])))
    cfg = config(fake_llm, stages=1, provider_overrides={"timeout_s": 0.5, "max_retries": 1})
    summary = _run(cfg, tmp_path)
    assert summary.status == "complete" and summary.stages[0].case == GRIDS[0]


def test_a_provider_that_never_answers_fails_the_run_with_a_resume_hint(fake_llm, tmp_path):
    fake_llm.script(*(server_error(503) for _ in range(3)))
    with pytest.raises(TeacherError, match="currigen resume"):
        _run(config(fake_llm, stages=1), tmp_path)
    assert json.loads((tmp_path / "run/summary.json").read_text())["status"] == "failed"


def test_fenced_json_with_prose_around_it_is_accepted_without_repair(fake_llm, tmp_path):
    text = f"Here is my arena.\n```json\n{answer(GRIDS[0])}\n```\nGood luck!"
    fake_llm.script(Reply(text))
    summary = _run(config(fake_llm, stages=1), tmp_path)
    assert summary.stages[0].source == "teacher" and len(fake_llm.requests) == 1


@pytest.mark.parametrize(
    ("bad", "named"),
    [
        ("I would suggest an open arena with the target top right.", "no JSON object"),
        (answer(with_short_rows(GRIDS[0], 3, 7)), "row 3 has 14 characters"),
        (answer(with_cell(GRIDS[0], 0, 0, "t")), "'t'"),
        (answer(walled_in_target()), "path"),
        (answer(GRIDS[0])[:120], "cut off"),
    ],
    ids=["prose", "row-lengths", "two-targets", "unreachable", "truncated"],
)
def test_an_unusable_answer_gets_a_repair_turn_that_names_the_problem(
    fake_llm, tmp_path, bad, named
):
    fake_llm.script(Reply(bad), Reply(answer(GRIDS[1])))
    summary = _run(config(fake_llm, stages=1), tmp_path)
    repair = _last_user(fake_llm.requests[1])
    assert repair.startswith("Your stage s0 cannot be used:")
    assert named in repair
    assert "correction 1 of 2" in repair
    assert summary.stages[0].case == GRIDS[1] and summary.stages[0].source == "teacher"


def test_a_repair_turn_names_every_short_row(fake_llm, tmp_path):
    fake_llm.script(Reply(answer(with_short_rows(GRIDS[0], 3, 7))), Reply(answer(GRIDS[0])))
    _run(config(fake_llm, stages=1), tmp_path)
    repair = _last_user(fake_llm.requests[1])
    assert "row 3 has 14" in repair and "row 7 has 14" in repair
    assert " 3  " + with_short_rows(GRIDS[0], 3).split("|")[3] in repair  # numbered echo


def test_a_huge_reply_is_refused_unread_and_asked_again(fake_llm, tmp_path):
    fake_llm.script(Reply("x" * 60_000), Reply(answer(GRIDS[0])))
    cfg = config(fake_llm, stages=1, provider_overrides={"max_response_chars": 20_000})
    summary = _run(cfg, tmp_path)
    assert "longer than the 20,000 characters" in _last_user(fake_llm.requests[1])
    assert summary.stages[0].case == GRIDS[0]
    assert "x" * 1000 not in (tmp_path / "run/transcript.jsonl").read_text()


def test_after_the_last_repair_try_the_domain_repairs_the_arena(fake_llm, tmp_path):
    broken = answer(with_short_rows(GRIDS[0], 2))
    fake_llm.script(Reply(broken), Reply(broken), Reply(broken), Reply(answer(GRIDS[1])))
    summary = _run(config(fake_llm, stages=2), tmp_path)
    assert summary.status == "complete"
    assert [s.source for s in summary.stages] == ["repaired", "teacher"]
    assert len(summary.stages[0].case.split("|")) == 15


def test_stop_ends_the_run_with_the_problems_and_keeps_the_stages_already_done(fake_llm, tmp_path):
    broken = answer(with_cell(GRIDS[1], 0, 0, "t"))
    fake_llm.script(Reply(answer(GRIDS[0])), Reply(broken), Reply(broken), Reply(broken))
    cfg = config(fake_llm, stages=2, repair_fallback="stop")
    with pytest.raises(CurriculumStopped, match="stage 2"):
        _run(cfg, tmp_path)
    summary = json.loads((tmp_path / "run/summary.json").read_text())
    assert summary["status"] == "failed" and len(summary["stages"]) == 1
    assert (tmp_path / "run/stages/stage_01/state.json").is_file()


class _Crash(BaseException):
    """Stands in for a kill: not an Exception, so the loop records nothing on the way out."""


class _CrashAtStage(NullProgress):
    def __init__(self, stage):
        self.stage = stage

    def stage_started(self, stage, case_names, budget):
        if stage == self.stage:
            raise _Crash


@pytest.mark.parametrize("name", ["openai", "anthropic"])
def test_a_resumed_run_continues_the_same_conversation_without_asking_again(
    fake_llm, tmp_path, name
):
    fake_llm.script(*(Reply(answer(g)) for g in GRIDS[:3]))
    cfg = config(fake_llm, name=name, feedback="npb")
    with pytest.raises(_Crash):
        _run(cfg, tmp_path, progress=_CrashAtStage(3))
    asked = len(fake_llm.requests)
    assert asked == 3  # s0, s1, s2 answered; stage 3 never ran
    fake_llm.script(Reply(answer(GRIDS[3])))  # scripted but must stay unused
    summary = resume_run(tmp_path / "run", plugin=fast_plugin())
    assert summary.status == "complete"
    assert len(fake_llm.requests) == asked  # nothing was asked twice
    assert [s.case for s in summary.stages] == GRIDS[:3] and fake_llm.pending == 1


def test_a_resumed_run_sends_the_recorded_history_with_its_images(fake_llm, tmp_path):
    fake_llm.script(*(Reply(answer(g)) for g in GRIDS[:2]))
    cfg = config(fake_llm, feedback="np")
    with pytest.raises(_Crash):
        _run(cfg, tmp_path, progress=_CrashAtStage(2))
    # Stage 2's case was answered and stored; the crash came before stage 2 ran.
    history = fake_llm.requests[-1].body["messages"]
    fake_llm.script(Reply(answer(GRIDS[2])))
    summary = resume_run(tmp_path / "run", plugin=fast_plugin())
    assert summary.status == "complete"
    after = fake_llm.requests[-1].body["messages"]
    assert after[: len(history)] == history  # same turns, same image bytes
    assert len(after) == len(history) + 2 and image_counts(fake_llm.requests[-1])[-1] == 1


def test_without_provider_settings_the_error_says_to_pass_provider_and_model():
    with pytest.raises(TeacherError, match="--provider and --model"):
        make_teacher("llm", TeacherOptions(feedback="n", n_stages=2, seed=0))


def test_a_missing_api_key_fails_before_the_run_directory_is_created(
    fake_llm, tmp_path, monkeypatch
):
    monkeypatch.delenv(KEY_ENV)
    with pytest.raises(TeacherError, match=KEY_ENV):
        # Anthropic: OpenAI-compatible local endpoints accept a placeholder key instead.
        run_curriculum(config(fake_llm, name="anthropic"), tmp_path / "run", plugin=fast_plugin())
    assert not (tmp_path / "run").exists()


def test_the_llm_teacher_refuses_batch_administration(fake_llm):
    cfg = RunConfig(
        teacher="llm",
        teacher_options=config(fake_llm).teacher_options,
        administration="batch",
        stages=2,
    )
    from currigen.curriculum import RunDirectoryError, resolve_teacher

    with pytest.raises(RunDirectoryError, match="llm-static"):
        resolve_teacher(cfg)


def test_a_resumed_run_renders_from_the_templates_it_started_with(fake_llm, tmp_path, caplog):
    from currigen.teachers._presets import load_preset, save_preset

    mine = tmp_path / "mine"
    save_preset(load_preset("paper"), mine)
    fake_llm.script(*(Reply(answer(g)) for g in GRIDS[:3]))
    cfg = config(fake_llm, feedback="n", prompt=str(mine))
    with pytest.raises(_Crash):
        _run(cfg, tmp_path, progress=_CrashAtStage(2))  # s0 and s1 asked, stage 2 not run
    feedback = mine / "feedback.md"
    feedback.write_text("EDITED AFTER THE START\n" + feedback.read_text())
    summary = resume_run(tmp_path / "run", plugin=fast_plugin())
    assert summary.status == "complete"
    after_stage_2 = _last_user(fake_llm.requests[-1])
    assert after_stage_2.startswith("The rules I gave at the start still apply.")
    assert "EDITED" not in after_stage_2
    assert (tmp_path / "run/prompt/feedback.md").read_text().startswith("{#")
    assert "began with other prompt templates" not in caplog.text


def test_a_resume_without_the_template_snapshot_warns_when_the_text_differs(
    fake_llm, tmp_path, caplog
):
    import shutil

    from currigen.teachers._presets import load_preset, save_preset

    mine = tmp_path / "mine"
    save_preset(load_preset("paper"), mine)
    fake_llm.script(*(Reply(answer(g)) for g in GRIDS[:3]))
    cfg = config(fake_llm, feedback="n", prompt=str(mine))
    with pytest.raises(_Crash):
        _run(cfg, tmp_path, progress=_CrashAtStage(2))
    shutil.rmtree(tmp_path / "run/prompt")  # as in a run from before the snapshot existed
    (mine / "context.md").write_text("# Another opening\n{{ case_key }}\n")
    summary = resume_run(tmp_path / "run", plugin=fast_plugin())
    assert summary.status == "complete"
    assert "began with other prompt templates" in caplog.text
