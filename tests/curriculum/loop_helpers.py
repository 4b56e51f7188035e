"""Helpers for the loop tests: a teacher that proposes given texts and records its inputs."""

from __future__ import annotations

from currigen.curriculum import CaseProposal
from currigen.teachers import TeacherBase


class ScriptedTeacher(TeacherBase):
    """Proposes the given texts in order (revisions from ``revisions``) and records its inputs."""

    name = "scripted"

    def __init__(self, texts, revisions=()):
        super().__init__(seed=0)
        self.texts, self.revisions = list(texts), list(revisions)
        self.seen: list = []  # every context, feedback and rejection it was given

    def first_case(self, context):
        self.seen.append(context)
        return super().first_case(context)

    def next_case(self, feedback):
        self.seen.append(feedback)
        return super().next_case(feedback)

    def revise(self, rejection):
        self.seen.append(rejection)
        if not self.revisions:
            return None
        return CaseProposal(self.revisions.pop(0), "revised", "fixing it", self.name)

    def _propose(self, stage):
        return CaseProposal(self.texts[stage - 1], f"u{stage}", f"r{stage}", self.name)
