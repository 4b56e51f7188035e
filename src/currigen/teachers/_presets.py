"""Prompt presets: folders of Jinja templates, one per message kind, checked before they are used.

A preset is a folder holding one template per message kind (:data:`TEMPLATES`: ``system.md``,
``context.md``, ``feedback.md``, ``repair.md``, ``static.md``), partials whose names start with
``_`` (pulled in with ``{% include "_reminder.md" %}``), and an optional ``preset.toml``::

    description = "one line shown by --help and in the report"
    domains = ["navigation"]   # the domains its wording is written for; absent = any domain

The built-in presets are ``currigen/prompts/guided`` (a richer text that fills itself from any
domain's description) and those the built-in domain plug-ins ship, whose wording is the
domain's: navigation's ``paper`` (the paper's prompts, in our words), found through the domain
registry (:func:`currigen.domains.domain_presets`). ``--prompt DIR`` uses a folder of your own;
copy a built-in one to start (``docs/prompts.md`` lists every value a template gets).

Templates are Jinja with ``StrictUndefined``: a value a template uses but is not given fails
loudly instead of leaking ``{{ name }}`` to a model. :meth:`PromptPreset.check` goes further
before a run starts: every template a teacher needs must exist and parse, may use only the values
it is given, and must use the values its message cannot do without (the quality numbers of a
feedback message, the problems of a repair message, ...). Each error names the file and the
value. The feedback modality is the string ``feedback`` (``n``, ``np``, ``npb``): one letter per
kind of feedback, so a template asks ``{% if "b" in feedback %}`` and a new modality letter needs
no new files.
"""

from __future__ import annotations

import json
import re
import tomllib
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from importlib import resources
from importlib.resources.abc import Traversable
from pathlib import Path
from typing import Any

from currigen._atomic import atomic_write_text

CORE_PRESETS = ("guided",)
"""Presets shipped in ``currigen/prompts/``: their wording is no domain's."""

DEFAULT_PRESET = "paper"
"""The preset of a run that names none (the teacher option ``prompt``): the paper's, which the
navigation plug-in ships."""


def builtin_presets() -> dict[str, Traversable]:
    """Every built-in preset by name: the domain plug-ins' first, then the core's."""
    from currigen.domains import domain_presets

    core = {name: resources.files("currigen") / "prompts" / name for name in CORE_PRESETS}
    return {**domain_presets(), **core}


def __getattr__(name: str) -> Any:
    # BUILTIN_PRESETS is computed on first use, so importing this module does not import the
    # domain registry (``--help`` stays fast).
    if name == "BUILTIN_PRESETS":
        return tuple(builtin_presets())
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


class PromptError(ValueError):
    """A prompt preset cannot be used; the message names the file, the value and the fix."""


@dataclass(frozen=True)
class TemplateSpec:
    """One message template: the values it is given and those it must use.

    Attributes:
        purpose: What the message is for (shown in errors).
        values: Values given to this template in addition to :data:`COMMON_VALUES`.
        required: Values the template must use, with why.
    """

    purpose: str
    values: frozenset[str] = frozenset()
    required: Mapping[str, str] | None = None


COMMON_VALUES = frozenset(
    {
        "domain",  # domain name, e.g. "navigation"
        "feedback",  # modality letters: "n", "np", "npb", and with v "nv", "npv", "npbv"
        "n_stages",  # stages of the run (= cases of the curriculum)
        "case_key",  # JSON key of the case ("grid")
        "case_noun",  # "arena"
        "case_nouns",  # "arenas"
        "a_case_noun",  # "an arena"
        "unit",  # unit of quality ("metres")
        "optimal_below",  # quality threshold for optimal, as text ("0.1")
        "solid_below",  # quality threshold for solid, as text ("0.3")
        "task",  # DomainDescription.task
        "quality",  # DomainDescription.quality
        "case_format",  # DomainDescription.case_format
        "constraints",  # list of hard constraints (DomainDescription.constraints)
        "advice",  # list of soft advice (DomainDescription.advice)
        "example_case",  # one valid case text
        "texts",  # DomainDescription.texts: the domain's own words (picture keys, ...)
        "candidates",  # cases asked for per answer: 1, or K for the hybrid teacher
    }
)
"""Values every template is given."""

TEMPLATES: dict[str, TemplateSpec] = {
    "system": TemplateSpec("the system prompt (empty: none is sent)"),
    "context": TemplateSpec(
        "the contextualization, asking for the first case",
        frozenset({"first_name"}),
        {"case_key": "the model must be told the key of the case in its answer"},
    ),
    "feedback": TemplateSpec(
        "the feedback after a stage, asking for the next case",
        frozenset(
            {
                "stage",
                "next_stage",
                "next_name",
                "cases",
                "newest",
                "mean_quality",
                "screen",
                "validation",
            }
        ),
        {
            "newest": "the feedback must give the quality on the newest case",
            "cases": "the feedback must give the quality on every case of the bag",
            "mean_quality": "the feedback must give the mean quality over the bag",
        },
    ),
    "repair": TemplateSpec(
        "the request to correct a rejected answer",
        frozenset({"problems", "rows", "attempt", "max_attempts", "target", "case_name"}),
        {"problems": "a correction must say what was wrong"},
    ),
    "static": TemplateSpec(
        "the static teacher's request for the whole curriculum",
        frozenset(),
        {
            "case_key": "the model must be told the key of each case",
            "n_stages": "the model must be told how many cases to write",
        },
    ),
}
"""Every message template a teacher may need, by file stem. A new kind of message (e.g. a
teacher that proposes several candidates) adds an entry here and a file to each preset."""

_VARIABLE_HINT = "(docs/prompts.md lists them)"


@dataclass(frozen=True)
class PromptPreset:
    """A loaded preset: its template sources, ready to check and render.

    Attributes:
        name: ``paper``, ``guided``, or the folder it was read from.
        sources: File name -> template text, for every ``.md`` file of the folder.
        description: One line from ``preset.toml``.
        domains: Domains its wording is written for; empty means any domain.
    """

    name: str
    sources: Mapping[str, str]
    description: str = ""
    domains: tuple[str, ...] = ()

    @property
    def builtin(self) -> bool:
        return self.name in builtin_presets()

    def check(self, templates: Iterable[str], *, domain: str | None = None) -> None:
        """Raise :class:`PromptError` unless every template in ``templates`` can be rendered.

        Args:
            templates: File stems the teacher will render (keys of :data:`TEMPLATES`).
            domain: The run's domain, checked against ``preset.toml``'s ``domains``.
        """
        if domain is not None and self.domains and domain not in self.domains:
            raise PromptError(
                f"the prompt preset {self.name!r} is written for the "
                f"{', '.join(self.domains)} domain, not {domain!r}; use --prompt guided (any "
                "domain) or a folder of your own"
            )
        env = self._environment()
        for stem in templates:
            spec = TEMPLATES[stem]
            used = self._variables(env, f"{stem}.md", ())
            unknown = sorted(used - COMMON_VALUES - spec.values)
            if unknown:
                known = ", ".join(sorted(COMMON_VALUES | spec.values))
                raise PromptError(
                    f"{self._where(stem)} uses {{{{ {unknown[0]} }}}}, which {stem}.md is not "
                    f"given; it may use: {known} {_VARIABLE_HINT}"
                )
            for value, why in (spec.required or {}).items():
                if value not in used:
                    raise PromptError(
                        f"{self._where(stem)} never uses {{{{ {value} }}}}: {why}; add it to "
                        f"{stem}.md ({spec.purpose})"
                    )

    def render(self, stem: str, **values: object) -> str:
        """The filled template ``stem``, tidied: no trailing spaces, at most one blank line."""
        env = self._environment()
        try:
            text = env.get_template(f"{stem}.md").render(**values)
        except Exception as exc:  # jinja2's errors, raised with the template's name attached
            raise PromptError(f"{self._where(stem)} cannot be filled: {exc}") from exc
        return tidy(text)

    def _where(self, stem: str) -> str:
        if self.builtin:
            return f"the {self.name!r} prompt preset's {stem}.md"
        return str(Path(self.name) / f"{stem}.md")

    def _environment(self):
        import jinja2

        env = jinja2.Environment(
            loader=jinja2.DictLoader(dict(self.sources)),
            undefined=jinja2.StrictUndefined,
            trim_blocks=True,
            lstrip_blocks=True,
            keep_trailing_newline=True,
            autoescape=False,
        )
        env.filters["json"] = lambda value: json.dumps(value, ensure_ascii=False)
        return env

    def _variables(self, env, file: str, seen: Sequence[str]) -> set[str]:
        """Values ``file`` and the partials it includes use (names a template sets excluded)."""
        import jinja2
        from jinja2 import meta

        stem = file.removesuffix(".md")
        if file not in self.sources:
            if seen:
                raise PromptError(f"{self._where(seen[-1])} includes {file}, which is missing")
            raise PromptError(
                f"{self._where(stem)} is missing: every prompt folder needs "
                f"{', '.join(f'{t}.md' for t in TEMPLATES)} ({TEMPLATES[stem].purpose})"
                if stem in TEMPLATES
                else f"{self._where(stem)} is missing"
            )
        try:
            tree = env.parse(self.sources[file])
        except jinja2.TemplateSyntaxError as exc:
            raise PromptError(
                f"{self._where(stem)}, line {exc.lineno}: template syntax error: {exc.message}"
            ) from exc
        used = set(meta.find_undeclared_variables(tree))
        for included in meta.find_referenced_templates(tree):
            if included is None:
                raise PromptError(f"{self._where(stem)} includes a template by a computed name")
            if included not in seen:
                used |= self._variables(env, included, (*seen, stem))
        return used


def tidy(text: str) -> str:
    """Strip trailing spaces and runs of blank lines that conditional blocks leave behind."""
    lines = [line.rstrip() for line in text.strip().splitlines()]
    return re.sub(r"\n{3,}", "\n\n", "\n".join(lines)) + "\n"


def load_preset(spec: str) -> PromptPreset:
    """The preset ``spec`` names: a built-in name or a folder of templates.

    Raises:
        PromptError: no such preset or folder, or an unreadable ``preset.toml``.
    """
    builtin = builtin_presets()
    if spec in builtin:
        folder = builtin[spec]
        sources = {
            p.name: p.read_text(encoding="utf-8")
            for p in folder.iterdir()
            if p.name.endswith(".md")
        }
        meta = folder / "preset.toml"
        return _preset(spec, sources, meta.read_text(encoding="utf-8"), "preset.toml")
    path = Path(spec).expanduser()
    if not path.is_dir():
        raise PromptError(
            f"--prompt {spec!r} is neither a built-in preset ({', '.join(builtin)}) nor "
            "a folder of templates; copy one with `currigen prompt copy paper DIR`"
        )
    sources = {p.name: p.read_text(encoding="utf-8") for p in sorted(path.glob("*.md"))}
    meta = path / "preset.toml"
    text = meta.read_text(encoding="utf-8") if meta.exists() else ""
    return _preset(str(path.resolve()), sources, text, str(meta))


def _preset(name: str, sources: dict[str, str], toml_text: str, where: str) -> PromptPreset:
    try:
        meta = tomllib.loads(toml_text) if toml_text else {}
    except tomllib.TOMLDecodeError as exc:
        raise PromptError(f"{where} is not valid TOML: {exc}") from exc
    unknown = sorted(set(meta) - {"description", "domains"})
    if unknown:
        raise PromptError(f"{where}: unknown key {unknown[0]!r}; known: description, domains")
    domains = meta.get("domains", [])
    if not isinstance(domains, list) or not all(isinstance(d, str) for d in domains):
        raise PromptError(f'{where}: domains must be a list of names, e.g. ["navigation"]')
    return PromptPreset(name, sources, str(meta.get("description", "")), tuple(domains))


def save_preset(preset: PromptPreset, folder: Path) -> None:
    """Write the preset's files into ``folder`` (a run's snapshot, or a copy to edit)."""
    folder.mkdir(parents=True, exist_ok=True)
    for file, text in preset.sources.items():
        atomic_write_text(folder / file, text)  # a run's snapshot: whole files only
    meta = {"description": preset.description, "domains": list(preset.domains)}
    lines = [f"description = {json.dumps(meta['description'])}"]
    if preset.domains:
        lines.append(f"domains = {json.dumps(meta['domains'])}")
    atomic_write_text(folder / "preset.toml", "\n".join(lines) + "\n")
