"""The conversation shared by every teacher that talks to a language model.

``llm``, ``llm-static``, ``manual`` and ``replay`` hold the same conversation (design §1: one per
run, history kept) and differ only in who answers: an API provider, a person with a chat window,
or a recording. :class:`ChatTeacher` owns the conversation, the prompts, the transcript and the
parsing; an :class:`Answerer` only turns the conversation into the next assistant text.
"""

from __future__ import annotations

import json
import logging
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Protocol

from currigen.curriculum import (
    CaseProblem,
    CaseProposal,
    CaseRejection,
    MessageKind,
    StageFeedback,
    TeacherContext,
    TeacherError,
    TeacherHistory,
    Usage,
)
from currigen.llm import ImagePart, Message
from currigen.teachers._parse import ParsedResponse, parse_response
from currigen.teachers._presets import (
    DEFAULT_PRESET,
    PromptError,
    PromptPreset,
    load_preset,
    save_preset,
)
from currigen.teachers._prompts import PromptBook, describe_problems, row_separator

logger = logging.getLogger("currigen.teachers")

_CUT_OFF = frozenset({"length", "max_tokens"})

PROMPT_SNAPSHOT = "prompt"
"""Folder of the run directory holding the templates the conversation was rendered from."""


@dataclass(frozen=True)
class Turn:
    """What is being asked, for answerers that name files or check a recording.

    Attributes:
        stage: The stage whose case is asked for (1-based).
        kind: The user message's kind (``context``, ``feedback``, ``repair``, ``static``).
        attempt: 1 for the first request of this case, 2 for the first correction, ...
        image_labels: One label per attached image, in order (``progression``, ...).
        reason: Why a correction is asked for (the problems, one per line); empty otherwise.
    """

    stage: int
    kind: MessageKind
    attempt: int = 1
    image_labels: tuple[str, ...] = ()
    reason: str = ""


@dataclass(frozen=True)
class Answer:
    """One assistant reply.

    Attributes:
        text: The reply text as it goes into the conversation.
        usage: Tokens and cost (zero when nothing was paid for).
        latency_s: Seconds the answerer took, retries included.
        finish_reason: Why the model stopped (``"max_tokens"``, ``"length"``...), if known.
        problems: Problems found before parsing (e.g. a reply too long to read).
        thinking: The model's extended-thinking text, kept in the transcript (never sent back).
    """

    text: str
    usage: Usage = Usage()
    latency_s: float = 0.0
    problems: tuple[CaseProblem, ...] = ()
    finish_reason: str | None = None
    thinking: str | None = None


class Answerer(Protocol):
    """Produces the assistant's next reply to a conversation that ends with a user turn."""

    def answer(self, system: str, messages: Sequence[Message], *, turn: Turn) -> Answer: ...


class ChatTeacher:
    """A teacher that holds one conversation with an :class:`Answerer`.

    Args:
        answerer: Who writes the assistant turns.
        run_dir: The run directory, to read recorded images back on resume.
        source: ``CaseProposal.source`` of its proposals.
        prompt: The prompt preset, or its name or folder (``paper`` by default).

    Raises:
        TeacherError: the preset cannot render the messages this teacher sends.
    """

    name = "chat"
    needs_feedback = True
    logs_transcript = True
    templates: tuple[str, ...] = ("system", "context", "feedback", "repair")
    """The preset's templates this teacher renders (checked when it is built)."""
    candidates: int = 1
    """Cases asked for in every answer (the hybrid teacher asks for several)."""

    def __init__(
        self,
        answerer: Answerer,
        *,
        run_dir: Path | None = None,
        source: str = "llm",
        prompt: PromptPreset | str = DEFAULT_PRESET,
    ):
        self.answerer = answerer
        self.run_dir = run_dir
        self.source = source
        self.preset = self._checked(prompt)
        self.context: TeacherContext | None = None
        self.book: PromptBook | None = None
        self.system = ""
        self.messages: list[Message] = []
        self.answers: list[Answer] = []
        self.stage = 0

    @property
    def latency_s(self) -> float:
        """Total seconds spent waiting for answers in this process."""
        return sum(a.latency_s for a in self.answers)

    # protocol -----------------------------------------------------------------------------
    def first_case(self, context: TeacherContext) -> CaseProposal:
        self._start(context)
        self._record(0, "system", "context", self.system)
        self.stage = 1
        return self._ask(self._book().context(), (), Turn(1, "context"), transcript_stage=0)

    def next_case(self, feedback: StageFeedback | None) -> CaseProposal:
        book = self._book()
        if feedback is None:
            raise TeacherError(
                f"the {self.name!r} teacher answers stage feedback, so it cannot design a batch "
                "curriculum; use llm-static for a curriculum designed in one request"
            )
        try:
            text, images = book.feedback(feedback)
        except ValueError as exc:
            raise TeacherError(str(exc)) from exc
        self.stage = feedback.stage + 1
        turn = Turn(self.stage, "feedback", 1, tuple(label for label, _ in images))
        return self._ask(text, tuple(png for _, png in images), turn, feedback.stage)

    def revise(self, rejection: CaseRejection) -> CaseProposal | None:
        text = self._book().repair(rejection)
        turn = Turn(
            rejection.stage, "repair", rejection.attempt + 1, reason=rejection_reason(rejection)
        )
        return self._ask(text, (), turn, rejection.stage - 1)

    def restore(self, history: TeacherHistory) -> None:
        snapshot = self._snapshot_dir()
        if snapshot is not None and snapshot.is_dir():
            # The templates the conversation began with, whatever the package holds now.
            self.preset = self._checked(str(snapshot), name=self.preset.name)
        self._start(history.context, snapshot=False)
        self.stage = len(history.proposals)
        self.messages = self._replayed(history)
        opening = next(
            (e.text for e in history.transcript if e.kind == "context" and e.role == "user"), None
        )
        if opening is not None and opening != self._book().context():
            # A run from before the snapshot existed, or one whose snapshot was removed.
            logger.warning(
                "this run's conversation began with other prompt templates than the %r preset "
                "it continues with (no %s/ folder in the run directory)",
                self.preset.name,
                PROMPT_SNAPSHOT,
            )

    # conversation -------------------------------------------------------------------------
    def _checked(self, prompt: PromptPreset | str, *, name: str | None = None) -> PromptPreset:
        try:
            preset = load_preset(prompt) if isinstance(prompt, str) else prompt
            preset.check(self.templates)
        except PromptError as exc:
            raise TeacherError(f"the {self.name!r} teacher cannot use its prompts: {exc}") from exc
        if name is not None:
            preset = PromptPreset(name, preset.sources, preset.description, preset.domains)
        return preset

    def _snapshot_dir(self) -> Path | None:
        return None if self.run_dir is None else Path(self.run_dir) / PROMPT_SNAPSHOT

    def _start(self, context: TeacherContext, *, snapshot: bool = True) -> None:
        try:
            self.preset.check(self.templates, domain=context.description.name)
        except PromptError as exc:
            raise TeacherError(f"the {self.name!r} teacher cannot use its prompts: {exc}") from exc
        folder = self._snapshot_dir()
        if snapshot and folder is not None:
            save_preset(self.preset, folder)
        self.context = context
        self.book = PromptBook(
            context.description,
            n_stages=context.n_stages,
            feedback=context.feedback,
            preset=self.preset,
            candidates=self.candidates,
        )
        self.system = self.book.system()
        self.messages = []

    def _book(self) -> PromptBook:
        if self.book is None:
            raise TeacherError(
                f"{self.name}: first_case(context) (or restore(history)) must come first"
            )
        return self.book

    def _record(
        self, stage: int, role, kind, text: str, images=(), usage=None, attempt=1, thinking=None
    ):
        assert self.context is not None
        # Only a reply with thinking passes it, so a transcript log without the keyword works.
        extra = {} if thinking is None else {"thinking": thinking}
        self.context.transcript.append(
            stage=stage,
            role=role,
            kind=kind,
            text=text,
            images=tuple(images),
            usage=usage,
            attempt=attempt,
            **extra,
        )

    def _exchange(
        self, text: str, images: tuple[bytes, ...], turn: Turn, transcript_stage: int
    ) -> Answer:
        """Send one user turn, record both turns, and return the answer."""
        message = Message("user", text, tuple(ImagePart(png) for png in images))
        self._record(transcript_stage, "user", turn.kind, text, images, attempt=turn.attempt)
        self.messages.append(message)
        try:
            answer = self.answerer.answer(self.system, list(self.messages), turn=turn)
        except BaseException:
            # Keep the conversation answerable: a retry must not see two user turns in a row.
            self.messages.pop()
            raise
        self.messages.append(Message("assistant", answer.text))
        self.answers.append(answer)
        assert self.context is not None
        self.context.replies.teacher_replied(turn.stage, answer.usage, answer.latency_s)
        self._record(
            transcript_stage,
            "assistant",
            "response",
            answer.text,
            usage=answer.usage,
            attempt=turn.attempt,
            thinking=answer.thinking,
        )
        return answer

    def _ask(
        self, text: str, images: tuple[bytes, ...], turn: Turn, transcript_stage: int
    ) -> CaseProposal:
        answer = self._exchange(text, images, turn, transcript_stage)
        return self._proposal(answer, self._parse(answer))

    def _parse(self, answer: Answer) -> ParsedResponse:
        assert self.context is not None
        if answer.problems:
            return ParsedResponse("", "", "", answer.problems)
        d = self.context.description
        parsed = parse_response(answer.text, case_key=d.case_key, separator=row_separator(d))
        if answer.finish_reason in _CUT_OFF and parsed.problems:
            # The model cannot fix this one; the person running the experiment can.
            logger.warning(
                "the reply stopped at the output-token limit (finish=%s); raise max_tokens",
                answer.finish_reason,
            )
        return parsed

    def _proposal(self, answer: Answer, parsed: ParsedResponse) -> CaseProposal:
        return CaseProposal(
            case_text=parsed.case_text,
            understood=parsed.understood,
            reasoning=parsed.reasoning,
            source=self.source,
            attempts=1,
            raw=answer.text,
            problems=parsed.problems,
            usage=answer.usage,
        )

    # resume -------------------------------------------------------------------------------
    def _replayed(self, history: TeacherHistory) -> list[Message]:
        """The conversation as it stood after the last recorded answer."""
        messages: list[Message] = []
        for entry in history.transcript:
            if entry.role == "system":
                self.system = entry.text
                continue
            images = tuple(ImagePart(self._image(p)) for p in entry.images)
            if messages and messages[-1].role == entry.role:
                # Two turns of one role (a log from another teacher); a chat API needs one.
                last = messages.pop()
                merged = Message(entry.role, f"{last.text}\n\n{entry.text}", last.images + images)
                messages.append(merged)
            else:
                messages.append(Message(entry.role, entry.text, images))
        while messages and messages[-1].role == "user":
            messages.pop()
        if not messages and history.proposals:
            messages = self._rebuilt(history)
        return messages

    def _rebuilt(self, history: TeacherHistory) -> list[Message]:
        """Without a recorded conversation: re-create it from the proposals and feedback."""
        book, d = self._book(), history.context.description
        messages = [Message("user", book.context())]
        for i, proposal in enumerate(history.proposals):
            if i > 0:
                text, images = book.feedback(history.feedbacks[i - 1])
                messages.append(Message("user", text, tuple(ImagePart(p) for _, p in images)))
            obj = {
                d.case_key: proposal.case_text,
                "understood": proposal.understood,
                "reasoning": proposal.reasoning,
            }
            messages.append(Message("assistant", json.dumps(obj, indent=2)))
        return messages

    def _image(self, relative: str) -> bytes:
        if self.run_dir is None:
            raise TeacherError(
                f"cannot resume the conversation: it refers to the image {relative} but the "
                "teacher was built without the run directory (TeacherOptions.run_dir)"
            )
        path = Path(self.run_dir) / relative
        try:
            return path.read_bytes()
        except OSError as exc:
            raise TeacherError(
                f"cannot resume the conversation: the image {path} it sent is missing ({exc}); "
                "restore the run directory's images/ folder"
            ) from exc


def rejection_reason(rejection: CaseRejection) -> str:
    """The problems of a rejected proposal, one per line (for a person relaying messages)."""
    return "\n".join(describe_problems(rejection.problems))
