"""The hybrid teacher over the loopback fake server: K candidates per answer, a screen picks one.

The official SDKs talk HTTP to the fake; a real navigation plug-in runs MAP-Elites, so the screen
scores the candidates with the live archive.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

from currigen.curriculum import NullProgress, RunConfig, resume_run, run_curriculum
from currigen.domains.navigation.arena import generate_arena
from fake_llm import FakeLLMServer, Reply

SECRET = "sk-test-HYBRID-SECRET"
OPTIMIZER = {"n_pop": 40, "n_batch": 40}
BROKEN = "eeee|ssss"  # unusable: wrong shape, four starts


def _grids(seed: int, n: int) -> list[str]:
    rng = np.random.default_rng(seed)
    kinds = ["barrier", "u_trap", "rooms", "zigzag", "pillars", "corridor"]
    return [generate_arena(rng, kind=kinds[i % len(kinds)], difficulty=0.5).grid for i in range(n)]


def _answer(grids: list[str]) -> str:
    cases = [{"grid": g, "understood": f"read {i}", "reasoning": f"candidate {i + 1}"}
             for i, g in enumerate(grids)]  # fmt: skip
    return json.dumps({"cases": cases})


def _config(server: FakeLLMServer, provider: str, stages: int = 3) -> RunConfig:
    base = server.openai_base_url if provider == "openai" else server.anthropic_base_url
    return RunConfig(
        teacher="hybrid",
        feedback="npb",
        provider={"provider": provider, "model": "fake-model", "base_url": base, "timeout_s": 10},
        candidates=3,
        stages=stages,
        evaluations=160,
        seed=5,
        optimizer=OPTIMIZER,
    )


def _text(message) -> str:
    content = message["content"]
    if isinstance(content, str):
        return content
    return "".join(p.get("text", "") for p in content if p.get("type") == "text")


@pytest.fixture(scope="module", params=["openai", "anthropic"])
def hybrid_run(request, tmp_path_factory):
    provider = request.param
    out = tmp_path_factory.mktemp(f"hybrid_{provider}") / "run"
    answers = [_grids(1, 3), [BROKEN, *_grids(2, 2)], _grids(3, 3)]
    env = "OPENAI_API_KEY" if provider == "openai" else "ANTHROPIC_API_KEY"
    with pytest.MonkeyPatch.context() as mp, FakeLLMServer() as server:
        mp.setenv(env, SECRET)
        server.script(*(Reply(_answer(a), input_tokens=1000, output_tokens=300) for a in answers))
        summary = run_curriculum(_config(server, provider), out)
        requests = list(server.requests)
    return {"dir": out, "summary": summary, "requests": requests, "answers": answers}


def test_every_case_is_one_of_the_candidates_the_model_sent(hybrid_run):
    summary = hybrid_run["summary"]
    assert summary.status == "complete"
    for stage, candidates in zip(summary.stages, hybrid_run["answers"], strict=True):
        assert stage.case in candidates
        assert stage.source == "teacher"


def test_the_first_case_is_the_first_usable_candidate_and_later_ones_are_screened(hybrid_run):
    stages = hybrid_run["summary"].stages
    assert stages[0].case == hybrid_run["answers"][0][0]
    assert "the first usable one (no policy yet)" in stages[0].reasoning
    assert "picked by the screen" in stages[1].reasoning


def test_the_next_message_says_which_candidate_was_used_and_why_with_the_numbers(hybrid_run):
    requests, out = hybrid_run["requests"], hybrid_run["dir"]
    second, third = _text(requests[1].body["messages"][-1]), _text(requests[2].body["messages"][-1])
    assert "## Your candidates for s0" in second
    assert "No policy existed yet to try them with" in second
    assert "## Your candidates for s1" in third
    assert "candidate 1: not usable:" in third  # the broken one, named with its problem
    note = json.loads((out / "stages/stage_02/case.json").read_text())["notes"]["screen"]
    used = next(r for r in note["rows"] if r["number"] == note["used"])
    assert f"candidate {note['used']} (used): best policy {used['star']}" in third
    assert f"score {used['score']}" in third


def test_every_request_asks_for_a_list_of_k_candidates(hybrid_run):
    first = _text(hybrid_run["requests"][0].body["messages"][0])
    assert "a list of 3 different candidates for the next stage" in first
    assert all('Send 3 different candidates in the "cases" list' in _text(r.body["messages"][-1])
               for r in hybrid_run["requests"][1:])  # fmt: skip


def test_the_key_never_reaches_the_run_directory(hybrid_run):
    files = [p for p in hybrid_run["dir"].rglob("*") if p.is_file()]
    assert files and not [p for p in files if SECRET.encode() in p.read_bytes()]


def test_a_list_without_a_usable_candidate_gets_a_repair_turn_for_the_whole_list(tmp_path):
    with pytest.MonkeyPatch.context() as mp, FakeLLMServer() as server:
        mp.setenv("OPENAI_API_KEY", SECRET)
        good = _grids(4, 3)
        server.script(Reply(_answer([BROKEN, BROKEN, "x"])), Reply(_answer(good)))
        summary = run_curriculum(_config(server, "openai", stages=1), tmp_path / "r")
        repair = _text(server.requests[1].body["messages"][-1])
    assert summary.stages[0].case == good[0]
    assert "Your list of stages cannot be used" in repair
    assert "candidate 1:" in repair and "candidate 3:" in repair


class _Crash(BaseException):
    """Stands in for SIGKILL: not an Exception, so the loop records nothing on the way out."""


class _CrashAt(NullProgress):
    def __init__(self, stage):
        self.stage = stage

    def stage_started(self, stage, case_names, budget):
        if stage == self.stage:
            raise _Crash


def test_a_run_killed_in_stage_3_resumes_to_the_same_choices_and_tells_the_model_the_same(
    tmp_path,
):
    answers = [_grids(5, 3), _grids(6, 3), _grids(7, 3)]
    with pytest.MonkeyPatch.context() as mp, FakeLLMServer() as server:
        mp.setenv("OPENAI_API_KEY", SECRET)
        cfg = _config(server, "openai")
        server.script(*(Reply(_answer(a)) for a in answers))
        straight = run_curriculum(cfg, tmp_path / "straight")
        told = _text(server.requests[2].body["messages"][-1])
        server.script(*(Reply(_answer(a)) for a in answers))
        with pytest.raises(_Crash):
            run_curriculum(cfg, tmp_path / "killed", progress=_CrashAt(3))
        asked = len(server.requests)
        resumed = resume_run(tmp_path / "killed")
        assert len(server.requests) == asked  # the recorded stage-3 answer is reused
    assert [s.case for s in resumed.stages] == [s.case for s in straight.stages]
    assert [s.metrics for s in resumed.stages] == [s.metrics for s in straight.stages]
    assert "## Your candidates for s1" in told
    straight_note = json.loads((tmp_path / "straight/stages/stage_03/case.json").read_text())
    resumed_note = json.loads((tmp_path / "killed/stages/stage_03/case.json").read_text())
    assert straight_note["notes"] == resumed_note["notes"]
