"""Navigation's hand-designed curriculum: the expert arenas, why each comes where it does, and
how the expert teacher reads the feedback (:class:`currigen.curriculum.ExpertCurriculum`).

The arenas (``arena/data/expert.txt``) are open field, single barrier, offset barriers, U-trap,
corridor, zigzag, hidden room, maze; each adds one navigation skill.
"""

from __future__ import annotations

from currigen.curriculum import ExpertCase, StageFeedback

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


def expert_curriculum() -> list[ExpertCase]:
    """The expert arenas in order, each with its name and why it comes where it does."""
    from currigen.domains.navigation.arena import load_builtin

    arenas = load_builtin("expert")
    return [ExpertCase(a, a.name, EXPERT_REASONS[a.name]) for a in arenas]


def expert_understood(feedback: StageFeedback | None) -> str:
    """The expert teacher's reading of the feedback: the distances it sees, and that the
    fixed order goes on regardless."""
    if feedback is None:
        return "No stage has run yet; the curriculum starts with the easiest arena."
    return (
        f"After stage {feedback.stage} the best policy ends {feedback.quality_mean:.3f} m from "
        f"the target on average and {feedback.newest_quality:.3f} m on the newest arena; the "
        "fixed order continues regardless."
    )
