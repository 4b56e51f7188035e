"""The expert teacher: the domain's built-in hand-designed curriculum, in order.

It serves the cases the domain loads for ``"builtin:expert"``, exactly as the file teacher
serves a file. Navigation's (``arena/data/expert.txt``) are open field, single barrier, offset
barriers, U-trap, corridor, zigzag, hidden room, maze; each adds one navigation skill, and the
reasoning of each proposal says which. The order is fixed; the feedback is only read back in
``understood``.
"""

from __future__ import annotations

from currigen.curriculum import CaseProposal, TeacherError, TeacherOptions
from currigen.teachers._base import TeacherBase

# Why each arena comes where it does (keyed by the arena names in arena/data/expert.txt).
EXPERT_REASONS: dict[str, str] = {
    "open_field": "No walls: the policy first has to learn to turn toward the target and drive "
    "to it, the skill every later arena builds on.",
    "single_barrier": "One wall between start and target, open at both ends: the direct line "
    "is blocked, so the policy must learn to go around an obstacle.",
    "offset_barriers": "Two walls with gaps on opposite sides: going around once is not enough, "
    "the policy must alternate sides, left then right.",
    "u_trap": "A cup whose mouth faces the start with the target behind it: heading straight at "
    "the target leads into a dead end, so the policy must learn to back out and detour.",
    "corridor": "The target sits at the end of a one-cell corridor entered from the side: the "
    "policy must line up with a narrow opening and drive through without touching the walls.",
    "zigzag": "Four alternating barriers: a chain of U-turns, so the detour skill must repeat "
    "with the target far behind several walls.",
    "hidden_room": "The target is in a room whose only door faces away from the start: the "
    "policy must circle the room and enter from the far side.",
    "maze": "Several turns and a deceptive dead end near the target: it combines everything "
    "before it, and rewards policies that follow walls instead of the straight line.",
}


def expert_cases(domain) -> list:
    """The domain's expert curriculum (``builtin:expert``), in order.

    Raises:
        TeacherError: the domain has none.
    """
    try:
        return list(domain.load_cases(ExpertTeacher.SPEC))
    except (OSError, ValueError, LookupError) as exc:
        raise TeacherError(
            f"the {domain.name!r} domain has no expert curriculum ({ExpertTeacher.SPEC}: "
            f"{exc}); use file:PATH for a fixed curriculum there"
        ) from exc


def expert_reason(case, stage: int) -> tuple[str, str]:
    """``(label, why)`` of the expert curriculum's case ``stage``: its name (``#stage`` if it
    has none) and why it comes where it does."""
    label = getattr(case, "name", "") or f"#{stage}"
    return label, EXPERT_REASONS.get(label, f"Case {label} of the expert curriculum.")


class ExpertTeacher(TeacherBase):
    """Serves the domain's expert cases in their fixed order."""

    name = "expert"

    #: The case set the domain is asked for.
    SPEC = "builtin:expert"

    def __init__(self, *, seed: int = 0):
        super().__init__(seed=seed)
        self._cases: list | None = None

    def _load(self) -> list:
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
        case = cases[stage - 1]
        label, why = expert_reason(case, stage)
        return CaseProposal(
            case_text=self.context.domain.case_text(case),
            understood=self._understood(),
            reasoning=f"Stage {stage} ({label}). {why}",
            source=self.name,
        )

    def _understood(self) -> str:
        fb = self.feedback
        if fb is None:
            return "No stage has run yet; the curriculum starts with the easiest arena."
        return (
            f"After stage {fb.stage} the best policy ends {fb.quality_mean:.3f} m from the target "
            f"on average and {fb.newest_quality:.3f} m on the newest arena; the fixed order "
            "continues regardless."
        )


def make(argument: str | None, options: TeacherOptions) -> ExpertTeacher:
    """Registry factory for ``expert``."""
    return ExpertTeacher(seed=options.seed)
