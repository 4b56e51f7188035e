"""Whole runs of the real navigation plug-in with the LLM teacher over the fake server.

The official SDKs talk HTTP to the loopback fake; the assertions are on what went over the wire
(the conversation, its images, the numbers) and on what the run directory holds afterwards.
"""

from __future__ import annotations

import json
import re
import time
from pathlib import Path

import pytest

from currigen.curriculum import RunConfig, TeacherOptions, run_curriculum
from currigen.domains.navigation.arena import load_builtin
from currigen.teachers import make_teacher
from fake_llm import FakeLLMServer, Reply

SECRET = "sk-test-SECRET123"
GRIDS = [a.grid for a in load_builtin("expert")]
OPTIMIZER = {"n_pop": 50, "n_batch": 50}


def _answer(i: int) -> str:
    return json.dumps({"grid": GRIDS[i], "understood": f"read {i}", "reasoning": f"why {i}"})


def _config(server: FakeLLMServer, name: str, feedback: str, stages: int) -> RunConfig:
    base = server.openai_base_url if name == "openai" else server.anthropic_base_url
    provider = {"provider": name, "model": "fake-model", "base_url": base, "timeout_s": 10}
    return RunConfig(
        teacher="llm",
        feedback=feedback,
        provider=provider,
        stages=stages,
        evaluations=200,
        seed=11,
        optimizer=OPTIMIZER,
    )


def _run(server, tmp: Path, name: str, feedback: str, stages: int):
    """Run with a teacher built here, so its answer latencies can be read afterwards."""
    cfg = _config(server, name, feedback, stages)
    opts = TeacherOptions(feedback, stages, 0, run_dir=tmp, teacher_options=cfg.teacher_options)
    teacher = make_teacher("llm", opts)
    started = time.perf_counter()
    summary = run_curriculum(cfg, tmp, teacher=teacher)
    return cfg, summary, teacher.latency_s, time.perf_counter() - started


def _images(request) -> list[int]:
    counts = []
    for m in request.body["messages"]:
        parts = m["content"] if isinstance(m["content"], list) else []
        counts.append(sum(p.get("type") in ("image", "image_url") for p in parts))
    return counts


def _user_text(message) -> str:
    content = message["content"]
    if isinstance(content, str):
        return content
    return "".join(p.get("text", "") for p in content if p.get("type") == "text")


@pytest.fixture(scope="module")
def npb_run(tmp_path_factory):
    """One 3-stage N+P+B run over the OpenAI wire format, shared by the tests below."""
    tmp = tmp_path_factory.mktemp("npb") / "run"
    with pytest.MonkeyPatch.context() as mp, FakeLLMServer() as server:
        mp.setenv("OPENAI_API_KEY", SECRET)
        server.script(*(Reply(_answer(i), input_tokens=900, output_tokens=120) for i in range(3)))
        cfg, summary, llm_s, wall_s = _run(server, tmp, "openai", "npb", 3)
        requests = list(server.requests)
    return {"dir": tmp, "cfg": cfg, "summary": summary, "requests": requests,
            "llm_s": llm_s, "wall_s": wall_s}  # fmt: skip


def test_the_run_completes_with_the_teachers_arenas(npb_run):
    summary = npb_run["summary"]
    assert summary.status == "complete"
    assert [s.case for s in summary.stages] == GRIDS[:3]
    assert [s.source for s in summary.stages] == ["teacher"] * 3


def test_each_request_resends_the_growing_history_with_images_on_feedback_turns(npb_run):
    requests = npb_run["requests"]
    # the paper preset (the default) sends no system prompt
    assert [len(r.body["messages"]) for r in requests] == [1, 3, 5]
    for earlier, later in zip(requests, requests[1:], strict=False):
        assert later.body["messages"][: len(earlier.body["messages"])] == earlier.body["messages"]
    assert _images(requests[-1]) == [0, 0, 2, 0, 2]


def test_the_feedback_numbers_are_the_ones_in_summary_json(npb_run):
    on_disk = json.loads((npb_run["dir"] / "summary.json").read_text())
    for request, stage in zip(npb_run["requests"][1:], on_disk["stages"], strict=False):
        text = _user_text(request.body["messages"][-1])
        every = re.search(r"on each stage so far: (.*)$", text, flags=re.M).group(1)
        shown = dict(re.findall(r"(s\d+) (\d+\.\d{3})", every))
        assert shown == {c["name"]: f"{c['quality']:.3f}" for c in stage["metrics"]["train"]}
        mean = re.search(r"average quality over all stages: (\d+\.\d{3})", text).group(1)
        assert mean == f"{stage['metrics']['quality_mean']:.3f}"


def test_the_api_key_is_sent_but_never_written_to_the_run_directory(npb_run):
    assert npb_run["requests"][0].headers["authorization"] == f"Bearer {SECRET}"
    files = [p for p in npb_run["dir"].rglob("*") if p.is_file()]
    assert len(files) > 10
    leaks = [
        p for p in files if SECRET.encode() in p.read_bytes() or b"SECRET123" in p.read_bytes()
    ]
    assert leaks == []


def test_the_llm_takes_a_small_share_of_the_wall_time(npb_run):
    share = npb_run["llm_s"] / npb_run["wall_s"]
    print(
        f"\nLLM share of wall time: {npb_run['llm_s']:.3f} s of {npb_run['wall_s']:.2f} s "
        f"= {share:.2%}"
    )
    assert 0 < share < 0.5


def test_replaying_the_recorded_run_rebuilds_it_without_any_server(npb_run, tmp_path):
    replay = npb_run["cfg"].model_copy(
        update={"teacher": f"replay:{npb_run['dir']}", "teacher_options": {}}
    )
    summary = run_curriculum(replay, tmp_path / "replayed")
    recorded = npb_run["summary"]
    assert [s.case for s in summary.stages] == [s.case for s in recorded.stages]
    assert [s.metrics for s in summary.stages] == [s.metrics for s in recorded.stages]


def test_an_anthropic_np_run_sends_one_image_block_per_feedback(tmp_path, monkeypatch):
    monkeypatch.setenv("ANTHROPIC_API_KEY", SECRET)
    with FakeLLMServer() as server:
        server.script(*(Reply(_answer(i), thinking="hmm") for i in range(2)))
        _, summary, _, _ = _run(server, tmp_path / "run", "anthropic", "np", 2)
        last = server.requests[-1]
    assert summary.status == "complete"
    assert last.path == "/v1/messages" and any(SECRET in v for v in last.headers.values())
    assert _images(last) == [0, 0, 1]  # no system turn on the Anthropic wire
    text = _user_text(last.body["messages"][-1])
    quality = summary.stages[0].metrics.train[0].quality
    assert f"on each stage so far: s0 {quality:.3f}\n" in text


def test_an_anthropic_npbv_run_sends_the_validation_numbers_and_a_third_image(
    tmp_path, monkeypatch
):
    monkeypatch.setenv("ANTHROPIC_API_KEY", SECRET)
    with FakeLLMServer() as server:
        server.script(*(Reply(_answer(i)) for i in range(2)))
        _, summary, _, _ = _run(server, tmp_path / "run", "anthropic", "npbv", 2)
        first, last = server.requests[0], server.requests[-1]
    assert summary.status == "complete"
    assert "validation" in _user_text(first.body["messages"][0])
    assert _images(last) == [0, 0, 3]  # progression, behaviour, validation
    text = _user_text(last.body["messages"][-1])
    v = summary.stages[0].validation
    assert "## Validation (stages never trained on)" in text
    assert f"average quality over the validation stages: {v.quality_mean:.3f}" in text
    assert f"any of the {v.archive_size} policies in the population: " in text
    assert "All three images are attached" in text
