"""Replay: a recorded conversation played back gives the same curriculum with no server."""

from __future__ import annotations

import json

import pytest
from llm_fakes import GRIDS, KEY_ENV, SECRET, answer, config, fast_plugin, with_short_rows

from currigen.curriculum import RunConfig, TeacherError, run_curriculum
from fake_llm import Reply


@pytest.fixture(autouse=True)
def _key(monkeypatch):
    monkeypatch.setenv(KEY_ENV, SECRET)


def _replay_config(recorded: RunConfig, spec: str, **kw) -> RunConfig:
    return recorded.model_copy(update={"teacher": spec, "teacher_options": {}, **kw})


def _record(fake_llm, tmp_path, **kw):
    fake_llm.script(
        Reply(answer(with_short_rows(GRIDS[0], 5))),  # rejected, then corrected
        *(Reply(answer(g, f"u{i}", f"r{i}")) for i, g in enumerate(GRIDS[:3])),
    )
    cfg = config(fake_llm, **kw)
    return cfg, run_curriculum(cfg, tmp_path / "recorded", plugin=fast_plugin())


def test_replaying_a_run_reproduces_its_curriculum_and_corrections(fake_llm, tmp_path):
    cfg, recorded = _record(fake_llm, tmp_path)
    fake_llm.close()  # no server from here on
    replay_cfg = _replay_config(cfg, f"replay:{tmp_path / 'recorded'}")
    replayed = run_curriculum(replay_cfg, tmp_path / "replayed", plugin=fast_plugin())
    keys = ("case", "understood", "reasoning", "source")
    assert [[getattr(s, k) for k in keys] for s in replayed.stages] == [
        [getattr(s, k) for k in keys] for s in recorded.stages
    ]

    def said(run):
        lines = (tmp_path / run / "transcript.jsonl").read_text().splitlines()
        return [(e["role"], e["kind"], e["text"]) for e in map(json.loads, lines)]

    assert said("replayed") == said("recorded")


def test_replay_accepts_a_transcript_file(fake_llm, tmp_path):
    cfg, recorded = _record(fake_llm, tmp_path)
    spec = f"replay:{tmp_path / 'recorded' / 'transcript.jsonl'}"
    replayed = run_curriculum(_replay_config(cfg, spec), tmp_path / "b", plugin=fast_plugin())
    assert [s.case for s in replayed.stages] == [s.case for s in recorded.stages]


def test_a_recording_that_runs_out_names_the_recording_and_the_fix(fake_llm, tmp_path):
    cfg, _ = _record(fake_llm, tmp_path)
    longer = _replay_config(cfg, f"replay:{tmp_path / 'recorded'}", stages=4)
    with pytest.raises(TeacherError, match="all were used; stage 4 asked for one more"):
        run_curriculum(longer, tmp_path / "b", plugin=fast_plugin())


def test_a_run_that_leaves_the_recorded_path_stops_instead_of_mismatching(fake_llm, tmp_path):
    cfg, _ = _record(fake_llm, tmp_path)
    no_repairs = _replay_config(cfg, f"replay:{tmp_path / 'recorded'}", repair_tries=0)
    with pytest.raises(TeacherError, match="left the recorded path"):
        run_curriculum(no_repairs, tmp_path / "b", plugin=fast_plugin())


def test_a_static_recording_is_replayed_as_a_static_curriculum(fake_llm, tmp_path):
    cases = {"cases": [json.loads(answer(g)) for g in GRIDS[:3]]}
    fake_llm.script(Reply(json.dumps(cases)))
    cfg = config(fake_llm, teacher="llm-static", administration="batch")
    run_curriculum(cfg, tmp_path / "static", plugin=fast_plugin())
    replay = _replay_config(cfg, f"replay:{tmp_path / 'static'}")
    summary = run_curriculum(replay, tmp_path / "b", plugin=fast_plugin())
    assert [c.case for c in summary.stages[0].curriculum] == GRIDS[:3]


def test_replay_of_a_missing_directory_says_what_to_give(tmp_path):
    cfg = RunConfig(teacher=f"replay:{tmp_path / 'nope'}", stages=1, evaluations=10)
    with pytest.raises(TeacherError, match="transcript.jsonl"):
        run_curriculum(cfg, tmp_path / "b", plugin=fast_plugin())
