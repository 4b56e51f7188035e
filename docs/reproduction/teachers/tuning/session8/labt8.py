"""Lab variants of the eighth session (never read builtin:test)."""
from __future__ import annotations

from currigen.teachers.procedural import ProceduralTeacher


def _expert_proposal(teacher: ProceduralTeacher, stage: int, where: str):
    """The expert curriculum's case ``stage``, proposed by ``teacher``."""
    case = list(teacher.context.domain.load_cases("builtin:expert"))[stage - 1]
    return teacher._proposal(
        case,
        f"The {where} stages follow the expert curriculum.",
        f"Stage {stage}: the expert curriculum's arena {case.name}.",
    )


class ExpertPrefix(ProceduralTeacher):
    """The expert curriculum's first ``prefix`` arenas in its order, then v2's screened picks.

    The idea: the expert curriculum leaves archives with better generalists (archive-best on the
    lab and foreign sets), v2 picks bags whose s* generalizes better; so let the expert build the
    archive's base and v2 choose the rest of the bag, which also decides s*.
    """

    def __init__(self, *, prefix: int = 4, **kw):
        super().__init__(**kw)
        self.prefix = prefix

    def _propose(self, stage: int):
        if stage <= self.prefix:
            return _expert_proposal(self, stage, "first")
        return super()._propose(stage)


def prefix(seed, **kw):
    return ExpertPrefix(seed=seed, **kw)


class ExpertSuffix(ProceduralTeacher):
    """v2's screened picks first, then the expert curriculum's last ``suffix`` arenas (its
    cases n-suffix+1 .. n, in order): the test of whether the expert's later arenas are what
    makes its archives general."""

    def __init__(self, *, suffix: int = 4, **kw):
        super().__init__(**kw)
        self.suffix = suffix

    def _propose(self, stage: int):
        n = self.context.n_stages
        if stage > n - self.suffix:
            return _expert_proposal(self, stage, "last")
        return super()._propose(stage)


def suffix(seed, **kw):
    return ExpertSuffix(seed=seed, **kw)
