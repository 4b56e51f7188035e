"""Teachers: curriculum designers selectable by a short name.

``make_teacher("procedural", options)`` builds one; ``available_teachers()`` lists them. Every
teacher implements :class:`currigen.curriculum.Teacher`. The offline ones (``procedural``,
``expert``, ``random``, ``file:PATH``) need no network; ``llm``, ``llm-static``, ``manual`` and
``replay:DIR`` talk to (or stand in for) a language model.
"""

from currigen.teachers._base import TeacherBase
from currigen.teachers._registry import (
    available_teachers,
    check_spec,
    make_teacher,
    register_teacher,
    split_spec,
)

__all__ = [
    "TeacherBase",
    "available_teachers",
    "check_spec",
    "make_teacher",
    "register_teacher",
    "split_spec",
]
