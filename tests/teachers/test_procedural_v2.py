"""The procedural teacher v2: screened candidates, validation bag, determinism, explanations."""

from __future__ import annotations

import numpy as np
import pytest
from toy_number_domain import NumberDomain

from currigen.curriculum import (
    ProbeResult,
    StageFeedback,
    TeacherContext,
    TeacherError,
    TeacherOptions,
)
from currigen.domains.navigation import NavigationDomain
from currigen.teachers import make_teacher
from currigen.teachers.procedural import ProceduralTeacher
from currigen.teachers.procedural_v1 import ProceduralTeacherV1


def _context(domain, n=4):
    return TeacherContext(domain, domain.describe(), n, "npb", "progressive", transcript=None)


def _feedback(domain, bag, probe):
    texts = tuple(domain.case_text(c) for c in bag)
    names = tuple(f"s{i}" for i in range(len(bag)))
    q = tuple(0.5 for _ in bag)
    return StageFeedback(len(bag), 4, "npb", names, texts, q, q, 0.5, 0.5, 0.5, probe=probe)


class RecordingProbe:
    """Scores cases by a rule and remembers every case it was asked about."""

    def __init__(self, rule):
        self.rule, self.seen = rule, []

    def __call__(self, cases):
        self.seen.extend(cases)
        best = np.array([self.rule(c) for c in cases], dtype=float)
        spread = np.linspace(0.0, 0.6, 6)[:, None]
        elites = np.vstack([best, np.clip(best[None, :] - spread, 0.0, None)])
        return ProbeResult(best=best, elites=elites)


def _number_rule(case):
    # Small targets are solved already, large ones are hard.
    return 0.0 if case.target < 30 else case.target / 100


def test_the_pick_is_a_case_that_s_star_does_not_solve_yet():
    domain = NumberDomain()
    teacher = ProceduralTeacher(seed=5)
    teacher.first_case(_context(domain))
    probe = RecordingProbe(_number_rule)
    proposal = teacher.next_case(_feedback(domain, [domain.parse_case("10", name="s0")], probe))
    assert int(proposal.case_text) >= 30
    assert proposal.source == "procedural"


def test_the_same_seed_and_feedback_give_the_same_choice_and_explanation():
    domain = NavigationDomain()
    outcomes = []
    for _ in range(2):
        teacher = ProceduralTeacher(seed=9)
        first = teacher.first_case(_context(domain))
        bag = [domain.parse_case(first.case_text, name="s0")]
        probe = RecordingProbe(lambda a: float(len(a.walls)) / 30)
        outcomes.append(teacher.next_case(_feedback(domain, bag, probe)))
    assert outcomes[0] == outcomes[1]


def test_the_explanation_names_the_pool_the_winner_the_runners_up_and_the_validation_bag():
    domain = NavigationDomain()
    teacher = ProceduralTeacher(seed=2)
    first = teacher.first_case(_context(domain))
    bag = [domain.parse_case(first.case_text, name="s0")]
    proposal = teacher.next_case(
        _feedback(domain, bag, RecordingProbe(lambda a: float(len(a.walls)) / 30))
    )
    text = proposal.reasoning
    assert text.startswith("Screened ")
    for phrase in ("fresh cases across kinds and difficulties", "Picked ", "score ",
                   "learnability", "regret", "novelty", "relevance", "Runners-up:",
                   "validation bag (24 cases never trained on)"):  # fmt: skip
        assert phrase in text
    assert "\n" not in text  # one paragraph


def test_no_candidate_repeats_a_training_case_or_a_validation_case():
    domain = NavigationDomain()
    teacher = ProceduralTeacher(seed=4)
    first = teacher.first_case(_context(domain))
    bag = [domain.parse_case(first.case_text, name="s0")]
    probe = RecordingProbe(lambda a: 0.5)
    proposal = teacher.next_case(_feedback(domain, bag, probe))
    validation = {a.grid for a in teacher._validation_bag()}
    assert len(validation) == 24
    assert proposal.case_text not in validation | {first.case_text}
    screened = [a.grid for a in probe.seen[len(bag) + len(validation) :]]
    assert not set(screened) & (validation | {first.case_text})


def test_on_a_domain_without_kinds_it_screens_fresh_random_cases_and_edits():
    domain = NumberDomain()
    teacher = ProceduralTeacher(seed=1)
    teacher.first_case(_context(domain))
    probe = RecordingProbe(_number_rule)
    teacher.next_case(_feedback(domain, [domain.parse_case("50", name="s0")], probe))
    assert len(probe.seen) > 24
    assert teacher._validation_bag() == []


def test_its_own_scoring_time_is_counted():
    domain = NavigationDomain()
    teacher = ProceduralTeacher(seed=3)
    first = teacher.first_case(_context(domain))
    assert teacher.scoring_time_s == 0.0
    bag = [domain.parse_case(first.case_text, name="s0")]
    teacher.next_case(_feedback(domain, bag, RecordingProbe(lambda a: 0.4)))
    assert teacher.scoring_time_s > 0.0


def test_the_registry_builds_v2_by_default_and_v1_on_request():
    options = TeacherOptions("npb", 8, seed=1)
    assert type(make_teacher("procedural", options)) is ProceduralTeacher
    assert type(make_teacher("procedural:v1", options)) is ProceduralTeacherV1
    custom = make_teacher("procedural:validation_size=0,w_gap=2,n_fresh=12", options)
    assert (custom.validation_size, custom.n_fresh, custom.weights.gap) == (0, 12, 2.0)
    assert custom.weights.regret == 1.0  # the other weights keep their defaults
    with pytest.raises(TeacherError, match="cannot read option 'v7'"):
        make_teacher("procedural:v7", options)
    with pytest.raises(TeacherError, match="n_fresh needs a number"):
        make_teacher("procedural:n_fresh=many", options)


class KindRecordingDomain(NavigationDomain):
    """The navigation domain, remembering the kind of every case it generates."""

    def __init__(self):
        super().__init__()
        self.kinds: list[str] = []

    def generate_case(self, rng, *, name, kind, difficulty):
        self.kinds.append(kind)
        return super().generate_case(rng, name=name, kind=kind, difficulty=difficulty)


def test_with_focus_the_fresh_candidates_are_of_the_kinds_s_star_does_worst_on_in_validation():
    domain = KindRecordingDomain()
    teacher = ProceduralTeacher(seed=6, focus=2)
    first = teacher.first_case(_context(domain))
    bag = [domain.parse_case(first.case_text, name="s0")]
    validation = teacher._validation_bag()  # generated before the screen, not counted below
    domain.kinds.clear()
    # s* fails the validation mazes and spirals and half-copes with everything else.
    hard = ("maze", "spiral")
    probe = RecordingProbe(lambda a: 0.9 if a.name.split("_", 1)[-1] in hard else 0.4)
    proposal = teacher.next_case(_feedback(domain, bag, probe))
    assert len(validation) == 24
    assert domain.kinds and set(domain.kinds) == set(hard)
    assert "the 2 kinds s* does worst on in the validation bag (maze, spiral)" in (
        proposal.reasoning
    )
    # Without focus, the same feedback spreads the fresh candidates over every kind.
    plain = KindRecordingDomain()
    teacher = ProceduralTeacher(seed=6)
    teacher.first_case(_context(plain))
    teacher._validation_bag()
    plain.kinds.clear()
    teacher.next_case(_feedback(plain, bag, probe))
    assert len(set(plain.kinds)) > 10


def test_focus_is_read_from_the_teacher_spec():
    options = TeacherOptions("npb", 8, seed=1)
    assert make_teacher("procedural:focus=3", options).focus == 3
    assert make_teacher("procedural", options).focus == 0


def _table_probe(table):
    """A probe reading each case's (s*, elites...) qualities from ``table`` (s* is elite 0)."""

    def probe(cases):
        rows = np.array([table[c] for c in cases], dtype=float).T  # (k, n)
        return ProbeResult(best=rows[0], elites=rows)

    return probe


def test_the_transfer_score_prefers_a_case_that_the_best_generalizer_solves_and_s_star_fails():
    from currigen.curriculum import QualityScale
    from currigen.teachers._screen import Candidate, Screen, ScreenWeights

    # Elite 2 is best on the validation bag; elite 1 is not. s* (elite 0) fails both candidates.
    table = {
        "bag": (0.0, 0.0, 0.1),
        "val1": (0.8, 0.9, 0.1),
        "val2": (0.7, 0.8, 0.2),
        "only_elite_1": (0.9, 0.05, 0.9),
        "only_generalizer": (0.9, 0.9, 0.05),
    }
    screen = Screen(
        probe=_table_probe(table),
        bag=["bag"],
        validation=["val1", "val2"],
        validation_kinds=[None, None],
        scale=QualityScale("m", 0.1, 0.3),
        weights=ScreenWeights(regret=0, learnability=0, novelty=0, relevance=0, gap=0, transfer=1),
    )
    scored = screen.score([Candidate(c, c, None) for c in ("only_elite_1", "only_generalizer")])
    assert screen.generalizer == 2
    assert [round(s.score, 3) for s in scored] == [0.0, 0.85]
    assert screen.pick(scored).candidate.case == "only_generalizer"


def test_min_distance_sets_how_close_a_candidate_may_come_to_a_training_case():
    options = TeacherOptions("npb", 8, seed=1)
    assert make_teacher("procedural", options).min_distance == 0.2
    assert make_teacher("procedural:min_distance=0.35", options).min_distance == 0.35


def test_first_kind_sets_the_kind_of_the_first_case_and_an_unknown_kind_is_refused():
    domain = KindRecordingDomain()
    teacher = ProceduralTeacher(seed=8, first_kind="open", first_difficulty=0.3)
    proposal = teacher.first_case(_context(domain))
    assert domain.kinds == ["open"]
    assert "fresh open (difficulty 0.30)" in proposal.reasoning
    assert not domain.parse_case(proposal.case_text, name="s0").wall_mask.any()  # open field
    with pytest.raises(TeacherError, match="first_kind='moat' is not a kind of this domain"):
        ProceduralTeacher(seed=8, first_kind="moat").first_case(_context(NavigationDomain()))
    options = TeacherOptions("npb", 8, seed=1)
    assert make_teacher("procedural:first_kind=open", options).first_kind == "open"
    assert make_teacher("procedural", options).first_kind is None


def test_expert_prefix_serves_the_expert_curriculum_first_then_screens():
    domain = NavigationDomain()
    expert = [domain.case_text(c) for c in domain.load_cases("builtin:expert")]
    teacher = make_teacher("procedural:expert_prefix=2", TeacherOptions("npb", 4, seed=3))
    context = _context(domain)
    first = teacher.first_case(context)
    assert first.case_text == expert[0] and first.source == "procedural"
    assert "follow the expert curriculum; this is its case 1 (open_field)" in first.reasoning
    bag = [domain.parse_case(first.case_text, name="s0")]
    second = teacher.next_case(_feedback(domain, bag, RecordingProbe(lambda c: 0.5)))
    assert second.case_text == expert[1]
    assert "Screening takes over at stage 3" in second.reasoning
    bag.append(domain.parse_case(second.case_text, name="s1"))
    probe = RecordingProbe(lambda c: 0.5)
    third = teacher.next_case(_feedback(domain, bag, probe))
    assert probe.seen and third.case_text not in expert  # screened from a pool
    with pytest.raises(TeacherError, match="expert_prefix=9 but the expert curriculum has 8"):
        ProceduralTeacher(seed=3, expert_prefix=9).first_case(context)
    with pytest.raises(TeacherError, match="expert curriculum"):
        ProceduralTeacher(seed=3, expert_prefix=1).first_case(_context(NumberDomain()))
