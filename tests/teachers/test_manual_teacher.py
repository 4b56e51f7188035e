"""The manual teacher: prompts printed and written to files, replies pasted or saved."""

from __future__ import annotations

import io
import json
import threading
import time
from pathlib import Path

import pytest
from llm_fakes import GRIDS, answer, fast_plugin, with_short_rows

from currigen.curriculum import RunConfig, TeacherError, run_curriculum
from currigen.teachers.manual import FileAnswerer, ManualTeacher


class _Person(threading.Thread):
    """Answers each prompt file that appears, in order, by writing its response file.

    With ``out`` (the answerer's terminal), a prompt is answered only once the instructions
    naming it were printed, as a person would; answering as soon as the file appears races
    the answerer, which then finds the reply already saved and prints no instructions.
    """

    def __init__(self, folder: Path, replies: list[str], out: io.StringIO | None = None):
        super().__init__(daemon=True)
        self.folder, self.replies, self.done = folder, list(replies), threading.Event()
        self.out = out
        self.seen: list[str] = []

    def run(self):
        deadline = time.monotonic() + 10
        while self.replies and time.monotonic() < deadline and not self.done.is_set():
            for prompt in sorted(self.folder.glob("*_prompt.md")) if self.folder.exists() else []:
                response = prompt.with_name(prompt.name.replace("_prompt.md", "_response.txt"))
                if self.out is not None and str(prompt) not in self.out.getvalue():
                    continue
                if prompt.name not in self.seen and not response.exists():
                    self.seen.append(prompt.name)
                    tmp = response.with_suffix(".tmp")
                    tmp.write_text(self.replies.pop(0))
                    tmp.rename(response)
            time.sleep(0.01)


def _teacher(folder: Path, out=None, timeout_s=5.0, stdin=None, prompt="paper"):
    answerer = FileAnswerer(folder, stdin=stdin, out=out or io.StringIO(), timeout_s=timeout_s,
                            poll_s=0.01)  # fmt: skip
    return ManualTeacher(answerer, run_dir=folder.parent, source="manual", prompt=prompt)


def _config(stages=3):
    return RunConfig(teacher="manual", feedback="npb", stages=stages, evaluations=10, seed=2)


@pytest.mark.parametrize("prompt", ["paper", "guided"])
def test_a_manual_run_writes_prompts_and_images_and_reads_response_files(tmp_path, prompt):
    run = tmp_path / "run"
    out = io.StringIO()
    person = _Person(run / "manual", [answer(g) for g in GRIDS[:3]], out)
    person.start()
    summary = run_curriculum(_config(), run, plugin=fast_plugin(),
                             teacher=_teacher(run / "manual", out, prompt=prompt))  # fmt: skip
    person.done.set()
    assert [s.case for s in summary.stages] == GRIDS[:3]
    assert [s.source for s in summary.stages] == ["teacher"] * 3
    names = sorted(p.name for p in (run / "manual").iterdir())
    assert "stage_01_prompt.md" in names and "stage_03_response.txt" in names
    assert "stage_02_image_1_progression.png" in names
    assert "stage_02_image_2_behaviour.png" in names
    first = (run / "manual/stage_01_prompt.md").read_text()
    if prompt == "guided":  # chat windows have no system prompt, so it goes first
        assert first.startswith("You design training curricula")
    else:  # the paper's authors sent none
        assert first.startswith("# Designing the stages of a curriculum")
    assert str(run / "manual/stage_02_prompt.md") in out.getvalue()
    assert "stage_02_image_2_behaviour.png" in out.getvalue()


def test_a_correction_gets_its_own_prompt_file(tmp_path):
    run = tmp_path / "run"
    person = _Person(run / "manual", [answer(with_short_rows(GRIDS[0], 1)), answer(GRIDS[0])])
    person.start()
    summary = run_curriculum(_config(stages=1), run, plugin=fast_plugin(),
                             teacher=_teacher(run / "manual"))  # fmt: skip
    person.done.set()
    repair = (run / "manual/stage_01_try_2_prompt.md").read_text()
    assert "row 1 has 14 characters" in repair
    assert summary.stages[0].case == GRIDS[0]


def _pretty(grid: str) -> str:
    """A reply as a chat window shows it: indented JSON with a blank line inside."""
    text = json.dumps({"grid": grid, "understood": "Read it.", "reasoning": "Next."}, indent=2)
    return text.replace('"understood"', '\n  "understood"')


def test_a_pasted_reply_keeps_its_blank_lines_and_ends_at_a_line_holding_only_END(tmp_path):
    stdin = tmp_path / "stdin.txt"
    stdin.write_text("\n" + _pretty(GRIDS[0]) + "\nEND\nthe next reply\n")
    with stdin.open() as handle:
        answerer = FileAnswerer(tmp_path / "manual", stdin=handle, out=io.StringIO(),
                                timeout_s=2, poll_s=0.01)  # fmt: skip
        assert answerer._read_pasted() == _pretty(GRIDS[0]) + "\n"
        assert answerer._read_pasted() == "the next reply\n"  # ended by the end of input
        assert answerer._read_pasted() is None


def _stdin_run(tmp_path, replies: str, stages: int = 3, timeout_s: float = 3600.0):
    run, out = tmp_path / "run", io.StringIO()
    teacher = _teacher(run / "manual", out, timeout_s=timeout_s, stdin=io.StringIO(replies))
    return run, out, lambda: run_curriculum(_config(stages), run, plugin=fast_plugin(),
                                            teacher=teacher)  # fmt: skip


def test_a_whole_run_can_be_answered_by_pasting_replies(tmp_path):
    replies = "".join(f"{_pretty(g)}\nEND\n" for g in GRIDS[:3])
    run, out, go = _stdin_run(tmp_path, replies)
    summary = go()
    assert [s.case for s in summary.stages] == GRIDS[:3]
    assert (run / "manual/stage_02_response.txt").read_text() == _pretty(GRIDS[1]) + "\n"


def test_every_prompt_is_printed_in_full_and_written_to_its_file(tmp_path):
    run, out, go = _stdin_run(tmp_path, "".join(f"{answer(g)}\nEND\n" for g in GRIDS[:2]), 2)
    go()
    shown = out.getvalue()
    for name in ("stage_01_prompt.md", "stage_02_prompt.md"):
        text = (run / "manual" / name).read_text().rstrip()
        assert text in shown
        assert str(run / "manual" / name) in shown
    assert "Send the model this prompt" in shown and "END" in shown


def test_the_images_are_listed_by_path_in_the_order_to_attach_them(tmp_path):
    run, out, go = _stdin_run(tmp_path, "".join(f"{answer(g)}\nEND\n" for g in GRIDS[:2]), 2)
    go()
    shown = out.getvalue()
    first = shown.index(f"1. {run / 'manual/stage_02_image_1_progression.png'}")
    second = shown.index(f"2. {run / 'manual/stage_02_image_2_behaviour.png'}")
    assert shown.index("Attach these images") < first < second


def test_the_terminal_says_why_a_correction_is_asked_for(tmp_path):
    replies = f"{answer(with_short_rows(GRIDS[0], 4))}\nEND\n{answer(GRIDS[0])}\nEND\n"
    run, out, go = _stdin_run(tmp_path, replies, stages=1)
    summary = go()
    shown = out.getvalue()
    why = shown[shown.index("correction 1") :]
    assert "not accepted, because" in why
    assert "row 4 has 14 characters" in why.split("Send the model this correction")[0]
    assert (run / "manual/stage_01_try_2_prompt.md").exists()
    assert summary.stages[0].case == GRIDS[0]


@pytest.mark.timeout(60)  # waiting for the 1-hour timeout would fail here
def test_with_standard_input_closed_the_run_stops_at_once_and_names_the_file(tmp_path):
    run, out, go = _stdin_run(tmp_path, "", timeout_s=3600.0)
    with pytest.raises(TeacherError, match="standard input is closed") as error:
        go()
    assert str(run / "manual/stage_01_response.txt") in str(error.value)
    assert f"currigen resume {run}" in str(error.value)
    assert (run / "manual/stage_01_prompt.md").exists()  # the prompt is there to copy


@pytest.mark.timeout(60)
def test_after_the_last_pasted_reply_a_closed_input_stops_at_the_next_request(tmp_path):
    run, out, go = _stdin_run(tmp_path, f"{answer(GRIDS[0])}\n", timeout_s=3600.0)
    with pytest.raises(TeacherError, match="stage 2 can be pasted"):
        go()
    assert (run / "manual/stage_01_response.txt").exists()


@pytest.mark.timeout(60)
def test_replies_saved_after_a_stop_are_used_at_once_when_the_run_continues(tmp_path):
    run, out, go = _stdin_run(tmp_path, "", stages=2)
    with pytest.raises(TeacherError, match="standard input is closed"):
        go()
    for stage, grid in enumerate(GRIDS[:2], start=1):
        (run / f"manual/stage_{stage:02d}_response.txt").write_text(answer(grid))
    out = io.StringIO()
    teacher = _teacher(run / "manual", out, timeout_s=3600.0, stdin=io.StringIO(""))
    summary = run_curriculum(_config(2), run, plugin=fast_plugin(), teacher=teacher)
    assert [s.case for s in summary.stages] == GRIDS[:2]
    assert out.getvalue().count("using the saved reply") == 2


@pytest.mark.timeout(60)
def test_the_factory_reads_a_missing_standard_input_as_closed(tmp_path, monkeypatch):
    from currigen.curriculum import TeacherOptions
    from currigen.teachers.manual import make

    monkeypatch.setattr("sys.stdin", None)
    options = TeacherOptions(feedback="n", n_stages=1, seed=0, run_dir=tmp_path / "run")
    teacher = make(None, options)
    assert teacher.answerer.stdin is not None and teacher.answerer.stdin.read() == ""


def test_no_response_within_the_timeout_says_where_to_save_it(tmp_path):
    run = tmp_path / "run"
    with pytest.raises(TeacherError, match="stage_01_response.txt"):
        run_curriculum(_config(stages=1), run, plugin=fast_plugin(),
                       teacher=_teacher(run / "manual", timeout_s=0.1))  # fmt: skip
