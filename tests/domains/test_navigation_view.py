"""What the navigation plug-in tells people, from the run's own settings, through its interface."""

from __future__ import annotations

from currigen.curriculum import CaseGenerator, DomainView, ExpertCurriculum, StageFeedback
from currigen.domains import domain_view, make_plugin
from currigen.domains.navigation import NavigationDomain
from currigen.domains.navigation.arena import load_builtin


def test_the_fitness_sentence_and_the_solved_rule_follow_the_runs_own_settings():
    default = domain_view("navigation").solved_rule()
    assert "f = 0.9 d(T) + 0.1 mean_t d(t)" in default.sentence and default.threshold == 0.05
    options = {"sim": {"final_weight": 0.5, "reach_threshold": 0.08, "steps": 300}}
    view = domain_view("navigation", options)
    rule = view.solved_rule()
    assert "f = 0.5 d(T) + 0.5 mean_t d(t)" in rule.sentence
    assert "within 0.08 m" in rule.sentence and "T = 300 steps" in rule.sentence
    assert rule.threshold == 0.08 and rule.short == "reached: d(T) < 0.08 m"
    assert view.quality_label == "d(300)" and view.fitness_legend.startswith("f = 0.5 d(300)")


def test_a_plug_in_built_without_test_cases_holds_none_and_still_has_its_view():
    plugin = make_plugin("navigation", None)
    assert plugin.assessor.n_test == 0
    assert isinstance(plugin.view, DomainView) and plugin.view.case_noun == "arena"


def test_a_domain_it_cannot_build_gets_the_generic_view():
    view = domain_view("chess")
    assert view.quality_label == "quality" and view.solved_rule().word == "solved"


def test_the_typical_cases_are_the_expert_arenas_never_the_test_arenas():
    typical = [a.grid for a in domain_view("navigation").typical_cases(10)]
    expert = [a.grid for a in load_builtin("expert")]
    assert typical == (expert + expert)[:10]
    assert not set(typical) & {a.grid for a in load_builtin("test")}


def test_the_kind_of_a_validation_case_comes_from_the_domain():
    domain = NavigationDomain()
    assert isinstance(domain, CaseGenerator)
    bag = domain.validation_cases(seed=3, n=12)
    assert [domain.case_kind(c) for c in bag] == [c.name.split("_", 1)[1] for c in bag]
    assert domain.case_kind(load_builtin("expert")[0]) is None


def test_the_expert_curriculum_and_its_reasons_are_the_domains():
    domain = NavigationDomain()
    assert isinstance(domain, ExpertCurriculum)
    curriculum = domain.expert_curriculum()
    assert [c.label for c in curriculum] == [a.name for a in load_builtin("expert")]
    assert all(c.reason.endswith(".") for c in curriculum)
    assert "easiest arena" in domain.expert_understood(None)
    fb = StageFeedback(1, 8, None, ("s0",), ("",), (0.2,), (0.2,), 0.2, 0.25, 0.125)
    assert "0.250 m from the target on average and 0.125 m" in domain.expert_understood(fb)


def test_the_report_gets_an_arena_as_a_grid_and_any_other_text_as_it_is():
    view = domain_view("navigation")
    grid = load_builtin("expert")[1].grid
    assert view.case_html(grid).startswith('<div class="grid-box"><table class="grid"')
    assert view.case_html("<script>") is None
