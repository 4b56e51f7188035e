"""Teachers by short name.

A teacher spec is ``NAME`` or ``NAME:ARGUMENT`` (``file:curriculum.txt``, ``replay:runs/a``).
Factories are registered by ``"module:attribute"`` path and imported only when used, so a
teacher module (and its heavy dependencies, such as an LLM SDK) loads only if a run needs it,
and a new teacher plugs in with one :func:`register_teacher` call and no edit here.
"""

from __future__ import annotations

import importlib
from dataclasses import dataclass

from currigen.curriculum._protocols import Teacher, TeacherError, TeacherFactory, TeacherOptions


@dataclass(frozen=True)
class _Entry:
    target: str | TeacherFactory
    argument: str  # "none", "required" or "optional"
    summary: str


_REGISTRY: dict[str, _Entry] = {}


def register_teacher(
    name: str,
    factory: str | TeacherFactory,
    *,
    argument: str = "none",
    summary: str = "",
    replace: bool = False,
) -> None:
    """Make a teacher selectable by ``name``.

    Args:
        name: Short name used in specs (``"procedural"``).
        factory: ``factory(argument, options) -> Teacher``, or its ``"module:attribute"`` path.
        argument: ``"none"``, ``"required"`` or ``"optional"``: whether the spec takes ``:ARG``.
        summary: One line for ``--help`` texts.
        replace: Allow replacing an existing registration.
    """
    if argument not in ("none", "required", "optional"):
        raise ValueError(f"argument must be 'none', 'required' or 'optional', not {argument!r}")
    if name in _REGISTRY and not replace:
        raise ValueError(f"teacher {name!r} is already registered; pass replace=True to override")
    _REGISTRY[name] = _Entry(factory, argument, summary)


def available_teachers() -> dict[str, str]:
    """Registered names and their one-line summaries, in registration order."""
    return {name: entry.summary for name, entry in _REGISTRY.items()}


def split_spec(spec: str) -> tuple[str, str | None]:
    """``"file:a.txt"`` -> ``("file", "a.txt")``; ``"expert"`` -> ``("expert", None)``."""
    name, sep, arg = spec.strip().partition(":")
    return name.strip(), (arg if sep else None)


def check_spec(spec: str) -> None:
    """Raise :class:`TeacherError` if ``spec`` names no teacher or misuses its argument."""
    name, arg = split_spec(spec)
    entry = _REGISTRY.get(name)
    if entry is None:
        known = ", ".join(
            f"{n}:ARG" if e.argument == "required" else n for n, e in _REGISTRY.items()
        )
        raise TeacherError(f"unknown teacher {spec!r}; choose one of: {known}")
    if entry.argument == "required" and not arg:
        raise TeacherError(f"teacher {name!r} needs an argument: write it as '{name}:VALUE'")
    if entry.argument == "none" and arg is not None:
        raise TeacherError(f"teacher {name!r} takes no argument; write just '{name}'")


def _resolve(name: str, entry: _Entry) -> TeacherFactory:
    if callable(entry.target):
        return entry.target
    module_name, _, attr = entry.target.partition(":")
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
        options: Run-level options (feedback modality, stages, seed, provider settings).

    Raises:
        TeacherError: unknown name, bad argument, or the teacher cannot be built.
    """
    check_spec(spec)
    name, arg = split_spec(spec)
    return _resolve(name, _REGISTRY[name])(arg, options)


_BUILTINS: tuple[tuple[str, str, str, str], ...] = (
    (
        "procedural",
        "currigen.teachers.procedural:make",
        "none",
        "offline adaptive teacher: picks the candidate case that is learnable now",
    ),
    (
        "expert",
        "currigen.teachers.expert:make",
        "none",
        "fixed hand-designed curriculum (navigation)",
    ),
    (
        "random",
        "currigen.teachers.random_teacher:make",
        "none",
        "random valid cases from the domain's generator",
    ),
    (
        "file",
        "currigen.teachers.file_teacher:make",
        "required",
        "fixed curriculum read from a case file, in order",
    ),
    ("llm", "currigen.teachers.llm:make", "none", "interactive LLM teacher with stage feedback"),
    (
        "llm-static",
        "currigen.teachers.llm_static:make",
        "none",
        "one LLM request for the whole curriculum, no feedback",
    ),
    (
        "manual",
        "currigen.teachers.manual:make",
        "none",
        "you carry the messages to a chat window and paste the answers back",
    ),
    (
        "replay",
        "currigen.teachers.replay:make",
        "required",
        "play back the responses recorded in a run directory",
    ),
)

for _name, _target, _argument, _summary in _BUILTINS:
    register_teacher(_name, _target, argument=_argument, summary=_summary)
