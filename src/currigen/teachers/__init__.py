"""Teachers: curriculum designers selectable by a short name.

``make_teacher("procedural", options)`` builds one; ``available_teachers()`` lists them. Every
teacher implements :class:`currigen.curriculum.Teacher`. The offline ones (``procedural``,
``expert``, ``random``, ``file:PATH``) need no network; ``llm``, ``llm-static``, ``manual`` and
``replay:DIR`` talk to (or stand in for) a language model.

Writing a teacher:
    Subclass :class:`TeacherBase` (or implement :class:`currigen.curriculum.Teacher`), give it a
    ``name`` and a factory ``make(argument, options) -> Teacher``; declare its own options, if
    any, as an :class:`OptionsModel` (the factory gets them validated, in
    ``options.teacher_options``; ``--teacher-option KEY=VALUE`` sets them), and register it: from a
    separate package with a ``currigen.teachers`` entry point naming a :class:`TeacherPlugin`
    (docs/extending.md walks through it), or in-process with :func:`register_teacher`. The
    built-ins are listed by module path in ``_registry.py``.

    * ``first_case(context)`` gets the :class:`~currigen.curriculum.TeacherContext`: the domain
      and its :class:`~currigen.curriculum.DomainDescription` (task, quality, format,
      constraints, advice, example), the number of stages and the feedback modality.
    * ``next_case(feedback)`` gets a :class:`~currigen.curriculum.StageFeedback` (``None`` in
      batch administration): per-case quality and fitness, mean, newest, and the PNGs;
      ``feedback.images()`` picks those the modality sends.
    * Return a :class:`~currigen.curriculum.CaseProposal`. A teacher that reads free text
      fills ``raw`` and, if the response could not be read, ``problems`` (the case text may be
      empty). The loop checks the case with the domain and calls ``revise(rejection)`` up to
      ``repair_tries`` times; return None if the teacher cannot revise.
    * A teacher that sets ``logs_transcript = True`` records its own messages with
      ``context.transcript.append(stage=..., role=..., kind=..., text=..., images=...,
      usage=..., attempt=...)``, where ``stage`` is the last completed stage (0 before the
      first). Otherwise the loop records a plain summary of feedback and answers.
    * ``restore(history)`` brings a resumed teacher to where it was: ``history.proposals``
      are its accepted answers, ``history.feedbacks`` the feedback it was given and
      ``history.transcript`` the messages kept (those of unanswered exchanges are dropped).
"""

from currigen.teachers._base import TeacherBase
from currigen.teachers._options import (
    OptionsModel,
    TeacherOptionError,
    options_model,
    parse_pairs,
    recorded,
)
from currigen.teachers._registry import (
    DEFAULT_LLM_TEACHER,
    DEFAULT_TEACHER,
    TeacherPlugin,
    available_teachers,
    check_argument,
    check_spec,
    make_teacher,
    register_teacher,
    resolved_options,
    split_spec,
    teacher_guide,
    teacher_options,
    teacher_plugin,
    teacher_reads_feedback,
    teacher_uses_llm,
)

__all__ = [
    "DEFAULT_LLM_TEACHER",
    "DEFAULT_TEACHER",
    "OptionsModel",
    "TeacherBase",
    "TeacherOptionError",
    "TeacherPlugin",
    "available_teachers",
    "check_argument",
    "check_spec",
    "make_teacher",
    "options_model",
    "parse_pairs",
    "recorded",
    "register_teacher",
    "resolved_options",
    "split_spec",
    "teacher_guide",
    "teacher_options",
    "teacher_plugin",
    "teacher_reads_feedback",
    "teacher_uses_llm",
]
