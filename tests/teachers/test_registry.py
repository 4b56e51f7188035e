"""Teachers by short name."""

from __future__ import annotations

import pytest

from currigen.curriculum import Teacher, TeacherError, TeacherOptions
from currigen.teachers import available_teachers, make_teacher, register_teacher, split_spec
from currigen.teachers._registry import _REGISTRY
from currigen.teachers.random_teacher import RandomTeacher

OPTIONS = TeacherOptions(feedback="npb", n_stages=3, seed=1)


def test_every_method_of_the_paper_has_a_registered_name():
    assert {"llm", "llm-static", "manual", "replay", "expert", "random", "file",
            "procedural"} <= set(available_teachers())  # fmt: skip


@pytest.mark.parametrize("name", ["procedural", "expert", "random"])
def test_offline_teachers_build_and_follow_the_protocol(name):
    teacher = make_teacher(name, OPTIONS)
    assert isinstance(teacher, Teacher)
    assert teacher.name == name


def test_a_spec_splits_into_name_and_argument():
    assert split_spec("file:a/b.txt") == ("file", "a/b.txt")
    assert split_spec("replay:C:/runs/x") == ("replay", "C:/runs/x")
    assert split_spec("expert") == ("expert", None)


def test_an_unknown_teacher_names_the_available_ones():
    with pytest.raises(TeacherError, match="procedural.*expert"):
        make_teacher("oracle", OPTIONS)


@pytest.mark.parametrize("name", ["llm", "llm-static", "hybrid", "manual", "replay:runs/x"])
def test_a_teacher_that_is_sent_feedback_refuses_a_run_without_a_modality(name):
    # None is what an offline run records; an edited config.json may hand it to an LLM teacher.
    options = TeacherOptions(feedback=None, n_stages=3, seed=1)
    with pytest.raises(TeacherError, match="needs a feedback modality.*npbv"):
        make_teacher(name, options)


@pytest.mark.parametrize("name", ["procedural", "expert", "random"])
def test_offline_teachers_take_no_modality(name):
    assert make_teacher(name, TeacherOptions(feedback=None, n_stages=3, seed=1)).name == name


def test_argument_rules_are_explained():
    with pytest.raises(TeacherError, match="'file:VALUE'"):
        make_teacher("file", OPTIONS)
    with pytest.raises(TeacherError, match="takes no argument"):
        make_teacher("expert:hard", OPTIONS)


def test_a_teacher_whose_module_is_missing_says_so():
    register_teacher("ghost", "currigen.teachers.no_such_module:make")
    try:
        with pytest.raises(TeacherError, match="not installed"):
            make_teacher("ghost", OPTIONS)
    finally:
        del _REGISTRY["ghost"]


def test_a_new_teacher_plugs_in_with_one_register_call():
    register_teacher("mine", lambda arg, options: RandomTeacher(seed=options.seed),
                     summary="mine")  # fmt: skip
    try:
        assert isinstance(make_teacher("mine", OPTIONS), RandomTeacher)
        with pytest.raises(ValueError, match="already registered"):
            register_teacher("mine", "x:y")
    finally:
        del _REGISTRY["mine"]


@pytest.mark.parametrize("spec", ["run:runs/demo", "builtin:expert"])
def test_a_case_set_given_as_a_teacher_is_told_to_write_file_before_it(spec):
    with pytest.raises(TeacherError, match=f"write file:{spec}"):
        make_teacher(spec, TeacherOptions(feedback=None, n_stages=2, seed=0))


def test_the_file_teacher_serves_a_builtin_set_named_after_its_scheme():
    from currigen.teachers.file_teacher import make

    teacher = make("builtin:expert", TeacherOptions(feedback=None, n_stages=2, seed=0))
    assert str(teacher.path) == "builtin:expert"
