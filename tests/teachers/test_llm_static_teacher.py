"""The static LLM teacher: one request for the whole curriculum, repairs per case or per list."""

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
    user_texts,
    with_short_rows,
)

from currigen.curriculum import run_curriculum
from fake_llm import Reply


@pytest.fixture(autouse=True)
def _key(monkeypatch):
    monkeypatch.setenv(KEY_ENV, SECRET)


def _cases(*grids: str) -> str:
    return json.dumps({"cases": [json.loads(answer(g, f"u{i}", f"r{i}")) for i, g in
                                 enumerate(grids)]})  # fmt: skip


def _run(fake, tmp_path, **kw):
    cfg = config(fake, teacher="llm-static", **kw)
    return run_curriculum(cfg, tmp_path / "run", plugin=fast_plugin())


@pytest.mark.parametrize("administration", ["progressive", "batch"])
def test_one_request_gives_the_whole_curriculum_in_order(fake_llm, tmp_path, administration):
    fake_llm.script(Reply(_cases(*GRIDS[:3])))
    summary = _run(fake_llm, tmp_path, administration=administration)
    assert summary.status == "complete" and len(fake_llm.requests) == 1
    request = user_texts(fake_llm.requests[0])
    assert len(request) == 1 and '"cases": a list of exactly 3 objects' in request[0]
    if administration == "batch":
        cases = [c.case for c in summary.stages[0].curriculum]
    else:
        cases = [s.case for s in summary.stages]
    assert cases == GRIDS[:3]


def test_the_static_teacher_never_sends_feedback_or_images(fake_llm, tmp_path):
    fake_llm.script(Reply(_cases(*GRIDS[:3])))
    _run(fake_llm, tmp_path, feedback="npb")
    kinds = [json.loads(x)["kind"] for x in (tmp_path / "run/transcript.jsonl").open()]
    assert kinds == ["context", "static", "response"]


def test_an_invalid_case_of_the_list_is_repaired_alone(fake_llm, tmp_path):
    fake_llm.script(
        Reply(_cases(GRIDS[0], with_short_rows(GRIDS[1], 4), GRIDS[2])),
        Reply(answer(GRIDS[3])),
    )
    summary = _run(fake_llm, tmp_path)
    repair = user_texts(fake_llm.requests[1])[-1]
    assert repair.startswith("Stage s1 of your list cannot be used:")
    assert "row 4 has 14" in repair and "Send only stage s1 again" in repair
    assert [s.case for s in summary.stages] == [GRIDS[0], GRIDS[3], GRIDS[2]]


def test_an_unreadable_list_is_asked_for_again_whole(fake_llm, tmp_path):
    fake_llm.script(Reply("Here are my three arenas: first an open one, ..."),
                    Reply(_cases(*GRIDS[:3])))  # fmt: skip
    summary = _run(fake_llm, tmp_path)
    repair = user_texts(fake_llm.requests[1])[-1]
    assert repair.startswith("Your list of stages cannot be used:")
    assert "Send the whole JSON object with the list again" in repair
    assert [s.case for s in summary.stages] == GRIDS[:3] and len(fake_llm.requests) == 2


def test_a_short_list_asks_for_the_missing_case(fake_llm, tmp_path):
    fake_llm.script(Reply(_cases(*GRIDS[:2])), Reply(answer(GRIDS[5])))
    summary = _run(fake_llm, tmp_path)
    repair = user_texts(fake_llm.requests[1])[-1]
    assert "s2 (number 3 of 3) is missing" in repair
    assert summary.stages[2].case == GRIDS[5]


def test_only_the_request_that_made_the_list_carries_its_cost(fake_llm, tmp_path):
    fake_llm.script(Reply(_cases(*GRIDS[:3]), input_tokens=500, output_tokens=90))
    summary = _run(fake_llm, tmp_path)
    assert [s.usage.output_tokens for s in summary.stages] == [90, 0, 0]
