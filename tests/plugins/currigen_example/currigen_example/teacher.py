"""The ``stepping-stones`` teacher: the domain's example case, then one mutation per stage.

It works for any domain, because it only uses the domain's own example and its mutation.
"""

from currigen.curriculum import CaseProposal, TeacherOptions
from currigen.teachers import TeacherBase, TeacherPlugin


class SteppingStones(TeacherBase):
    """Case 1 is the domain's example; case k is a mutant of case k - 1."""

    name = "stepping-stones"

    def _propose(self, stage: int) -> CaseProposal:
        domain = self.context.domain
        case = domain.parse_case(self.context.description.example, name="example")
        for k in range(2, stage + 1):
            case = domain.mutate_case(case, self.rng(k), name=f"step{k}")
        return CaseProposal(
            case_text=domain.case_text(case),
            understood="This teacher does not read the feedback.",
            reasoning=f"Step {stage}: one small change away from the previous case.",
            source=self.name,
        )


def make(argument: str | None, options: TeacherOptions) -> SteppingStones:
    return SteppingStones(seed=options.seed)


TEACHER = TeacherPlugin(
    factory=make,
    summary="the domain's example case, then one small mutation per stage",
)
