"""The procedural teacher (v2): screen many candidate cases on the live archive, pick one.

An offline curriculum designer that needs no LLM. After every stage it builds a pool of
candidate cases, scores each by how the current policies do on it, and proposes the winner.
It reads only what the domain-agnostic contract gives a teacher: the stage feedback, the probe
of the live archive (s* and the top-k elites) and the domain's own generators. It never sees
the held-out test cases.

**Candidates.** Fresh cases of every kind the domain can draw, at difficulties spread evenly
over ``[0, 1]`` (for navigation: barriers, U-traps, corridors, rooms, mazes, ...), plus edits of
the training cases that s* does worst on. The best few are then edited again and screened once
more, ACCEL's edit-and-replay (Parker-Holder et al., 2022, "Evolving Curricula with
Regret-Based Environment Design").

**Scores.** For candidate c, let q* be s*'s quality on c and q_1..q_k those of the top-k elites
(lower is better; the domain's scale says what is "optimal" and "solid"):

- *regret* ``q* - min_i q_i``: some elite already does better than s*, so the skill exists in
  the archive and training can spread it; the positive-value-loss proxy of Prioritized Level
  Replay (Jiang et al., 2021);
- *learnability* ``4 p (1 - p)`` with p the share of solid elites, largest when half of the
  population copes; the learnability score of SFL (Rutherford et al., 2024, "No Regrets:
  Investigating and Improving Regret Approximations for Curriculum Discovery"), taken over the
  archive instead of over rollouts of one policy;
- *novelty*: half the mean absolute difference between the elites' qualities on c and on the
  most similar case already in the bag (a case the archive answers like an existing one teaches
  nothing new: novelty search over the archive's responses, in the spirit of Lehman and
  Stanley, 2011), half the domain's own distance to the nearest bag case (for navigation: how
  far start and target moved and how the walls differ). A candidate closer than 0.2 to a bag
  case is a near-copy and is set aside, which keeps start and target varying from stage to
  stage;
- *relevance*: the rank correlation, over the elites, between quality on c and mean quality on
  the teacher's own *validation bag*, cases drawn by the domain from a seed of the teacher's
  (never the test cases, and excluded from every candidate pool). A case on which the elites
  that generalize also do well steers the optimizer toward them;
- *gap*: s*'s mean quality on the validation cases of c's kind: kinds the policy does not yet
  handle get priority.

Candidates that s* already solves (quality below the domain's "optimal" threshold) and
near-copies of a bag case are set aside unless nothing else is left. The score is a weighted
sum (:class:`ScreenWeights`); the winner is the highest, ties going to the earliest
candidate. Every random choice comes from a generator derived from the seed and the stage,
and the probe is deterministic, so a run and its resume make the same choices. The reasoning
of every proposal is one paragraph listing the pool, the winner's numbers and the runners-up.

**Options** (``procedural:KEY=VALUE,...``): the pool sizes ``n_fresh``, ``n_edits`` and
``n_replay``, ``validation_size`` (0 switches relevance and gap off), ``first_difficulty``,
``min_distance`` (the near-copy threshold) and the score weights ``w_regret``,
``w_learnability``, ``w_novelty``, ``w_relevance`` and ``w_gap``. The lab options that an
earlier version tried (focus kinds, an expert prefix, transfer and look-ahead scores, ...) beat
none of these defaults on our lab sets (``docs/reproduction/teachers/tuning.md``) and are gone.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np
from pydantic import Field

from currigen.curriculum import (
    CaseGenerator,
    CaseProposal,
    StageFeedback,
    TeacherError,
    TeacherOptions,
    case_name,
)
from currigen.teachers._base import TeacherBase
from currigen.teachers._options import OptionsModel, validate_model
from currigen.teachers._screen import Candidate, Screen, ScreenWeights

__all__ = ["ProceduralTeacher", "ScreenWeights"]

_NO_FEEDBACK = "No policy exists yet, so there is no feedback to read."


@dataclass(frozen=True)
class _Pool:
    candidates: list[Candidate]
    fresh: int = 0
    edits: int = 0
    parents: tuple[str, ...] = field(default_factory=tuple)


class ProceduralTeacher(TeacherBase):
    """Screens fresh and edited candidates on the live archive and picks the best scored one.

    Args:
        seed: Teacher seed (the candidates and the validation bag derive from it).
        n_fresh: Fresh candidates per stage, spread over kinds and difficulties.
        n_edits: Edited copies of the training cases s* does worst on.
        n_replay: Candidates made by editing the best screened ones again (edit-and-replay).
        validation_size: Cases in the teacher's validation bag (0 switches relevance and gap
            off).
        first_difficulty: Difficulty of the first case, drawn before any policy exists.
        weights: How the scores combine.
    """

    name = "procedural"
    needs_feedback = True

    def __init__(
        self,
        *,
        seed: int = 0,
        n_fresh: int = 24,
        n_edits: int = 8,
        n_replay: int = 8,
        validation_size: int = 24,
        first_difficulty: float = 0.3,
        min_distance: float = 0.2,
        weights: ScreenWeights | None = None,
    ):
        super().__init__(seed=seed)
        self.n_fresh, self.n_edits, self.n_replay = n_fresh, n_edits, n_replay
        self.validation_size = validation_size
        self.first_difficulty = first_difficulty
        self.min_distance = min_distance
        self.weights = weights or ScreenWeights()
        self.scoring_time_s = 0.0
        self._validation: list | None = None

    # proposals ------------------------------------------------------------------------------
    def _propose(self, stage: int) -> CaseProposal:
        assert self.context is not None
        rng, name = self.rng(stage), case_name(stage - 1)
        if stage == 1 or self.feedback is None:
            cand = self._fresh(rng, name, 1, level=self.first_difficulty)[0]
            return self._proposal(
                cand.case,
                _NO_FEEDBACK,
                f"The first case is a {cand.origin}: gentle enough to learn from scratch. From the "
                "next stage on, every case is chosen by screening candidates on the archive.",
            )
        fb = self.feedback
        if fb.probe is None:
            cand = self._fresh(rng, name, 1, level=0.5)[0]
            why = f"No probe of the current policies was available, so this is a {cand.origin}."
            return self._proposal(cand.case, self._understood(fb), why)
        started = time.perf_counter()
        pick, reasoning = self._screen(fb, rng, name)
        self.scoring_time_s += time.perf_counter() - started
        return self._proposal(pick.candidate.case, self._understood(fb), reasoning)

    def _screen(self, fb: StageFeedback, rng: np.random.Generator, name: str):
        domain = self.context.domain
        bag = [
            domain.parse_case(t, name=n) for t, n in zip(fb.case_texts, fb.case_names, strict=True)
        ]
        validation = self._validation_bag()
        taken = set(fb.case_texts) | {domain.case_text(v) for v in validation}
        screen = Screen(
            probe=fb.probe,
            bag=bag,
            validation=validation,
            validation_kinds=[self._kind_of(v) for v in validation],
            scale=self.context.description.scale,
            weights=self.weights,
            distance=domain.case_distance if isinstance(domain, CaseGenerator) else None,
            min_distance=self.min_distance,
        )
        pool = self._pool(fb, bag, rng, name, taken)
        scored = screen.score(pool.candidates)
        # Edit-and-replay: edit the best few again and screen the edits too.
        best = sorted(range(len(scored)), key=lambda i: (-scored[i].score, i))[:2]
        replay = []
        for j in range(self.n_replay):
            parent = scored[best[j % len(best)]].candidate
            case = domain.mutate_case(parent.case, rng, name=name)
            text = domain.case_text(case)
            if text not in taken:
                taken.add(text)
                replay.append(
                    Candidate(case, f"an edit of candidate '{parent.origin}'", parent.kind)
                )
        scored += screen.score(replay)
        pick = screen.pick(scored)
        return pick, screen.explain(pick, scored, stage=fb.stage, pool=pool, replayed=len(replay))

    # candidates -----------------------------------------------------------------------------
    def _kinds(self) -> tuple[str, ...]:
        domain = self.context.domain
        return tuple(domain.case_kinds()) if isinstance(domain, CaseGenerator) else ()

    def _kind_of(self, case) -> str | None:
        domain = self.context.domain if self.context is not None else None
        return domain.case_kind(case) if isinstance(domain, CaseGenerator) else None

    def _fresh(self, rng, name: str, n: int, *, level: float | None = None) -> list[Candidate]:
        domain, kinds = self.context.domain, self._kinds()
        if not kinds:
            return [
                Candidate(domain.random_case(rng, name=name), "fresh random case", None)
                for _ in range(n)
            ]
        offset = int(rng.integers(len(kinds)))
        out = []
        for i in range(n):
            kind = kinds[(offset + i) % len(kinds)]
            d = level if level is not None else float(np.clip((i + rng.random()) / n, 0, 1))
            case = domain.generate_case(rng, name=name, kind=kind, difficulty=d)
            out.append(Candidate(case, f"fresh {kind} (difficulty {d:.2f})", kind))
        return out

    def _pool(self, fb: StageFeedback, bag: list, rng, name: str, taken: set[str]) -> _Pool:
        domain = self.context.domain
        raw = self._fresh(rng, name, self.n_fresh)
        worst = sorted(range(len(bag)), key=lambda i: (-fb.quality[i], i))[:2]
        for j in range(self.n_edits):
            i = worst[j % len(worst)]
            case, edits = bag[i], int(rng.integers(3, 7))
            for _ in range(edits):
                case = domain.mutate_case(case, rng, name=name)
            raw.append(
                Candidate(case, f"{edits} edit{'s' * (edits > 1)} of {fb.case_names[i]}", None)
            )
        unique = []
        for cand in raw:
            text = domain.case_text(cand.case)
            if text not in taken:
                taken.add(text)
                unique.append(cand)
        parents = tuple(fb.case_names[i] for i in worst)
        return _Pool(unique or raw[:1], fresh=self.n_fresh, edits=self.n_edits, parents=parents)

    def _validation_bag(self) -> list:
        if self._validation is None:
            domain = self.context.domain
            if self.validation_size > 0 and isinstance(domain, CaseGenerator):
                # A stream of its own: the bag never depends on the stage or on other draws.
                stream = np.random.SeedSequence(self.seed, spawn_key=(0x5A1,))
                seed = int(stream.generate_state(1)[0])
                self._validation = list(domain.validation_cases(seed=seed, n=self.validation_size))
            else:
                self._validation = []
        return self._validation

    # words ----------------------------------------------------------------------------------
    def _understood(self, fb: StageFeedback) -> str:
        optimal = self.context.description.scale.optimal_below
        solved = sum(q < optimal for q in fb.quality)
        return (
            f"After stage {fb.stage}, s* has mean quality {fb.quality_mean:.3f} and "
            f"{fb.newest_quality:.3f} on the newest case; {solved} of {len(fb.quality)} cases "
            f"are below {optimal:g}."
        )

    def _proposal(self, case: object, understood: str, reasoning: str) -> CaseProposal:
        return CaseProposal(
            case_text=self.context.domain.case_text(case),
            understood=understood,
            reasoning=reasoning,
            source=self.name,
        )


class ProceduralOptions(OptionsModel):
    """The options of the procedural teacher (v2); ``procedural:KEY=VALUE,...`` sets them too."""

    n_fresh: int = Field(24, ge=0, description="fresh candidates per stage")
    n_edits: int = Field(8, ge=0, description="edits of the cases s* does worst on")
    n_replay: int = Field(8, ge=0, description="re-edits of the two best screened candidates")
    validation_size: int = Field(
        24, ge=0, description="cases in the teacher's validation bag (0: relevance and gap off)"
    )
    first_difficulty: float = Field(0.3, ge=0, le=1, description="difficulty of the first case")
    min_distance: float = Field(
        0.2, ge=0, description="candidates closer than this to a bag case are near-copies"
    )
    w_regret: float = Field(1.0, ge=0, description="weight of the regret score")
    w_learnability: float = Field(1.0, ge=0, description="weight of the learnability score")
    w_novelty: float = Field(0.5, ge=0, description="weight of the novelty score")
    w_relevance: float = Field(0.5, ge=0, description="weight of the relevance score")
    w_gap: float = Field(0.5, ge=0, description="weight of the gap score")

    def teacher_kwargs(self) -> dict:
        """Keyword arguments of :class:`ProceduralTeacher` for the options given."""
        given = {k: getattr(self, k) for k in self.model_fields_set}
        weights = {k[2:]: v for k, v in given.items() if k.startswith("w_")}
        kwargs = {k: v for k, v in given.items() if not k.startswith("w_")}
        if weights:
            kwargs["weights"] = ScreenWeights(**weights)
        return kwargs


_VERSIONS = ("v1", "v2")


def _argument_options(argument: str) -> dict[str, str]:
    """``"validation_size=0,w_gap=1"`` -> ``{"validation_size": "0", "w_gap": "1"}``."""
    known = ", ".join(ProceduralOptions.model_fields)
    given = {}
    for item in filter(None, (part.strip() for part in argument.split(","))):
        key, sep, value = item.partition("=")
        key = key.strip().replace("-", "_")
        if not sep or key not in ProceduralOptions.model_fields:
            raise TeacherError(
                f"procedural: cannot read option {item!r}; write KEY=VALUE with KEY one of {known}"
                " (or use 'procedural:v1' for the first version)"
            )
        given[key] = value.strip()
    return given


def _options(argument: str | None, own: ProceduralOptions) -> ProceduralOptions:
    """The options of the spec's argument and of ``teacher_options``, validated together."""
    spec = {} if argument is None or argument.strip() in _VERSIONS else _argument_options(argument)
    both = sorted(set(spec) & own.model_fields_set)
    if both:
        raise TeacherError(
            f"procedural: {', '.join(both)} given both in the teacher spec and in the teacher "
            "options; give each once"
        )
    merged = {**spec, **own.model_dump(exclude_unset=True)}
    return validate_model("procedural", ProceduralOptions, merged)


def check(argument: str) -> None:
    """Registry check of ``procedural:ARG``: a version or options the teacher takes."""
    _options(argument, ProceduralOptions())


def make(argument: str | None, options: TeacherOptions):
    """Registry factory: ``procedural`` (v2), ``procedural:v1`` (the first version), or
    ``procedural:KEY=VALUE,...`` with v2 options (``validation_size=0`` switches its validation
    bag off; ``w_gap=1`` sets a score weight), which ``teacher_options`` may give instead."""
    own = ProceduralOptions.of(options, "procedural")
    if argument is not None and argument.strip() == "v1":
        if own.model_fields_set:
            raise TeacherError(
                "procedural:v1 takes no options; they are options of the current version "
                "(--teacher procedural)"
            )
        from currigen.teachers.procedural_v1 import ProceduralTeacherV1

        return ProceduralTeacherV1(seed=options.seed)
    return ProceduralTeacher(seed=options.seed, **_options(argument, own).teacher_kwargs())
