"""The replay teacher (``replay:RUN_DIR_OR_TRANSCRIPT``): a recorded conversation, played back.

It answers every request with the next assistant message of a run's ``transcript.jsonl``, in
order, corrections included, and never calls an API. With the same run configuration the loop
then rebuilds the same curriculum: the same answers are rejected and revised the same way. A
recording of ``llm-static`` is played back as a static curriculum. Before each answer it checks
that the recording answered the same kind of message; a run that takes another path (say, fewer
repair tries) stops with an error instead of pairing answers with the wrong questions.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from currigen.curriculum import (
    CaseProposal,
    StageFeedback,
    TeacherError,
    TeacherHistory,
    TeacherOptions,
)
from currigen.llm import Message
from currigen.teachers._chat import Answer, ChatTeacher, Turn
from currigen.teachers.llm_static import StaticLLMTeacher


@dataclass(frozen=True)
class RecordedAnswer:
    """One recorded assistant message and the kind of user message it answered (or None)."""

    text: str
    answered: str | None


def read_recording(spec: str | Path) -> tuple[list[RecordedAnswer], bool, Path]:
    """The assistant answers of a run directory or transcript file.

    Returns:
        The answers in order, whether the recording is of a static teacher, and the file read.

    Raises:
        TeacherError: no transcript there, or it holds no answers.
    """
    path = Path(spec)
    if path.is_dir():
        path = path / "transcript.jsonl"
    if not path.is_file():
        raise TeacherError(
            f"replay: {path} does not exist; give a run directory (with transcript.jsonl) or a "
            "transcript file, e.g. replay:runs/llm-npb-0"
        )
    answers: list[RecordedAnswer] = []
    previous: str | None = None
    static = False
    first_user = True
    for line in path.read_text(encoding="utf-8").splitlines():
        try:
            entry = json.loads(line)
            role, kind, text = entry["role"], entry["kind"], entry["text"]
        except (json.JSONDecodeError, KeyError, TypeError):
            break  # a torn last line of a crashed run
        if role == "user":
            static = static or (first_user and kind == "static")
            first_user = False
            previous = kind
        elif role == "assistant":
            answers.append(RecordedAnswer(text, previous))
            previous = None
    if not answers:
        raise TeacherError(f"replay: {path} records no assistant answers to play back")
    return answers, static, path


class RecordingAnswerer:
    """Plays back recorded answers in order."""

    def __init__(self, answers: Sequence[RecordedAnswer], source: Path):
        self.answers = list(answers)
        self.source = source
        self.position = 0

    def answer(self, system: str, messages: Sequence[Message], *, turn: Turn) -> Answer:
        i = self.position
        if i >= len(self.answers):
            raise TeacherError(
                f"replay: the recording {self.source} has {len(self.answers)} answers and all "
                f"were used; stage {turn.stage} asked for one more ({turn.kind}). Replay needs "
                "the same configuration as the recorded run (stages, repair tries)"
            )
        recorded = self.answers[i]
        if recorded.answered is not None and recorded.answered != turn.kind:
            raise TeacherError(
                f"replay: this run left the recorded path at answer {i + 1}: the recording "
                f"answered a {recorded.answered!r} message there, this run sent a {turn.kind!r} "
                f"message (stage {turn.stage}). Use the recorded run's configuration"
            )
        self.position += 1
        return Answer(recorded.text)


class _Resumable:
    """On resume, skip the recorded answers that the restored conversation already holds."""

    def restore(self, history: TeacherHistory) -> None:
        super().restore(history)  # type: ignore[misc]
        used = sum(m.role == "assistant" for m in self.messages)  # type: ignore[attr-defined]
        self.answerer.position = used  # type: ignore[attr-defined]


class ReplayTeacher(_Resumable, ChatTeacher):
    """Plays back an interactive recording; also serves it in batch administration."""

    name = "replay"
    needs_feedback = False

    def next_case(self, feedback: StageFeedback | None) -> CaseProposal:
        if feedback is not None:
            return super().next_case(feedback)
        # Batch administration: no feedback exists, so ask for the next recorded case plainly.
        self.stage += 1
        noun = self._book().d.case_noun
        text = f"Design the next {noun} (number {self.stage}); there is no feedback this time."
        return self._ask(text, (), Turn(self.stage, "feedback"), 0)


class StaticReplayTeacher(_Resumable, StaticLLMTeacher):
    """Plays back a recording of ``llm-static``."""

    name = "replay"


def make(argument: str | None, options: TeacherOptions) -> ChatTeacher:
    """Registry factory for ``replay:RUN_DIR_OR_TRANSCRIPT``."""
    if not argument:
        raise TeacherError("replay needs the recording: write it as replay:RUN_DIR")
    answers, static, path = read_recording(argument)
    answerer = RecordingAnswerer(answers, path)
    cls = StaticReplayTeacher if static else ReplayTeacher
    return cls(answerer, run_dir=options.run_dir, source="replay")


def check(argument: str) -> None:
    """Registry check of ``replay:PATH``: the recording must be readable."""
    try:
        read_recording(Path(argument))
    except (OSError, UnicodeDecodeError) as exc:
        raise TeacherError(f"replay: cannot read the recording in {argument} ({exc})") from None
