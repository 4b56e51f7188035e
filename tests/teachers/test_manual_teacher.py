"""The manual teacher through its file interface: prompt files out, response files in."""

from __future__ import annotations

import io
import threading
import time
from pathlib import Path

import pytest
from llm_fakes import GRIDS, answer, fast_plugin, with_short_rows

from currigen.curriculum import RunConfig, TeacherError, run_curriculum
from currigen.teachers.manual import FileAnswerer, ManualTeacher


class _Person(threading.Thread):
    """Answers each prompt file that appears, in order, by writing its response file."""

    def __init__(self, folder: Path, replies: list[str]):
        super().__init__(daemon=True)
        self.folder, self.replies, self.done = folder, list(replies), threading.Event()
        self.seen: list[str] = []

    def run(self):
        deadline = time.monotonic() + 10
        while self.replies and time.monotonic() < deadline and not self.done.is_set():
            for prompt in sorted(self.folder.glob("*_prompt.md")) if self.folder.exists() else []:
                response = prompt.with_name(prompt.name.replace("_prompt.md", "_response.txt"))
                if prompt.name not in self.seen and not response.exists():
                    self.seen.append(prompt.name)
                    tmp = response.with_suffix(".tmp")
                    tmp.write_text(self.replies.pop(0))
                    tmp.rename(response)
            time.sleep(0.01)


def _teacher(folder: Path, out=None, timeout_s=5.0):
    answerer = FileAnswerer(folder, stdin=None, out=out or io.StringIO(), timeout_s=timeout_s,
                            poll_s=0.01)  # fmt: skip
    return ManualTeacher(answerer, run_dir=folder.parent, source="manual")


def _config(stages=3):
    return RunConfig(teacher="manual", feedback="npb", stages=stages, evaluations=10, seed=2)


def test_a_manual_run_writes_prompts_and_images_and_reads_response_files(tmp_path):
    run = tmp_path / "run"
    out = io.StringIO()
    person = _Person(run / "manual", [answer(g) for g in GRIDS[:3]])
    person.start()
    summary = run_curriculum(_config(), run, plugin=fast_plugin(),
                             teacher=_teacher(run / "manual", out))  # fmt: skip
    person.done.set()
    assert [s.case for s in summary.stages] == GRIDS[:3]
    assert [s.source for s in summary.stages] == ["teacher"] * 3
    names = sorted(p.name for p in (run / "manual").iterdir())
    assert "stage_01_prompt.md" in names and "stage_03_response.txt" in names
    assert "stage_02_image_1_progression.png" in names
    assert "stage_02_image_2_behaviour.png" in names
    first = (run / "manual/stage_01_prompt.md").read_text()
    assert first.startswith("You design training curricula")  # the role goes first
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


def test_a_response_pasted_on_stdin_ends_at_the_first_empty_line(tmp_path):
    stdin = tmp_path / "stdin.txt"
    stdin.write_text("\n" + answer(GRIDS[0]) + "\n\nignored trailing text\n")
    with stdin.open() as handle:
        answerer = FileAnswerer(tmp_path / "manual", stdin=handle, out=io.StringIO(),
                                timeout_s=2, poll_s=0.01)  # fmt: skip
        assert answerer._read_pasted() == answer(GRIDS[0]) + "\n"


def test_no_response_within_the_timeout_says_where_to_save_it(tmp_path):
    run = tmp_path / "run"
    with pytest.raises(TeacherError, match="stage_01_response.txt"):
        run_curriculum(_config(stages=1), run, plugin=fast_plugin(),
                       teacher=_teacher(run / "manual", timeout_s=0.1))  # fmt: skip
