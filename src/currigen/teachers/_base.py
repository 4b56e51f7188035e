"""A tiny base class with the defaults most teachers want."""

from __future__ import annotations

import numpy as np

from currigen.curriculum._protocols import (
    CaseProposal,
    CaseRejection,
    StageFeedback,
    TeacherContext,
    TeacherError,
    TeacherHistory,
)
from currigen.curriculum._seeding import teacher_rng


class TeacherBase:
    """Defaults: no revision, nothing to restore, the loop writes the transcript.

    Subclasses implement ``_propose(stage)``: the proposal for stage ``stage`` (1-based). The
    context and the latest feedback are in ``self.context`` and ``self.feedback``. Randomness
    comes from :meth:`rng`, derived from the seed and the stage alone, so a resumed teacher
    proposes exactly what an uninterrupted one would, without saving any state.
    """

    name: str = "base"
    needs_feedback: bool = False
    logs_transcript: bool = False

    def __init__(self, *, seed: int = 0):
        self.seed = int(seed)
        self.context: TeacherContext | None = None
        self.feedback: StageFeedback | None = None
        self.stage = 0

    def first_case(self, context: TeacherContext) -> CaseProposal:
        self.context = context
        self.stage = 1
        return self._propose(1)

    def next_case(self, feedback: StageFeedback | None) -> CaseProposal:
        if self.context is None:
            raise TeacherError(
                f"{self.name}: next_case() was called before first_case(); "
                "call first_case(context) (or restore(history)) first"
            )
        if feedback is None and self.needs_feedback:
            raise TeacherError(
                f"the {self.name!r} teacher adapts to stage feedback, so it cannot design a "
                "batch curriculum; use a fixed curriculum (expert, random, file:PATH, replay:DIR)"
            )
        self.feedback = feedback
        self.stage += 1
        return self._propose(self.stage)

    def revise(self, rejection: CaseRejection) -> CaseProposal | None:
        return None

    def restore(self, history: TeacherHistory) -> None:
        self.context = history.context
        self.stage = len(history.proposals)
        self.feedback = history.feedbacks[-1] if history.feedbacks else None

    def rng(self, stage: int) -> np.random.Generator:
        """The generator for ``stage``'s proposal (independent of call history)."""
        return teacher_rng(self.seed, stage)

    def _propose(self, stage: int) -> CaseProposal:
        raise NotImplementedError
