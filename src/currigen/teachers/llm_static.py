"""The static LLM teacher (``llm-static``): the whole curriculum in one request, no feedback.

This is the paper's *Static* baseline. The model gets the task, the quality scale and the case
format and answers with ``{"cases": [...]}``, one object per stage in curriculum order. The
teacher then serves the cases one by one. A case the loop rejects goes back to the model in a
repair turn for that case alone; if the list itself could not be read, the repair turn asks for
the whole list again.
"""

from __future__ import annotations

from currigen.curriculum import (
    CaseProblem,
    CaseProposal,
    CaseRejection,
    StageFeedback,
    TeacherContext,
    TeacherHistory,
    TeacherOptions,
    Usage,
)
from currigen.teachers._chat import Answer, Answerer, ChatTeacher, Turn, rejection_reason
from currigen.teachers._chat_options import LLMOptions
from currigen.teachers._parse import ParsedResponse, parse_case_list
from currigen.teachers._prompts import case_name, row_separator
from currigen.teachers.llm import ProviderAnswerer, build_provider


class StaticLLMTeacher(ChatTeacher):
    """Asks once for all cases, then serves them in order."""

    name = "llm-static"
    needs_feedback = False
    templates = ("system", "static", "repair")

    def __init__(
        self, answerer: Answerer, *, run_dir=None, source: str = "llm-static", prompt="paper"
    ):
        super().__init__(answerer, run_dir=run_dir, source=source, prompt=prompt)
        self._entries: list[ParsedResponse] = []
        self._list_problems: tuple[CaseProblem, ...] = ()

    def first_case(self, context: TeacherContext) -> CaseProposal:
        self._start(context)
        self._record(0, "system", "context", self.system)
        self.stage = 1
        answer = self._exchange(self._book().static(), (), Turn(1, "static"), 0)
        self._read_list(answer)
        return self._serve(1, answer)

    def next_case(self, feedback: StageFeedback | None) -> CaseProposal:
        # The static baseline never reads feedback, by design (paper §4).
        self._book()
        self.stage += 1
        return self._serve(self.stage, None)

    def revise(self, rejection: CaseRejection) -> CaseProposal | None:
        book, k = self._book(), rejection.stage
        turn = Turn(k, "repair", rejection.attempt + 1, reason=rejection_reason(rejection))
        if self._list_problems:
            text = book.repair(rejection, target="list")
            answer = self._exchange(text, (), turn, k - 1)
            self._read_list(answer)
            return self._serve(k, answer)
        text = book.repair(rejection, target="list_entry")
        answer = self._exchange(text, (), turn, k - 1)
        parsed = self._parse(answer)
        if not parsed.problems and k - 1 < len(self._entries):
            # A later revision of the same case starts from this one.
            self._entries[k - 1] = parsed
        return self._proposal(answer, parsed)

    def restore(self, history: TeacherHistory) -> None:
        super().restore(history)
        # The list is the last readable one the model sent (a whole-list repair replaces it).
        for message in self.messages:
            if message.role == "assistant":
                entries, problems = self._list_of(message.text)
                if not problems:
                    self._entries, self._list_problems = entries, ()

    # helpers ------------------------------------------------------------------------------
    def _list_of(self, text: str) -> tuple[list[ParsedResponse], tuple[CaseProblem, ...]]:
        assert self.context is not None
        d = self.context.description
        return parse_case_list(text, case_key=d.case_key, separator=row_separator(d))

    def _read_list(self, answer: Answer) -> None:
        if answer.problems:
            self._entries, self._list_problems = [], answer.problems
        else:
            self._entries, self._list_problems = self._list_of(answer.text)

    def _serve(self, stage: int, answer: Answer | None) -> CaseProposal:
        book = self._book()
        if self._list_problems:
            parsed = ParsedResponse("", "", "", self._list_problems)
        elif stage - 1 < len(self._entries):
            parsed = self._entries[stage - 1]
        else:
            n = len(self._entries)
            parsed = ParsedResponse(
                "",
                "",
                "",
                (
                    CaseProblem(
                        "missing-case",
                        f"the list holds {n} {book.d.case_noun}s, so "
                        f"{case_name(stage - 1)} (number {stage} of {book.n_stages}) is "
                        f"missing; write it",
                    ),
                ),
            )
        served = answer or Answer("", Usage())
        proposal = self._proposal(served, parsed)
        if answer is None:
            # Only the request that produced the list carries its text and its cost.
            proposal = CaseProposal(
                parsed.case_text,
                parsed.understood,
                parsed.reasoning,
                self.source,
                raw=None,
                problems=parsed.problems,
            )
        return proposal


def make(argument: str | None, options: TeacherOptions) -> StaticLLMTeacher:
    """Registry factory for ``llm-static``."""
    provider, settings = build_provider(options, "llm-static")
    answerer = ProviderAnswerer(provider, settings)
    return StaticLLMTeacher(
        answerer, run_dir=options.run_dir, prompt=LLMOptions.of(options, "llm-static").prompt
    )
