"""Offline teachers: procedural, expert, random and file."""

from __future__ import annotations

import numpy as np
import pytest
from toy_number_domain import NumberDomain, number_plugin

from currigen.curriculum import (
    ProbeResult,
    RunConfig,
    StageFeedback,
    TeacherContext,
    TeacherError,
    TeacherOptions,
    run_curriculum,
)
from currigen.domains.navigation.arena import load_builtin
from currigen.teachers import make_teacher
from currigen.teachers.procedural_v1 import ProceduralTeacherV1

OFFLINE = ["procedural", "expert", "random", "file"]


@pytest.fixture
def two_test_arenas(tmp_path):
    """A small held-out set keeps these runs quick (drawing panels dominates tiny budgets)."""
    path = tmp_path / "test2.txt"
    path.write_text("".join(f"{a.name} {a.grid}\n" for a in load_builtin("test")[:2]))
    return str(path)


@pytest.fixture
def arena_file(tmp_path):
    path = tmp_path / "cur.txt"
    arenas = load_builtin("classic")[:3]
    path.write_text("".join(f"{a.name} {a.grid}\n" for a in arenas))
    return path


def _spec(name, arena_file):
    return f"file:{arena_file}" if name == "file" else name


@pytest.mark.parametrize("name", OFFLINE)
def test_every_offline_teacher_gives_a_valid_curriculum_of_the_requested_length(
    name, tmp_path, arena_file, two_test_arenas
):
    config = RunConfig(teacher=_spec(name, arena_file), stages=3, evaluations=100, seed=4,
                       test_cases=two_test_arenas)  # fmt: skip
    summary = run_curriculum(config, tmp_path / "run")
    assert summary.status == "complete"
    assert [s.case_name for s in summary.stages] == ["s0", "s1", "s2"]
    assert all(s.source == "teacher" for s in summary.stages)  # valid as proposed
    assert all(s.reasoning and s.understood for s in summary.stages)


@pytest.mark.parametrize("name", ["procedural", "random"])
def test_a_generic_teacher_repeats_its_curriculum_for_the_same_seed(name, tmp_path):
    def cases(out, seed):
        config = RunConfig(teacher=name, domain="number", stages=5, evaluations=30, seed=seed)
        teacher = make_teacher(name, TeacherOptions("npb", 5, seed=seed))
        summary = run_curriculum(config, out, plugin=number_plugin(), teacher=teacher)
        return [s.case for s in summary.stages]

    assert cases(tmp_path / "a", 1) == cases(tmp_path / "b", 1)
    assert cases(tmp_path / "a", 1) != cases(tmp_path / "c", 2)


def test_the_expert_teacher_serves_the_builtin_expert_arenas_in_order(tmp_path, two_test_arenas):
    config = RunConfig(teacher="expert", stages=2, evaluations=100, test_cases=two_test_arenas)
    summary = run_curriculum(config, tmp_path / "run")
    expert = load_builtin("expert")
    assert [s.case for s in summary.stages] == [a.grid for a in expert[:2]]
    assert "open_field" in summary.stages[0].reasoning


def test_the_expert_teacher_refuses_more_stages_than_it_has(tmp_path):
    with pytest.raises(TeacherError, match="--stages 8"):
        run_curriculum(RunConfig(teacher="expert", stages=9, evaluations=10), tmp_path / "r")


def test_the_file_teacher_refuses_a_file_with_fewer_cases_than_stages(tmp_path, arena_file):
    config = RunConfig(teacher=f"file:{arena_file}", stages=4, evaluations=10)
    with pytest.raises(TeacherError, match="holds 3 cases but the run has 4"):
        run_curriculum(config, tmp_path / "r")


def _context(domain, n=4):
    return TeacherContext(domain, domain.describe(), n, "npb", "progressive", transcript=None)


def _feedback(probe):
    return StageFeedback(1, 4, "npb", ("s0",), ("50",), (0.2,), (0.2,), 0.2, 0.2, 0.2,
                         probe=probe)  # fmt: skip


def _banded_probe(cases):
    """Targets < 34 are solved, 34..66 learnable (an elite is close), > 66 hopeless."""
    t = np.array([c.target for c in cases])
    best = np.where(t < 34, 0.0, np.where(t <= 66, 0.5, 0.9))
    elites = np.vstack([best, np.where(t <= 66, np.minimum(best, 0.05), 0.9)])
    return ProbeResult(best=best, elites=elites)


def test_the_first_procedural_teacher_picks_a_case_that_is_learnable_now():
    teacher = ProceduralTeacherV1(seed=3)
    teacher.first_case(_context(NumberDomain()))
    proposal = teacher.next_case(_feedback(_banded_probe))
    assert 34 <= int(proposal.case_text) <= 66
    assert "learnable now" in proposal.reasoning
    assert "s* reaches 0.500" in proposal.reasoning


def test_the_first_procedural_teacher_stretches_to_the_least_hopeless_case_if_none_is_learnable():
    def probe(cases):
        t = np.array([c.target for c in cases], dtype=float)
        q = 0.5 + np.abs(t - 50) / 100  # every elite is far; closest near 50
        return ProbeResult(best=q, elites=np.vstack([q, q]))

    teacher = ProceduralTeacherV1(seed=3)
    teacher.first_case(_context(NumberDomain()))
    candidates = teacher._candidates(_feedback(probe), teacher.rng(2), "s1")
    best_possible = min(abs(c.case.target - 50) for c in candidates)
    proposal = ProceduralTeacherV1(seed=3)
    proposal.first_case(_context(NumberDomain()))
    picked = proposal.next_case(_feedback(probe))
    assert abs(int(picked.case_text) - 50) == best_possible
    assert "a stretch" in picked.reasoning


def test_the_procedural_teacher_needs_feedback_so_it_cannot_give_a_batch_curriculum(tmp_path):
    config = RunConfig(teacher="procedural", administration="batch", stages=2, evaluations=10)
    with pytest.raises(Exception, match="batch"):
        run_curriculum(config, tmp_path / "r")
    assert not (tmp_path / "r").exists()
