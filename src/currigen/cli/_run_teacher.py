"""The teacher of ``currigen run`` from its flags: the spec, the teacher's options, the provider.

``--teacher-option KEY=VALUE`` sets any option the teacher declares; ``--prompt``,
``--candidates`` and ``--manual-timeout`` are sugar for the options ``prompt``, ``candidates``
and ``timeout_s``. The provider flags (``--provider``, ``--model``, ..., and
``--provider-option KEY=VALUE`` for any other setting) make the ``provider`` option of a
teacher that calls a language model. The teacher validates the whole mapping itself; this module
only collects it and names the flags in the errors.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import click
from pydantic import ValidationError

from currigen.cli._errors import USAGE, CommandError
from currigen.cli._run_flags import ProviderFlags, TeacherFlags


def _provider(llm: ProviderFlags, pairs: dict[str, Any]) -> dict | None:
    """The provider settings the flags give (None when no provider flag is given).

    --model, --base-url and --api-key-env belong to a named provider; the options
    (--thinking-budget, --provider-option, ...) alone mean the default provider and the paper's
    model.
    """
    from currigen.llm import option_fields

    options = {**option_fields(**llm.options()), **pairs}
    if llm.provider is None:
        if llm.model or llm.base_url or llm.api_key_env:
            raise click.UsageError("--model, --base-url and --api-key-env need --provider")
        return options or None  # completed by _llm_settings once the teacher is known
    if not llm.model:
        raise click.UsageError(f"--provider {llm.provider} needs --model NAME")
    fixed = {
        "provider": llm.provider,
        "model": llm.model,
        "base_url": llm.base_url,
        "api_key_env": llm.api_key_env,
    }
    return {**{k: v for k, v in fixed.items() if v is not None}, **options}


def _llm_settings(raw: dict | None, spec: str) -> dict | None:
    """The provider settings of an LLM teacher (anthropic and the paper's model by default);
    provider flags for a teacher that calls no model are an error."""
    from currigen.llm import DEFAULT_PROVIDER, PAPER_MODEL
    from currigen.teachers import teacher_uses_llm

    if not teacher_uses_llm(spec):
        if raw is not None:
            raise click.UsageError(
                f"the provider flags (--provider, --model, --base-url, --thinking-budget, "
                f"--provider-option, ...) apply to the teachers that call a language model, not "
                f"to {spec!r}"
            )
        return None
    raw = dict(raw or {})
    if raw.get("provider") is None:
        raw["provider"], raw["model"] = DEFAULT_PROVIDER, PAPER_MODEL
    first = {k: raw.pop(k) for k in ("provider", "model", "base_url", "api_key_env") if k in raw}
    return {**first, **raw}


def validated(provider: dict):
    """``ProviderSettings`` of ``provider``, or an error naming every problem."""
    from currigen.llm import ProviderSettings

    try:
        return ProviderSettings(**provider)
    except ValidationError as exc:
        problems = "; ".join(e["msg"].removeprefix("Value error, ") for e in exc.errors())
        raise CommandError(f"invalid provider settings: {problems}", USAGE) from None


def _teacher_spec(teacher: str | None, provider: dict | None) -> str:
    from currigen.teachers import DEFAULT_LLM_TEACHER, DEFAULT_TEACHER, check_spec, split_spec

    if teacher is None:
        return DEFAULT_LLM_TEACHER if provider else DEFAULT_TEACHER
    plugin = check_spec(teacher)
    name, arg = split_spec(teacher)
    if plugin.path_argument and arg:
        # Absolute, so that `currigen resume` works from any directory.
        return f"{name}:{absolute(arg)}"
    return teacher


def absolute(spec: str) -> str:
    """A path, or the folder of a ``run:DIR`` spec, made absolute."""
    from currigen.curriculum import RUN_PREFIX, run_dir_of

    if spec.startswith("builtin:"):  # a set the domain ships, not a path
        return spec
    prefix = RUN_PREFIX if spec.startswith(RUN_PREFIX) else ""
    return prefix + str(Path(run_dir_of(spec)).expanduser().resolve())


def _options(teaching: TeacherFlags) -> tuple[dict[str, Any], dict[str, str]]:
    """The teacher options the flags give, and which flag gave each."""
    from currigen.teachers import TeacherOptionError, parse_pairs

    sugar = teaching.sugar()
    generic = parse_pairs(teaching.teacher_option)
    twice = sorted(set(sugar) & set(generic))
    if twice:
        flags = ", ".join(f"{teaching.SUGAR[k]} and --teacher-option {k}" for k in twice)
        raise TeacherOptionError(f"{flags} set the same teacher option; give it once")
    source = {k: teaching.SUGAR[k] for k in sugar}
    return {**sugar, **generic}, source


def teacher_config(teaching: TeacherFlags, llm: ProviderFlags) -> tuple[str, dict, dict | None]:
    """``(spec, teacher_options, provider settings)`` of the run, validated by the teacher.

    Raises:
        TeacherError: an unknown teacher, or options it does not take (naming the flag).
    """
    from currigen.teachers import TeacherOptionError, parse_pairs, recorded, teacher_options

    options, source = _options(teaching)
    raw = _provider(llm, parse_pairs(llm.provider_option, "--provider-option"))
    spec = _teacher_spec(teaching.teacher, raw or options.get("provider"))
    if "provider" in options:
        if raw is not None:
            raise TeacherOptionError(
                "--teacher-option provider and the provider flags both give the provider "
                "settings; use one of them"
            )
        settings = options["provider"]
    else:
        settings = _llm_settings(raw, spec)
    if settings is not None:
        validated(settings)  # a bad combination fails here, with the provider's own words
        options["provider"] = settings
    try:
        own = teacher_options(spec, options)
    except TeacherOptionError as exc:
        # Name the flag behind each offending option that a sugar flag set.
        flags = [f"{source[o]} sets option {o!r}" for o in exc.options if o in source]
        hint = f" ({'; '.join(flags)})" if flags else ""
        raise TeacherOptionError(f"{exc}{hint}", exc.options) from None
    return spec, recorded(own), settings
