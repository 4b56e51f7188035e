"""Arenas as the cases of the curriculum loop: text, checks, repair, generators, pictures."""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence

import numpy as np

from currigen.curriculum import (
    CaseError,
    CaseProblem,
    DomainDescription,
    ExpertCase,
    QualityScale,
    StageFeedback,
)
from currigen.domains.navigation import _expert
from currigen.domains.navigation._prompt_texts import PROMPT_TEXTS
from currigen.domains.navigation.arena import (
    ARENA_KINDS,
    AnyArena,
    Arena,
    ArenaError,
    generate_arena,
    held_out_reason,
    is_segment_text,
    minimal_repair,
    mutate_arena,
    parse_arena,
    random_arena,
    render_arenas,
    resolve_arenas,
)
from currigen.domains.navigation.arena._coarse import coarse_cells

# The thresholds design §1 gives the teacher: below 0.1 m is optimal, below 0.3 m is solid.
QUALITY_SCALE = QualityScale(unit="metres", optimal_below=0.1, solid_below=0.3)

_EXAMPLE = (
    "eeeeeeeeeeeeeee|eeeeeeeeeeeeeee|eeeeeeeeeeteeee|eeeeeeeeeeeeeee|eeeeeeeeeeeeeee|"
    "eeeeeeeeeeeeeee|eeeeeeeeeeeeeee|eeeewwwwwwwweee|eeeeeeeeeeeeeee|eeeeeeeeeeeeeee|"
    "eeeeeeeeeeeeeee|eeeeeeeeeeeeeee|eeseeeeeeeeeeee|eeeeeeeeeeeeeee|eeeeeeeeeeeeeee"
)

_DESCRIPTION = DomainDescription(
    name="navigation",
    case_key="grid",
    case_noun="arena",
    task=(
        "A small two-wheeled robot (a disc of radius 0.02 m) must drive from its start to a "
        "target inside a 1 m x 1 m arena within 600 steps of 0.1 s, at most 0.01 m per step. "
        "It senses five distance rays, the distance to the target and the angle to it, and its "
        "policy is an evolved formula. It always starts facing right. The goal is a policy that "
        "also reaches targets in arenas it never saw during training; those arenas are never "
        "shown."
    ),
    quality=(
        "Quality is the best policy's final distance to the target after 600 steps, in metres "
        "(lower is better)."
    ),
    scale=QUALITY_SCALE,
    case_format=(
        "A grid of 15 rows by 15 columns written as one string, with the rows joined by '|' "
        "and row 0 at the top. Each cell is one letter: 's' start, 't' target, 'w' wall, "
        "'e' empty. Each cell is 1/15 m wide."
    ),
    constraints=(
        "exactly 15 rows, each of exactly 15 cells",
        "only the letters s, t, w and e",
        "exactly one 's' and exactly one 't'",
        "a path of non-wall cells, moving up, down, left or right, must join 's' to 't'; check "
        "it with a 4-connected flood fill from 's' before answering",
        "do not draw an outer frame of walls: the arena border is always a wall already",
    ),
    advice=(
        "vary the positions of start and target from stage to stage",
        "a run of 'w' cells in a row or column becomes one thin wall; a lone 'w' is a short wall",
    ),
    example=_EXAMPLE,
    texts=PROMPT_TEXTS,
)


def _problem(p) -> CaseProblem:
    if p.row is None:
        location = None
    elif p.col is None:
        location = f"row {p.row}"
    else:
        location = f"row {p.row}, column {p.col}"
    return CaseProblem(code=p.code, message=p.message, location=location)


class NavigationDomain:
    """The navigation case format for the loop (cases are grid
    :class:`currigen.domains.navigation.arena.Arena` values or, read from files such as
    ``builtin:jgea-train``, :class:`~currigen.domains.navigation.arena.SegmentArena` ones)."""

    name = "navigation"
    case_key = "grid"

    def __init__(self, cell_size: float | None = None) -> None:
        # The side of a grid cell the teacher is told: 1/15 m (the paper's 1 m arena) unless
        # a jgea profile reads grids at JGEA's cell side (0.1 m by default: 1.5 m arenas).
        self.cell_size = cell_size

    def describe(self) -> DomainDescription:
        if self.cell_size is None:
            return _DESCRIPTION
        side = f"{15 * self.cell_size:g} m"
        return dataclasses.replace(
            _DESCRIPTION,
            task=_DESCRIPTION.task.replace("a 1 m x 1 m arena", f"a {side} x {side} arena"),
            case_format=_DESCRIPTION.case_format.replace(
                "Each cell is 1/15 m wide.", f"Each cell is {self.cell_size:g} m wide."
            ),
        )

    def parse_case(self, text: str, *, name: str) -> AnyArena:
        # A teacher is asked for grids, but run records also hold arenas of segments served
        # from files, and they must read back.
        try:
            return parse_arena(text, name=name)
        except ArenaError as exc:
            raise CaseError([_problem(p) for p in exc.problems]) from exc

    def case_text(self, case: AnyArena) -> str:
        return case.text

    def repair_case(self, text: str, *, name: str) -> tuple[Arena, tuple[str, ...]]:
        if is_segment_text(text):
            # Repair edits grid cells; a bad arena of segments has no cells to edit, and turning
            # its text into some grid would keep nothing of what was meant.
            try:
                parse_arena(text, name=name)
            except ArenaError as exc:
                raise CaseError([_problem(p) for p in exc.problems]) from exc
        arena, changes = minimal_repair(text, name=name)
        return arena, tuple(changes)

    def random_case(self, rng: np.random.Generator, *, name: str) -> Arena:
        return random_arena(rng, name=name)

    def mutate_case(self, case: AnyArena, rng: np.random.Generator, *, name: str) -> Arena:
        if not isinstance(case, Arena):
            raise CaseError(
                [
                    CaseProblem(
                        code="not_a_grid",
                        message=f"arena {case.name!r} is an arena of segments; only grids "
                        "can be mutated",
                    )
                ]
            )
        return mutate_arena(case, rng, name=name)

    # CaseGenerator: structured motifs for adaptive teachers -------------------------------
    def case_kinds(self) -> tuple[str, ...]:
        return ARENA_KINDS

    def generate_case(
        self, rng: np.random.Generator, *, name: str, kind: str, difficulty: float
    ) -> Arena:
        return generate_arena(rng, kind=kind, difficulty=difficulty, name=name)

    def validation_cases(self, *, seed: int, n: int) -> list[Arena]:
        """``n`` arenas cycling through every kind, at difficulties spread over [0.2, 0.9].

        Drawn from ``seed`` alone (never from the held-out test arenas), so the bag is the same
        in every run with that seed and on resume.
        """
        rng = np.random.default_rng(np.random.SeedSequence(int(seed), spawn_key=(0x7A11D,)))
        levels = np.linspace(0.2, 0.9, max(1, -(-n // len(ARENA_KINDS))))
        cases = []
        for i in range(n):
            kind = ARENA_KINDS[i % len(ARENA_KINDS)]
            level = float(levels[i // len(ARENA_KINDS)])
            cases.append(generate_arena(rng, kind=kind, difficulty=level, name=f"v{i}_{kind}"))
        return cases

    def case_kind(self, case: Arena) -> str | None:
        """The kind in a validation arena's name (``v<i>_<kind>``, as
        :meth:`validation_cases` names them); None for any other arena."""
        head, _, kind = (case.name or "").partition("_")
        return kind if head[:1] == "v" and head[1:].isdigit() and kind in ARENA_KINDS else None

    def case_distance(self, a: AnyArena, b: AnyArena) -> float:
        """Half where start and target are (cells apart, 0 when both coincide, 1 from 14 cells
        of combined offset), half how the walls differ (1 - Jaccard index of the wall cells).
        An arena of segments is seen as 15 x 15 cells over its extent (``arena/_coarse.py``)."""
        (sa, ta, wa), (sb, tb, wb) = coarse_cells(a), coarse_cells(b)
        moved = abs(sa[0] - sb[0]) + abs(sa[1] - sb[1]) + abs(ta[0] - tb[0]) + abs(ta[1] - tb[1])
        union = np.logical_or(wa, wb).sum()
        shared = np.logical_and(wa, wb).sum()
        walls = 1.0 - shared / union if union else 0.0
        return 0.5 * min(1.0, moved / 14) + 0.5 * float(walls)

    # ExpertCurriculum: the hand-designed curriculum of the expert teacher ---------------------
    def expert_curriculum(self) -> list[ExpertCase]:
        return _expert.expert_curriculum()

    def expert_understood(self, feedback: StageFeedback | None) -> str:
        return _expert.expert_understood(feedback)

    def load_cases(self, spec: str) -> list[AnyArena]:
        return resolve_arenas(spec)

    def held_out_reason(self, spec: str) -> str | None:
        """Why a teacher must not serve the cases of ``spec`` (a test set), or None."""
        return held_out_reason(spec)

    def render_cases(
        self, cases: Sequence[AnyArena], *, titles: Sequence[str] | None = None
    ) -> bytes:
        return render_arenas(list(cases), titles=list(titles) if titles else None)
