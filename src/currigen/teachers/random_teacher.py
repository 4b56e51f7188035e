"""The random teacher: fresh valid cases from the domain's generator, blind to feedback.

For navigation the generator is :func:`currigen.domains.navigation.arena.random_arena` (wall runs
of random number,
length and orientation, random start and target, always solvable). Each case comes from a
generator derived from the seed and the stage alone, so a curriculum is reproducible.
"""

from __future__ import annotations

from currigen.curriculum import CaseProposal, TeacherOptions, case_name
from currigen.teachers._base import TeacherBase


class RandomTeacher(TeacherBase):
    """Draws each case at random; ignores the feedback."""

    name = "random"

    def _propose(self, stage: int) -> CaseProposal:
        assert self.context is not None
        domain = self.context.domain
        case = domain.random_case(self.rng(stage), name=case_name(stage - 1))
        return CaseProposal(
            case_text=domain.case_text(case),
            understood="The random teacher does not read the feedback.",
            reasoning=(
                f"Case {stage} of {self.context.n_stages} is drawn at random by the "
                f"{domain.name} generator from a seed-derived stream, independent of results."
            ),
            source=self.name,
        )


def make(argument: str | None, options: TeacherOptions) -> RandomTeacher:
    """Registry factory for ``random``."""
    return RandomTeacher(seed=options.seed)
