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
    with pytest.raises(TeacherError, match="option 'n_fresh': Input should be a valid integer"):
        make_teacher("procedural:n_fresh=many", options)


def test_teacher_options_set_what_the_spec_argument_sets_but_not_both_at_once():
    given = {"validation_size": 0, "w_gap": 2, "n_fresh": 12}
    teacher = make_teacher("procedural", TeacherOptions("npb", 8, seed=1, teacher_options=given))
    assert (teacher.validation_size, teacher.n_fresh, teacher.weights.gap) == (0, 12, 2.0)
    both = TeacherOptions("npb", 8, seed=1, teacher_options={"n_fresh": 3})
    with pytest.raises(TeacherError, match="n_fresh given both in the teacher spec and"):
        make_teacher("procedural:n_fresh=12", both)
    with pytest.raises(TeacherError, match="procedural:v1 takes no options"):
        make_teacher("procedural:v1", both)


def test_min_distance_sets_how_close_a_candidate_may_come_to_a_training_case():
    options = TeacherOptions("npb", 8, seed=1)
    assert make_teacher("procedural", options).min_distance == 0.2
    assert make_teacher("procedural:min_distance=0.35", options).min_distance == 0.35


@pytest.mark.parametrize("lab", ["focus=3", "expert_prefix=2", "first_kind=open", "w_transfer=1"])
def test_the_lab_options_that_beat_nothing_are_gone(lab):
    with pytest.raises(TeacherError, match=f"cannot read option '{lab}'"):
        make_teacher(f"procedural:{lab}", TeacherOptions("npb", 8, seed=1))
    key, value = lab.split("=")
    lab_option = TeacherOptions("npb", 8, seed=1, teacher_options={key: value})
    with pytest.raises(TeacherError, match=f"teacher 'procedural' has no option '{key}'"):
        make_teacher("procedural", lab_option)
