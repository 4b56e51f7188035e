"""The hybrid teacher (``hybrid``): the LLM proposes K candidates, the screen picks one.

One conversation with a chat model, as for ``llm`` (same providers, prompt presets, feedback
modalities and repair turns), except that every answer holds a list of K candidate cases
(``--candidates K``, default 4), the shape of ``llm-static``'s answer::

    {"cases": [{"grid": "...", "understood": "...", "reasoning": "..."}, ...]}

Every candidate the domain accepts is scored on the live archive by the procedural teacher's
screen (:mod:`currigen.teachers._screen`: regret, learnability, novelty against the bag, and
relevance to the teacher's own validation bag), and the best one becomes the next case. Before
the first stage no policy exists yet, so the first usable candidate is taken. The next feedback
message tells the model which candidate was used and why, with the screen's numbers for every
candidate, so the model can learn what the optimizer finds learnable.

An answer with no usable candidate goes back as a repair turn for the whole list. Candidates
that cannot be used are named in the next message. The screen's numbers come from a
deterministic probe, so a resumed run (which replays the recorded answers) picks the same
candidates.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
from pydantic import Field

from currigen.curriculum import (
    CaseError,
    CaseGenerator,
    CaseProblem,
    CaseProposal,
    CaseRejection,
    StageFeedback,
    TeacherContext,
    TeacherError,
    TeacherHistory,
    TeacherOptions,
)
from currigen.teachers._chat import Answer, Answerer, ChatTeacher, Turn
from currigen.teachers._chat_options import LLMOptions
from currigen.teachers._parse import ParsedResponse, parse_case_list
from currigen.teachers._prompts import case_name, quality, row_separator
from currigen.teachers._screen import Candidate, Screen, ScreenWeights
from currigen.teachers.llm import ProviderAnswerer, build_provider

DEFAULT_CANDIDATES = 4


@dataclass(frozen=True)
class _Entry:
    number: int  # 1-based position in the model's list
    parsed: ParsedResponse
    case: object | None
    problem: str | None


class HybridTeacher(ChatTeacher):
    """Asks the model for K candidates per case and screens them on the live archive.

    Args:
        answerer: Who writes the assistant turns (a provider, a person, a recording).
        candidates: Candidates asked for in every answer (K >= 2).
        seed: Teacher seed (its validation bag derives from it).
        validation_size: Cases in the teacher's validation bag (0: relevance off).
        weights: How the screen's scores combine.
        run_dir, source, prompt: As for :class:`~currigen.teachers._chat.ChatTeacher`.
    """

    name = "hybrid"
    needs_feedback = True

    def __init__(
        self,
        answerer: Answerer,
        *,
        candidates: int = DEFAULT_CANDIDATES,
        seed: int = 0,
        validation_size: int = 24,
        weights: ScreenWeights | None = None,
        run_dir=None,
        source: str = "hybrid",
        prompt="paper",
    ):
        if candidates < 2:
            raise TeacherError(
                f"the hybrid teacher needs at least 2 candidates per answer, got {candidates}; "
                "use --teacher llm for one case per answer"
            )
        self.candidates = int(candidates)
        super().__init__(answerer, run_dir=run_dir, source=source, prompt=prompt)
        self.seed, self.validation_size = int(seed), int(validation_size)
        self.weights = weights or ScreenWeights()
        self.scoring_time_s = 0.0
        self._screen_note: dict | None = None
        self._feedback: StageFeedback | None = None
        self._validation: list | None = None

    # protocol -----------------------------------------------------------------------------
    def first_case(self, context: TeacherContext) -> CaseProposal:
        self._start(context)
        self._record(0, "system", "context", self.system)
        self.stage = 1
        answer = self._exchange(self._book().context(), (), Turn(1, "context"), 0)
        return self._choose(answer, None, 1)

    def next_case(self, feedback: StageFeedback | None) -> CaseProposal:
        book = self._book()
        if feedback is None:
            raise TeacherError(
                "the 'hybrid' teacher screens its candidates on the live archive, so it cannot "
                "design a batch curriculum; use llm-static for a curriculum in one request"
            )
        try:
            text, images = book.feedback(feedback, screen=self._screen_note)
        except ValueError as exc:
            raise TeacherError(str(exc)) from exc
        self._feedback = feedback
        self.stage = feedback.stage + 1
        turn = Turn(self.stage, "feedback", 1, tuple(label for label, _ in images))
        answer = self._exchange(text, tuple(png for _, png in images), turn, feedback.stage)
        return self._choose(answer, feedback, self.stage)

    def revise(self, rejection: CaseRejection) -> CaseProposal | None:
        # Only a list without a single usable candidate reaches the loop's repair.
        text = self._book().repair(rejection, target="list")
        turn = Turn(rejection.stage, "repair", rejection.attempt + 1)
        answer = self._exchange(text, (), turn, rejection.stage - 1)
        feedback = self._feedback if rejection.stage > 1 else None
        return self._choose(answer, feedback, rejection.stage)

    def restore(self, history: TeacherHistory) -> None:
        super().restore(history)
        self._screen_note = None
        if history.proposals:
            # The screen's record of the last pick, kept in its case.json (proposal notes).
            self._screen_note = dict(history.proposals[-1].notes).get("screen")

    # choosing -----------------------------------------------------------------------------
    def _entries(self, answer: Answer) -> tuple[list[_Entry], tuple[CaseProblem, ...]]:
        assert self.context is not None
        if answer.problems:
            return [], answer.problems
        d = self.context.description
        parsed, problems = parse_case_list(
            answer.text, case_key=d.case_key, separator=row_separator(d)
        )
        if problems:
            return [], problems
        entries = []
        for i, p in enumerate(parsed[: self.candidates], start=1):
            if p.problems:
                entries.append(_Entry(i, p, None, "; ".join(x.message for x in p.problems)))
                continue
            try:
                case = self.context.domain.parse_case(p.case_text, name=case_name(self.stage - 1))
            except CaseError as exc:
                entries.append(_Entry(i, p, None, "; ".join(x.message for x in exc.problems)))
                continue
            entries.append(_Entry(i, p, case, None))
        return entries, ()

    def _choose(self, answer: Answer, feedback: StageFeedback | None, stage: int) -> CaseProposal:
        entries, problems = self._entries(answer)
        usable = [e for e in entries if e.case is not None]
        if not usable:
            if not problems:
                problems = tuple(
                    CaseProblem("no-usable-candidate", f"candidate {e.number}: {e.problem}")
                    for e in entries
                ) or (CaseProblem("no-candidates", "the 'cases' list is empty"),)
            return CaseProposal(
                "", "", "", self.source, raw=answer.text, problems=problems, usage=answer.usage
            )
        if feedback is None or feedback.probe is None:
            chosen, note = usable[0], self._first_note(entries, stage, usable[0])
        else:
            started = time.perf_counter()
            chosen, note = self._screened(entries, usable, feedback, stage)
            self.scoring_time_s += time.perf_counter() - started
        self._screen_note = note
        domain = self.context.domain
        return CaseProposal(
            case_text=domain.case_text(chosen.case),
            understood=chosen.parsed.understood,
            reasoning=f"{chosen.parsed.reasoning} [{_summary(note)}]",
            source=self.source,
            raw=answer.text,
            usage=answer.usage,
            notes={"screen": note},
        )

    def _first_note(self, entries: list[_Entry], stage: int, chosen: _Entry) -> dict:
        rows = [
            {"number": e.number, "usable": e.case is not None, "problem": e.problem or ""}
            for e in entries
        ]
        return {
            "name": case_name(stage - 1),
            "count": len(entries),
            "used": chosen.number,
            "first": True,
            "elites": 0,
            "rows": rows,
            "reason": "",
        }

    def _screened(self, entries, usable, feedback: StageFeedback, stage: int):
        domain = self.context.domain
        bag = [
            domain.parse_case(t, name=n)
            for t, n in zip(feedback.case_texts, feedback.case_names, strict=True)
        ]
        validation = self._validation_bag()
        screen = Screen(
            probe=feedback.probe,
            bag=bag,
            validation=validation,
            validation_kinds=[None] * len(validation),
            scale=self.context.description.scale,
            weights=self.weights,
            distance=domain.case_distance if isinstance(domain, CaseGenerator) else None,
        )
        scored = screen.score([Candidate(e.case, f"candidate {e.number}", None) for e in usable])
        pick = screen.pick(scored)
        chosen = usable[scored.index(pick)]
        by_number = {e.number: s for e, s in zip(usable, scored, strict=True)}
        k = len(screen.bag_sig)
        rows = []
        for e in entries:
            s = by_number.get(e.number)
            row = {"number": e.number, "usable": s is not None, "problem": e.problem or ""}
            if s is not None:
                row.update(
                    star=quality(s.star),
                    elite=quality(s.elite_best),
                    solid=int(round(s.solid_share * k)),
                    score=f"{s.score:.2f}",
                )
            rows.append(row)
        note = {
            "name": case_name(stage - 1),
            "count": len(entries),
            "used": chosen.number,
            "first": False,
            "elites": k,
            "rows": rows,
            "reason": _reason(pick, screen),
        }
        return chosen, note

    def _validation_bag(self) -> list:
        if self._validation is None:
            domain = self.context.domain
            self._validation = []
            if self.validation_size > 0 and isinstance(domain, CaseGenerator):
                stream = np.random.SeedSequence(self.seed, spawn_key=(0x5A1,))
                seed = int(stream.generate_state(1)[0])
                self._validation = list(domain.validation_cases(seed=seed, n=self.validation_size))
        return self._validation


def _summary(note: dict) -> str:
    """The pick in a few words, appended to the chosen candidate's reasoning."""
    if note["first"]:
        return f"candidate {note['used']} of {note['count']}: the first usable one (no policy yet)"
    return f"candidate {note['used']} of {note['count']}, picked by the screen: {note['reason']}"


def _reason(pick, screen: Screen) -> str:
    """Why the screen used this candidate, in one sentence for the model."""
    solid = f"{screen.scale.solid_below:g}"
    if pick.solved:
        return (
            "the best policy already solves every usable candidate, so I took the one with the "
            f"highest score ({pick.score:.2f})"
        )
    learn = (
        f"{pick.elite_best:.3f} for the best of the others, so the skill is within reach"
        if pick.elite_best < screen.scale.solid_below
        else f"no policy gets below {solid} yet, but it is the closest to being learnable"
    )
    return (
        f"it had the highest score ({pick.score:.2f}); the best policy does not solve it yet "
        f"({pick.star:.3f}), against {learn}."
    )


class HybridOptions(LLMOptions):
    """Options of the hybrid teacher: those of an LLM teacher, and the candidates per answer."""

    candidates: int = Field(
        DEFAULT_CANDIDATES,
        ge=2,
        le=16,
        description="cases the LLM proposes per answer, screened on the live archive",
    )

    def cases_per_answer(self) -> int:
        return self.candidates


def make(argument: str | None, options: TeacherOptions) -> HybridTeacher:
    """Registry factory for ``hybrid``."""
    own = HybridOptions.of(options, "hybrid")
    provider, settings = build_provider(options, "hybrid")
    return HybridTeacher(
        ProviderAnswerer(provider, settings),
        candidates=own.candidates,
        seed=options.seed,
        run_dir=options.run_dir,
        prompt=own.prompt,
    )
