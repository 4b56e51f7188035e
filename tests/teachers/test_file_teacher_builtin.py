"""The file teacher serves a domain's built-in sets, and never one of its test sets."""

from __future__ import annotations

import pytest

from currigen.curriculum import (
    RunConfig,
    TeacherContext,
    TeacherError,
    TeacherOptions,
    run_curriculum,
)
from currigen.domains.navigation._domain import NavigationDomain
from currigen.domains.navigation.arena import builtin_path, load_builtin
from currigen.teachers import make_teacher


def _first_case(spec: str):
    domain = NavigationDomain()
    teacher = make_teacher(spec, TeacherOptions("npb", 2, seed=0))
    context = TeacherContext(domain, domain.describe(), 2, "npb", "progressive", transcript=None)
    return teacher.first_case(context)


def test_file_builtin_serves_the_authors_curriculum_in_order():
    proposal = _first_case("file:builtin:jgea-train")
    assert proposal.case_text == load_builtin("jgea-train")[0].text
    assert "emptySW2NE" in proposal.reasoning


@pytest.mark.parametrize("spec", ["builtin:test", "builtin:jgea-test", "builtin:jgea-test-alt"])
def test_file_teacher_refuses_to_serve_a_test_set(spec):
    with pytest.raises(TeacherError, match="is a test set"):
        _first_case(f"file:{spec}")


def test_file_teacher_refuses_a_test_sets_file_by_its_path():
    with pytest.raises(TeacherError, match="builtin:test is a test set"):
        _first_case(f"file:{builtin_path('test')}")


def test_a_run_trains_on_the_authors_arenas_and_records_their_text(tmp_path):
    test_file = tmp_path / "test2.txt"
    test_file.write_text("".join(f"{a.name} {a.grid}\n" for a in load_builtin("test")[:2]))
    config = RunConfig(
        teacher="file:builtin:jgea-train",
        stages=2,
        evaluations=60,
        seed=1,
        test_cases=str(test_file),
    )
    summary = run_curriculum(config, tmp_path / "run")
    assert summary.status == "complete"
    assert [s.case for s in summary.stages] == [a.text for a in load_builtin("jgea-train")[:2]]
