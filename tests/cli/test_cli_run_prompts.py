"""``currigen run --prompt`` over the fake server, with the real optimizer and real pictures:
what the model receives is the paper's text with nothing added, and every image is legible."""

from __future__ import annotations

import base64
import io
import json

import pytest
from click.testing import CliRunner

from currigen.cli.main import cli
from currigen.domains.navigation._plots import PROGRESSION_KEY
from currigen.domains.navigation.arena import load_builtin
from currigen.domains.navigation.arena._render import legend_labels, picture_key
from fake_llm import Reply

KEY_ENV = "CURRIGEN_TEST_KEY"
GRIDS = [a.grid for a in load_builtin("expert")]


def _answer(grid: str) -> str:
    return json.dumps({"grid": grid, "understood": "Read it.", "reasoning": "Next."})


def _run(fake, out, *extra, stages=3, evals=60):
    fake.script(*(Reply(_answer(g)) for g in GRIDS[:stages]))
    args = ["run", "--teacher", "llm", "--provider", "openai", "--model", "fake",
            "--base-url", fake.openai_base_url, "--api-key-env", KEY_ENV,
            "--stages", str(stages), "--evals", str(evals), "--seed", "3",
            "--quiet", "--no-report", "--out", str(out), *extra]  # fmt: skip
    return CliRunner().invoke(cli, args)


def user_turns(request) -> list[tuple[str, list[bytes]]]:
    """(text, PNG images) of every user turn of one recorded OpenAI request."""
    turns = []
    for message in request.body["messages"]:
        if message["role"] != "user":
            continue
        content = message["content"]
        if isinstance(content, str):
            turns.append((content, []))
            continue
        text = "".join(p["text"] for p in content if p["type"] == "text")
        urls = [p["image_url"]["url"] for p in content if p["type"] == "image_url"]
        turns.append((text, [base64.b64decode(u.split(",", 1)[1]) for u in urls]))
    return turns


@pytest.fixture(autouse=True)
def _key(monkeypatch):
    monkeypatch.setenv(KEY_ENV, "sk-test")


@pytest.mark.slow
def test_a_paper_run_sends_the_papers_text_and_pictures_with_complete_legends(fake_llm, tmp_path):
    from PIL import Image

    out = tmp_path / "run"
    result = _run(fake_llm, out, "--prompt", "paper", "--feedback", "npb")
    assert result.exit_code == 0, result.output
    assert len(fake_llm.requests) == 3
    turns = user_turns(fake_llm.requests[-1])
    assert "system" not in [m["role"] for m in fake_llm.requests[-1].body["messages"]]
    context, _ = turns[0]
    assert PROGRESSION_KEY in context and picture_key() in context
    assert "no part in the optimization" in context and "no code fences" in context
    for text, _ in turns:
        low = text.lower()
        for added in ("easy", "radius", "600 steps", "thin wall", " of 3", "3 arenas", "stage 2"):
            assert added not in low
    for panels, (text, images) in enumerate(turns[1:], start=1):
        assert "Both images are attached" in text
        progression, behaviour = (Image.open(io.BytesIO(png)) for png in images)
        legend = ", ".join(legend_labels(with_trajectories=True))
        assert behaviour.info["Description"] == f"legend: {legend}"
        assert behaviour.size[0] == 300 * min(panels, 4)  # one 300 px panel per arena
        assert progression.size == (720, 400)
    config = json.loads((out / "summary.json").read_text())["config"]
    assert config["teacher_options"]["prompt"] == "paper"
    entries = [json.loads(line) for line in (out / "transcript.jsonl").read_text().splitlines()]
    sent = [e for e in entries if e["images"]]
    for entry in sent:
        for path, size in zip(entry["images"], entry["image_sizes"], strict=True):
            png = (out / path).read_bytes()
            assert size["bytes"] == len(png)
            assert (size["width"], size["height"]) == Image.open(io.BytesIO(png)).size
    assert sorted(p.name for p in (out / "prompt").iterdir())[:3] == [
        "_grid.md",
        "_reminder.md",
        "_row_check.md",
    ]


@pytest.mark.slow
def test_image_size_caps_the_pictures_sent_and_is_recorded(fake_llm, tmp_path):
    from PIL import Image

    out = tmp_path / "run"
    result = _run(fake_llm, out, "--image-size", "640", "--feedback", "npb", stages=2)
    assert result.exit_code == 0, result.output
    _, images = user_turns(fake_llm.requests[-1])[-1]
    assert all(max(Image.open(io.BytesIO(png)).size) <= 640 for png in images)
    assert json.loads((out / "config.json").read_text())["image_size"] == 640


@pytest.mark.slow
def test_a_prompt_folder_of_ones_own_is_used_and_kept_with_the_run(fake_llm, tmp_path):
    mine = tmp_path / "mine"
    from currigen.teachers._presets import load_preset, save_preset

    save_preset(load_preset("paper"), mine)
    context = (mine / "context.md").read_text()
    (mine / "context.md").write_text(context.replace("# Designing", "# MY OWN: designing"))
    out = tmp_path / "run"
    result = _run(fake_llm, out, "--prompt", str(mine), "--feedback", "n", stages=1)
    assert result.exit_code == 0, result.output
    assert user_turns(fake_llm.requests[0])[0][0].startswith("# MY OWN: designing")
    assert json.loads((out / "config.json").read_text())["teacher_options"]["prompt"] == str(
        mine.resolve()
    )
    assert (out / "prompt/context.md").read_text() == (mine / "context.md").read_text()


def test_a_prompt_folder_missing_a_placeholder_fails_before_the_run_starts(fake_llm, tmp_path):
    from currigen.teachers._presets import load_preset, save_preset

    mine = tmp_path / "mine"
    save_preset(load_preset("paper"), mine)
    (mine / "feedback.md").write_text("no numbers at all\n")
    result = _run(fake_llm, tmp_path / "run", "--prompt", str(mine), stages=1)
    assert result.exit_code != 0
    assert str(mine / "feedback.md") in result.output and "{{ newest }}" in result.output
    assert "Traceback" not in result.output
    assert not (tmp_path / "run").exists() and fake_llm.requests == []


def test_prompt_is_refused_for_an_offline_teacher(tmp_path):
    args = ["run", "--teacher", "random", "--prompt", "guided", "--out", str(tmp_path / "r")]
    result = CliRunner().invoke(cli, args)
    assert result.exit_code == 2 and "teacher 'random' has no option 'prompt'" in result.output
    assert "--prompt sets option 'prompt'" in result.output


def test_run_help_for_the_manual_teacher_explains_the_loop_step_by_step():
    result = CliRunner().invoke(cli, ["run", "--teacher", "manual", "--help"])
    assert result.exit_code == 0
    text = result.output
    for step in ("1. Start the run", "2. currigen prints the first prompt", "3. ", "4. Copy",
                 "5. currigen checks the reply", "6. Repeat"):  # fmt: skip
        assert step in text
    assert "END" in text and "stage_01_prompt.md" in text and "currigen resume" in text
    plain = " ".join(CliRunner().invoke(cli, ["run", "--help"]).output.split())
    assert "1. Start the run" not in plain and "--teacher manual --help" in plain


@pytest.mark.slow
def test_a_manual_run_with_standard_input_closed_stops_at_once_naming_the_file(tmp_path):
    out = tmp_path / "run"
    args = ["run", "--teacher", "manual", "--stages", "1", "--evals", "20", "--quiet",
            "--no-report", "--out", str(out)]  # fmt: skip
    result = CliRunner().invoke(cli, args, input="")
    assert result.exit_code != 0
    assert "standard input is closed" in result.output
    assert str(out / "manual/stage_01_response.txt") in result.output
    assert "# Designing the stages of a curriculum" in result.output  # the prompt, printed
