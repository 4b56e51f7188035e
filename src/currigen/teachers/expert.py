"""The expert teacher: the domain's built-in hand-designed curriculum, in order.

It serves the cases of the domain's :class:`~currigen.curriculum.ExpertCurriculum`, exactly as
the file teacher serves a file; the reasoning of each proposal is the domain's reason for that
case, and ``understood`` is the domain's reading of the feedback. The order is fixed.
"""

from __future__ import annotations

from currigen.curriculum import (
    CaseProposal,
    ExpertCase,
    ExpertCurriculum,
    TeacherError,
    TeacherOptions,
)
from currigen.teachers._base import TeacherBase


def expert_cases(domain) -> list[ExpertCase]:
    """The domain's expert curriculum (:class:`currigen.curriculum.ExpertCurriculum`), in order.

    Raises:
        TeacherError: the domain has none.
    """
    cases = list(domain.expert_curriculum()) if isinstance(domain, ExpertCurriculum) else []
    if not cases:
        raise TeacherError(
            f"the {domain.name!r} domain has no expert curriculum (it does not implement "
            "ExpertCurriculum); use file:PATH for a fixed curriculum there"
        )
    return cases


class ExpertTeacher(TeacherBase):
    """Serves the domain's expert cases in their fixed order."""

    name = "expert"

    def __init__(self, *, seed: int = 0):
        super().__init__(seed=seed)
        self._cases: list[ExpertCase] | None = None

    def _load(self) -> list[ExpertCase]:
        assert self.context is not None
        if self._cases is None:
            self._cases = expert_cases(self.context.domain)
        return self._cases

    def _propose(self, stage: int) -> CaseProposal:
        assert self.context is not None
        cases = self._load()
        if self.context.n_stages > len(cases):
            raise TeacherError(
                f"the expert curriculum has {len(cases)} cases but the run has "
                f"{self.context.n_stages} stages; run with --stages {len(cases)} or fewer"
            )
        expert = cases[stage - 1]
        return CaseProposal(
            case_text=self.context.domain.case_text(expert.case),
            understood=self.context.domain.expert_understood(self.feedback),
            reasoning=f"Stage {stage} ({expert.label}). {expert.reason}",
            source=self.name,
        )


def make(argument: str | None, options: TeacherOptions) -> ExpertTeacher:
    """Registry factory for ``expert``."""
    return ExpertTeacher(seed=options.seed)
