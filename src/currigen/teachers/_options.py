"""A teacher's own options: declared by the teacher, validated by it, opaque to the core.

A teacher declares its options as a pydantic model (:class:`OptionsModel`, which forbids
unknown keys) and names it in its :class:`~currigen.teachers.TeacherPlugin`. The run
configuration carries them as one mapping, ``RunConfig.teacher_options``; the command line
fills it with ``--teacher-option KEY=VALUE`` (and sugar flags such as ``--candidates``), a
campaign method with its ``teacher_options`` table. The factory gets the validated model in
``TeacherOptions.teacher_options``. So a new teacher option is one field in one file::

    class Options(OptionsModel):
        steps: int = Field(1, ge=1, description="mutations per stage")

    TEACHER = TeacherPlugin(factory=make, options=Options)

The record keeps what was given (``exclude_unset``), so a default that changes later does not
make an old run look different, and a run states only the options somebody chose.
"""

from __future__ import annotations

import importlib
import json
from collections.abc import Iterable, Mapping
from typing import TYPE_CHECKING, Any, Self

from pydantic import BaseModel, ConfigDict, ValidationError

from currigen.curriculum._protocols import TeacherError

if TYPE_CHECKING:
    from currigen.teachers._registry import TeacherPlugin


class OptionsModel(BaseModel):
    """Base of a teacher's options: unknown keys are errors, values are frozen."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    @classmethod
    def of(cls, options: Any, teacher: str = "this") -> Self:
        """The options in ``options.teacher_options`` (a :class:`TeacherOptions`) as this
        model: as they are when ``make_teacher`` validated them, else validated now (a
        factory called directly, e.g. by a test, gets a mapping)."""
        given = options.teacher_options
        if isinstance(given, cls):
            return given
        return validate_model(teacher, cls, given or {})  # type: ignore[return-value]


class NoOptions(OptionsModel):
    """The options of a teacher that declares none."""


class TeacherOptionError(TeacherError):
    """Options that the teacher they are given to does not take; the message names the teacher,
    the option and the valid ones.

    Attributes:
        options: The offending options' names (empty when the mapping as a whole is wrong).
    """

    def __init__(self, message: str, options: tuple[str, ...] = ()):
        super().__init__(message)
        self.options = options


def options_model(plugin: TeacherPlugin) -> type[BaseModel]:
    """The options model ``plugin`` declares (loaded from its ``module:attribute`` path)."""
    declared = plugin.options
    if declared is None:
        return NoOptions
    if isinstance(declared, str):
        module, _, attr = declared.partition(":")
        declared = getattr(importlib.import_module(module), attr)
    if not (isinstance(declared, type) and issubclass(declared, BaseModel)):
        raise TypeError(f"a teacher's options must be a pydantic model class, not {declared!r}")
    return declared


def option_names(model: type[BaseModel]) -> str:
    """``candidates, prompt, provider`` (or ``none``) for messages."""
    return ", ".join(model.model_fields) or "none"


def validate_options(name: str, plugin: TeacherPlugin, given: Mapping[str, Any]) -> BaseModel:
    """``given`` validated by the options model of teacher ``name``.

    Raises:
        TeacherOptionError: naming the teacher, each offending option and the valid ones.
    """
    return validate_model(name, options_model(plugin), given)


def validate_model(name: str, model: type[BaseModel], given: Mapping[str, Any]) -> BaseModel:
    """``given`` validated by ``model``, the options model of teacher ``name``.

    Raises:
        TeacherOptionError: as :func:`validate_options`.
    """
    try:
        return model.model_validate(dict(given))
    except ValidationError as exc:
        bad = tuple(dict.fromkeys(str(e["loc"][0]) for e in exc.errors() if e["loc"]))
        raise TeacherOptionError(_explain(name, model, exc), bad) from None


def _explain(name: str, model: type[BaseModel], exc: ValidationError) -> str:
    problems = []
    for error in exc.errors(include_input=False):
        option = ".".join(str(p) for p in error["loc"]) or "options"
        if error["type"] == "extra_forbidden":
            problems.append(f"teacher {name!r} has no option {option!r}")
        else:
            message = error["msg"].removeprefix("Value error, ")
            problems.append(f"teacher {name!r}, option {option!r}: {message}")
    return "; ".join(problems) + f" (the options of {name!r}: {option_names(model)})"


def recorded(options: BaseModel) -> dict[str, Any]:
    """What ``RunConfig.teacher_options`` keeps of validated options: the ones given."""
    return options.model_dump(mode="json", exclude_unset=True)


def parse_pairs(pairs: Iterable[str], flag: str = "--teacher-option") -> dict[str, Any]:
    """``["candidates=4", "provider={...}"]`` -> ``{"candidates": "4", "provider": {...}}``.

    A value stays text (the options model converts ``"4"`` to 4 and ``"true"`` to True)
    unless it starts with ``{`` or ``[``: then it is JSON, for options that are mappings or
    lists.

    Raises:
        TeacherOptionError: a pair without ``=``, an empty key, or a value that is not JSON.
    """
    out: dict[str, Any] = {}
    for pair in pairs:
        key, sep, value = pair.partition("=")
        key = key.strip().replace("-", "_")
        if not sep or not key:
            raise TeacherOptionError(f"{flag} {pair!r}: write KEY=VALUE, e.g. {flag} candidates=4")
        value = value.strip()
        if value.startswith(("{", "[")):
            try:
                out[key] = json.loads(value)
            except json.JSONDecodeError as exc:
                raise TeacherOptionError(f"{flag} {key}: the value is not JSON ({exc})") from None
        else:
            out[key] = value
    return out
