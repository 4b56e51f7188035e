"""Teachers by short name, in one place.

A teacher spec is ``NAME`` or ``NAME:ARGUMENT`` (``file:curriculum.txt``, ``replay:runs/a``).
Every teacher is a :class:`TeacherPlugin`: its factory, whether it takes an argument, a summary
for help texts, its own options (:mod:`currigen.teachers._options`) and what the core may ask
about it (does it call a language model and so need an API key, is it sent feedback, does it
wait for a person, is its argument a path). The core asks the registration, never the name.
The built-ins are listed below by ``"module:attribute"`` path,
so a teacher module (and its heavy dependencies, such as an LLM SDK) loads only if a run needs
it. A separately installed package adds one through the ``currigen.teachers`` entry point (see
:mod:`currigen._plugins` and docs/extending.md); :func:`register_teacher` adds one in-process.
"""

from __future__ import annotations

import dataclasses
import importlib
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any, Literal

from pydantic import BaseModel

from currigen._plugins import TEACHERS, PluginError, installed, load
from currigen.curriculum._protocols import Teacher, TeacherError, TeacherFactory, TeacherOptions
from currigen.teachers._options import validate_options

Argument = Literal["none", "required", "optional"]


@dataclass(frozen=True)
class TeacherPlugin:
    """A registered teacher (also what a ``currigen.teachers`` entry point names).

    Attributes:
        factory: ``factory(argument, options) -> Teacher``, or its ``"module:attribute"`` path.
        argument: ``"none"``, ``"required"`` or ``"optional"``: whether the spec takes ``:ARG``.
        summary: One line for ``--help`` texts.
        uses_llm: Whether the teacher calls a language model (and so may need an API key).
        path_argument: Whether the argument is a path (the command line makes it absolute, so
            that a run resumes from any directory).
        reads_feedback: Whether the teacher is sent feedback in a modality (``n``, ``np``,
            ``npb``: numbers, plots, behaviour images). None means the same as ``uses_llm``.
            A teacher that reads none gets no modality in its run configuration, so the
            record does not claim plots or images that were never made for it.
        options: The teacher's options: a pydantic model (see
            :class:`~currigen.teachers._options.OptionsModel`), or its ``"module:attribute"``
            path; None for a teacher without options. ``make_teacher`` validates
            ``RunConfig.teacher_options`` with it.
        asks_a_person: Whether the teacher waits for a person's reply (the live progress
            draws no spinner over their prompt; the cost of the chat is unknown).
        asks_once: Whether the teacher asks its model once for the whole curriculum (the cost
            estimate counts one request instead of one per stage).
        cases_argument: Whether the argument names cases the domain loads (checked against
            the domain and the number of stages before a run starts).
        check: ``check(argument)``, or its ``"module:attribute"`` path: checks the argument
            before a run starts (a file that must exist, a recording that must be readable)
            and raises :class:`TeacherError` or ``ValueError`` saying what is wrong.
        guide: ``"module:attribute"`` of a text that ``currigen run --teacher NAME --help``
            adds to the help (how to work with the teacher).
    """

    factory: str | TeacherFactory
    argument: Argument = "none"
    summary: str = ""
    uses_llm: bool = False
    path_argument: bool = False
    reads_feedback: bool | None = None
    options: str | type[BaseModel] | None = None
    asks_a_person: bool = False
    asks_once: bool = False
    cases_argument: bool = False
    check: str | Callable[[str], object] | None = None
    guide: str | None = None

    @property
    def feedback_modality(self) -> bool:
        """Whether runs of this teacher record a feedback modality (see ``reads_feedback``)."""
        return self.uses_llm if self.reads_feedback is None else self.reads_feedback

    def __post_init__(self) -> None:
        if self.argument not in ("none", "required", "optional"):
            raise ValueError(
                f"argument must be 'none', 'required' or 'optional', not {self.argument!r}"
            )


def _attribute(path: str | Callable) -> Any:
    """The object a ``"module:attribute"`` path names (a callable is returned as it is)."""
    if not isinstance(path, str):
        return path
    module_name, _, attr = path.partition(":")
    return getattr(importlib.import_module(module_name), attr)


_REGISTRY: dict[str, TeacherPlugin] = {}


def register_teacher(
    name: str,
    factory: str | TeacherFactory | TeacherPlugin,
    *,
    replace: bool = False,
    **fields: Any,
) -> None:
    """Make a teacher selectable by ``name`` in this process.

    ``factory`` is a whole :class:`TeacherPlugin`, or its factory with the other fields of
    :class:`TeacherPlugin` as keywords (``argument=``, ``summary=``, ``options=``, ...).
    """
    if name in _REGISTRY and not replace:
        raise ValueError(f"teacher {name!r} is already registered; pass replace=True to override")
    if isinstance(factory, TeacherPlugin):
        _REGISTRY[name] = dataclasses.replace(factory, **fields) if fields else factory
    else:
        _REGISTRY[name] = TeacherPlugin(factory, **fields)


def _installed(name: str) -> TeacherPlugin | None:
    point = installed(TEACHERS).get(name)
    if point is None:
        return None
    obj = load(point, "teacher")
    if isinstance(obj, TeacherPlugin):
        return obj
    if callable(obj):
        return TeacherPlugin(obj)
    raise PluginError(
        f"the teacher entry point {name!r} names a {type(obj).__name__}; it must name a "
        "currigen.teachers.TeacherPlugin or a factory(argument, options) -> Teacher"
    )


def teacher_plugin(name: str) -> TeacherPlugin | None:
    """The registration of ``name`` (built-in first, then installed packages), or None."""
    return _REGISTRY.get(name) or _installed(name)


def _names() -> list[str]:
    return [*_REGISTRY, *(n for n in installed(TEACHERS) if n not in _REGISTRY)]


def available_teachers() -> dict[str, str]:
    """Every teacher name and its one-line summary: built-ins, then installed ones."""
    return {name: teacher_plugin(name).summary for name in _names()}  # type: ignore[union-attr]


def split_spec(spec: str) -> tuple[str, str | None]:
    """``"file:a.txt"`` -> ``("file", "a.txt")``; ``"expert"`` -> ``("expert", None)``."""
    name, sep, arg = spec.strip().partition(":")
    return name.strip(), (arg if sep else None)


def check_spec(spec: str) -> TeacherPlugin:
    """The registration ``spec`` names; :class:`TeacherError` if there is none or the argument
    is misused."""
    name, arg = split_spec(spec)
    entry = teacher_plugin(name)
    if entry is None:
        known = []
        for n in _names():
            plugin = teacher_plugin(n)
            known.append(f"{n}:ARG" if plugin and plugin.argument == "required" else n)
        hint = ""
        if arg is not None and "file" in _names():
            # run:DIR, builtin:NAME: a set of cases, which the file teacher serves in order
            hint = f" (to train on the cases of {spec!r} in order, write file:{spec.strip()})"
        raise TeacherError(f"unknown teacher {spec!r}; choose one of: {', '.join(known)}{hint}")
    if entry.argument == "required" and not arg:
        raise TeacherError(f"teacher {name!r} needs an argument: write it as '{name}:VALUE'")
    if entry.argument == "none" and arg is not None:
        raise TeacherError(f"teacher {name!r} takes no argument; write just '{name}'")
    return entry


def teacher_uses_llm(spec: str) -> bool:
    """Whether the teacher of ``spec`` calls a language model (raises for an unknown spec)."""
    return check_spec(spec).uses_llm


def teacher_reads_feedback(spec: str) -> bool:
    """Whether the teacher of ``spec`` is sent feedback in a modality (raises if unknown)."""
    return check_spec(spec).feedback_modality


def teacher_options(spec: str, given: Mapping[str, Any] | BaseModel | None = None) -> BaseModel:
    """The options of the teacher of ``spec``: ``given`` validated by its options model.

    Raises:
        TeacherError: an unknown spec; :class:`TeacherOptionError` for options the teacher does
            not take (naming the teacher, the option and the valid ones).
    """
    entry = check_spec(spec)
    if isinstance(given, BaseModel):
        return given
    return validate_options(split_spec(spec)[0], entry, given or {})


def resolved_options(spec: str, given: Mapping[str, Any]) -> dict[str, Any]:
    """Every option of the teacher of ``spec``, the given ones and the defaults, as JSON; the
    given mapping as it is when the teacher or an option is unknown (nothing to resolve)."""
    try:
        return teacher_options(spec, given).model_dump(mode="json")
    except (RuntimeError, ValueError, TypeError, ImportError):  # TeacherError, PluginError
        return dict(given)


def check_argument(spec: str) -> None:
    """Run the ``check`` of the teacher of ``spec`` on its argument, if it has both."""
    entry = check_spec(spec)
    argument = split_spec(spec)[1]
    if entry.check is not None and argument:
        _attribute(entry.check)(argument)


def teacher_guide(name: str) -> str | None:
    """The text ``currigen run --teacher NAME --help`` adds, if the teacher has one."""
    entry = teacher_plugin(name)
    return None if entry is None or entry.guide is None else _attribute(entry.guide)


def _resolve(name: str, entry: TeacherPlugin) -> TeacherFactory:
    if callable(entry.factory):
        return entry.factory
    module_name, _, attr = entry.factory.partition(":")
    try:
        module = importlib.import_module(module_name)
    except ModuleNotFoundError as exc:
        if exc.name == module_name:
            raise TeacherError(
                f"teacher {name!r} is registered but its module {module_name} is not installed "
                "in this version of currigen"
            ) from exc
        raise TeacherError(
            f"teacher {name!r} needs the missing package {exc.name!r}; "
            'install the extra with: pip install "currigen[llm]"'
        ) from exc
    return getattr(module, attr)


def make_teacher(spec: str, options: TeacherOptions) -> Teacher:
    """Build the teacher that ``spec`` names.

    Args:
        spec: ``NAME`` or ``NAME:ARGUMENT``, e.g. ``"procedural"``, ``"file:cur.txt"``.
        options: Run-level options (feedback modality, stages, seed) and the teacher's own
            (``teacher_options``, validated here with the model the teacher declares).

    Raises:
        TeacherError: unknown name, bad argument or options, or the teacher cannot be built.
    """
    entry = check_spec(spec)
    name, arg = split_spec(spec)
    if entry.feedback_modality and options.feedback is None:
        # None is what an offline run records; a teacher that is sent feedback cannot run on it.
        raise TeacherError(
            f"the {name!r} teacher is sent stage feedback, so it needs a feedback modality, "
            "not none; set feedback to n, np, npb, nv, npv or npbv (--feedback)"
        )
    own = teacher_options(spec, options.teacher_options)
    return _resolve(name, entry)(arg, dataclasses.replace(options, teacher_options=own))


#: The teacher of a run that names none, and of one that gives only provider settings.
DEFAULT_TEACHER = "procedural"
DEFAULT_LLM_TEACHER = "llm"

_BUILTINS: tuple[tuple[str, TeacherPlugin], ...] = (
    (
        "procedural",
        TeacherPlugin(
            "currigen.teachers.procedural:make",
            argument="optional",
            options="currigen.teachers.procedural:ProceduralOptions",
            check="currigen.teachers.procedural:check",
            summary="offline adaptive teacher: screens candidate cases on the live archive "
            "(procedural:v1 = the first version)",
        ),
    ),
    (
        "expert",
        TeacherPlugin(
            "currigen.teachers.expert:make", summary="fixed hand-designed curriculum (navigation)"
        ),
    ),
    (
        "random",
        TeacherPlugin(
            "currigen.teachers.random_teacher:make",
            summary="random valid cases from the domain's generator",
        ),
    ),
    (
        "file",
        TeacherPlugin(
            "currigen.teachers.file_teacher:make",
            argument="required",
            path_argument=True,
            cases_argument=True,
            check="currigen.teachers.file_teacher:check",
            summary="fixed curriculum read from a case file, in order",
        ),
    ),
    (
        "llm",
        TeacherPlugin(
            "currigen.teachers.llm:make",
            uses_llm=True,
            options="currigen.teachers._chat_options:LLMOptions",
            summary="interactive LLM teacher with stage feedback",
        ),
    ),
    (
        "llm-static",
        TeacherPlugin(
            "currigen.teachers.llm_static:make",
            uses_llm=True,
            asks_once=True,
            options="currigen.teachers._chat_options:LLMOptions",
            summary="one LLM request for the whole curriculum, no feedback",
        ),
    ),
    (
        "hybrid",
        TeacherPlugin(
            "currigen.teachers.hybrid:make",
            uses_llm=True,
            options="currigen.teachers.hybrid:HybridOptions",
            summary="the LLM proposes --candidates cases per answer, the procedural screen picks",
        ),
    ),
    (
        "manual",
        TeacherPlugin(
            "currigen.teachers.manual:make",
            reads_feedback=True,
            asks_a_person=True,
            options="currigen.teachers.manual:ManualOptions",
            guide="currigen.teachers.manual:GUIDE",
            summary="you carry the messages to a chat window and paste the answers back",
        ),
    ),
    (
        "replay",
        TeacherPlugin(
            "currigen.teachers.replay:make",
            argument="required",
            path_argument=True,
            reads_feedback=True,
            check="currigen.teachers.replay:check",
            summary="play back the responses recorded in a run directory",
        ),
    ),
)

for _name, _plugin in _BUILTINS:
    _REGISTRY[_name] = _plugin
