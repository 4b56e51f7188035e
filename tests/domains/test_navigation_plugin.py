"""The navigation plug-in: arenas as cases, MAP-Elites as optimizer, test arenas kept apart."""

from __future__ import annotations

import json

import numpy as np
import pytest

from currigen.curriculum import CaseError, RunConfig, StageFeedback, TeacherContext, run_curriculum
from currigen.domains import make_plugin
from currigen.domains.navigation import NavigationDomain
from currigen.domains.navigation.arena import load_builtin
from currigen.domains.navigation.sim._evaluate import arena_key
from currigen.gp import load_policy
from currigen.teachers.procedural import ProceduralTeacher

TEST_GRIDS = [a.grid for a in load_builtin("test")]


class SpyProcedural(ProceduralTeacher):
    """The procedural teacher, recording everything it is given."""

    def __init__(self):
        super().__init__(seed=11)
        self.given = []

    def first_case(self, context):
        self.given.append(context)
        return super().first_case(context)

    def next_case(self, feedback):
        self.given.append(feedback)
        return super().next_case(feedback)


@pytest.fixture(scope="module")
def nav_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("nav") / "run"
    config = RunConfig(teacher="procedural", stages=3, evaluations=200, seed=2)
    plugin = make_plugin("navigation", config.test_cases, config.optimizer)
    teacher = SpyProcedural()
    summary = run_curriculum(config, out, plugin=plugin, teacher=teacher)
    return out, summary, plugin, teacher


def test_a_navigation_run_completes_with_one_new_arena_per_stage(nav_run):
    out, summary, _, _ = nav_run
    assert summary.status == "complete"
    assert [len(s.metrics.train) for s in summary.stages] == [1, 2, 3]
    assert len({s.case for s in summary.stages}) == 3
    for s in summary.stages:
        assert s.metrics.quality_mean >= 0.0
        assert s.metrics.archive_best_test <= s.metrics.f_test
        assert [t["name"] for t in json.loads(
            (out / f"stages/stage_{s.stage:02d}/metrics.json").read_text())["test"]] == [
            a.name for a in load_builtin("test")]  # fmt: skip


def test_test_arenas_never_reach_the_teacher_or_the_optimizer(nav_run):
    out, _, plugin, teacher = nav_run
    seen_text = []
    for item in teacher.given:
        if isinstance(item, TeacherContext):
            seen_text += [str(v) for v in vars(item.description).values()]
        elif isinstance(item, StageFeedback):
            seen_text += list(item.case_texts)
    seen_text.append((out / "transcript.jsonl").read_text())
    blob = "\n".join(seen_text)
    assert not any(grid in blob for grid in TEST_GRIDS)
    assert set(vars(plugin.domain)) <= {"cell_size"}  # the domain object holds no cases at all
    test_keys = {arena_key(a) for a in load_builtin("test")}
    assert not test_keys & {akey for _, akey in plugin.optimizer.problem.evaluator._records}


def test_best_json_is_a_policy_file_of_the_final_best_policy(nav_run):
    out, summary, _, _ = nav_run
    policy = load_policy(out / "best.json")
    assert policy.meta["fitness"] == pytest.approx(summary.stages[-1].metrics.f_train)
    assert policy.meta["case_names"] == ["s0", "s1", "s2"]
    assert (out / "best.json").read_bytes() == (out / "stages/stage_03/best.json").read_bytes()


def test_the_progression_record_has_one_column_per_case(nav_run):
    out, _, _, _ = nav_run
    prog = json.loads((out / "stages/stage_03/progression.json").read_text())
    assert np.array(prog["quality"]).shape == (len(prog["evaluations"]), 3)
    assert prog["case_names"] == ["s0", "s1", "s2"]
    for name in ("progression.png", "behaviour.png", "test.png"):
        assert (out / "stages/stage_03" / name).read_bytes().startswith(b"\x89PNG")


def test_the_procedural_teacher_explains_its_pick_with_the_numbers(nav_run):
    _, summary, _, _ = nav_run
    reasoning = summary.stages[1].reasoning
    assert reasoning.startswith("Screened ") and " candidates after stage 1 " in reasoning
    assert "validation bag" in reasoning and "s* averages" in reasoning


def test_a_bad_grid_is_rejected_with_located_problems():
    domain = NavigationDomain()
    bad = "|".join(["e" * 15] * 15)  # no start, no target
    with pytest.raises(CaseError) as info:
        domain.parse_case(bad, name="x")
    codes = {p.code for p in info.value.problems}
    assert {"start_count", "target_count"} <= codes
    arena, changes = domain.repair_case(bad, name="x")
    assert changes and domain.parse_case(arena.grid, name="x").grid == arena.grid


def test_the_description_tells_the_teacher_the_hard_constraints():
    d = NavigationDomain().describe()
    assert d.case_key == "grid"
    assert any("flood fill" in c for c in d.constraints)
    assert any("frame" in c for c in d.constraints)
    assert any("start and target" in a for a in d.advice)
    NavigationDomain().parse_case(d.example, name="example")


def test_unknown_optimizer_options_are_named():
    with pytest.raises(ValueError, match="n_popp"):
        make_plugin("navigation", "builtin:test", {"n_popp": 3})
