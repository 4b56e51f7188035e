"""Campaign files: the TOML description of an experiment and its expansion into runs.

A campaign is a set of *methods* (a teacher plus its options), each repeated ``repetitions`` times
with fixed seeds, optionally followed by a *batch* variant of every finished progressive run
(RQ2 of the paper: the same cases, trained once in a single stage). The file is validated with
pydantic models that forbid unknown keys, and every error names the file and the field.

Example::

    [campaign]
    name = "smoke"
    repetitions = 2
    stages = 3
    evaluations = 300
    seed = 1

    [batch]
    evaluations = "equal-episodes"

    [[methods]]
    name = "expert"
    teacher = "expert"

    [[methods]]
    name = "hybrid-6"
    teacher = "hybrid"
    model = "claude-sonnet-4-5"
    teacher_options = { candidates = 6 }
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Annotated, Any, Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator, model_validator

from currigen._legacy import upgrade_run_config
from currigen.curriculum._config import (
    MAX_BATCH_EVALUATIONS,
    MAX_EVALUATIONS,
    MAX_SEED,
    MAX_STAGES,
)
from currigen.curriculum._protocols import Feedback
from currigen.experiments._effects import DEFAULT_MARGIN

#: Evaluations of the paper's batch runs (its §4 says 40,000).
PAPER_BATCH_EVALUATIONS = 40_000

#: Bounds that keep a typo from hanging the loader or failing late; seeds, stages and
#: evaluations have the bounds of a run (``currigen.curriculum.MAX_SEED`` ...), so a campaign
#: accepts exactly what ``currigen run`` does. The paper's design has 10 repetitions.
MAX_REPETITIONS = 1000

Seed = Annotated[int, Field(ge=0, le=MAX_SEED)]


class CampaignError(ValueError):
    """A campaign file that cannot be read or validated; the message names file and field."""


class _Strict(BaseModel):
    # strict: TOML has real integers and booleans, so "3" or true for a count is a mistake,
    # not something to convert.
    model_config = ConfigDict(extra="forbid", frozen=True, strict=True)


class MethodSpec(_Strict):
    """One compared method: a teacher and the run options that differ from the defaults.

    Attributes:
        name: Short identifier, used in folder names, tables and figures (``[a-z0-9_-]``).
        label: Display name in figures and tables; defaults to ``name``.
        teacher: Teacher spec as ``currigen run`` takes it (``expert``, ``random``,
            ``procedural``, ``llm``, ``llm-static``, ``file:PATH``).
        feedback: Feedback modality for interactive teachers (``n``, ``np``, ``npb``).
        provider: LLM provider, for LLM teachers: a registered name
            (``currigen.llm.available_providers()``); default ``anthropic``.
        model: Provider model name.
        base_url: OpenAI-compatible endpoint; a local endpoint needs no key.
        api_key_env: Environment variable holding the key; defaults to the provider's usual one.
        provider_options: Further ``ProviderSettings`` fields (``thinking_budget``,
            ``max_tokens``, ``temperature``, ``timeout_s``, ...).
        prompt: Prompt preset of an LLM teacher: ``paper`` (default), ``guided`` or a folder
            of templates (relative to the working directory).
        profile: The domain's semantics profile for this method (navigation: ``paper``,
            ``jgea``, ``jgea-jan29``); overrides the campaign's. It reaches the run as the
            optimizer option ``profile``; the domain checks the name.
        role: The paper role this method plays in "The paper's claims" (``N``, ``N+P``,
            ``N+P+B``, ``Static``, ``Random``, ``Expert``); by default the teacher decides
            (``currigen.experiments._claims``). A replayed curriculum is the usual case: the
            paper's N+P+B grids read from a file play ``N+P+B``.
        teacher_options: The teacher's own options (``RunConfig.teacher_options``), validated
            by the teacher: e.g. ``{ candidates = 6 }`` for ``hybrid``. ``prompt`` and the
            provider fields above are sugar for its ``prompt`` and ``provider`` options; an
            option given here wins.
        overrides: Any further ``RunConfig`` fields, passed through unchanged (the teacher
            fields of earlier versions, such as ``candidates``, become teacher options).
    """

    name: str = Field(pattern=r"^[a-z0-9][a-z0-9_-]*$")
    label: str | None = None
    teacher: str
    feedback: Feedback | None = None
    provider: str | None = None
    model: str | None = None
    base_url: str | None = None
    api_key_env: str | None = None
    provider_options: dict[str, Any] = Field(default_factory=dict)
    prompt: str | None = None
    profile: str | None = Field(None, min_length=1)
    role: Literal["N", "N+P", "N+P+B", "Static", "Random", "Expert"] | None = None
    teacher_options: dict[str, Any] = Field(default_factory=dict)
    overrides: dict[str, Any] = Field(default_factory=dict)

    @property
    def display(self) -> str:
        """The label shown in figures and tables."""
        return self.label or self.name

    @property
    def uses_llm(self) -> bool:
        """Whether the teacher calls a language model (and so may need a key); the teacher
        registry knows, so a teacher from an installed package answers for itself."""
        from currigen.teachers import teacher_uses_llm

        return teacher_uses_llm(self.teacher)

    def provider_settings(self) -> dict[str, Any] | None:
        """The provider settings the method's provider fields give (provider defaults to
        anthropic), or its ``teacher_options.provider``; None for a teacher that calls no
        language model and is given none."""
        from currigen.llm import DEFAULT_PROVIDER

        if "provider" in self.teacher_options:
            return self.teacher_options["provider"]
        given = (self.provider, self.model, self.base_url, self.api_key_env)
        if not self.uses_llm and all(v is None for v in given) and not self.provider_options:
            return None
        settings = {
            "provider": self.provider or DEFAULT_PROVIDER,
            "model": self.model,
            "base_url": self.base_url,
            "api_key_env": self.api_key_env,
        }
        return {**{k: v for k, v in settings.items() if v is not None}, **self.provider_options}

    def missing_key(self, environ: dict[str, str] | None = None) -> str | None:
        """The environment variable this method needs but is unset, or None when it can run.

        Args:
            environ: Environment to look in; defaults to ``os.environ``.
        """
        from currigen.llm import provider_class

        settings = self.provider_settings()
        if settings is None or not self.uses_llm:
            return None
        env = os.environ if environ is None else environ
        kind = provider_class(settings["provider"])
        key_env = settings.get("api_key_env")
        if key_env is None and not kind.needs_key(settings):
            return None  # e.g. a local OpenAI-compatible server
        var = key_env or kind.default_key_env
        return None if env.get(var) else var


class BatchSpec(_Strict):
    """The batch variant (RQ2): every finished progressive curriculum, trained in one stage.

    Attributes:
        enabled: Whether to run the batch variant at all.
        evaluations: ``"equal-episodes"`` (as many episodes as the progressive run:
            ``sum_i evaluations * i / n_stages``), ``"paper"`` (40,000) or a number.
    """

    enabled: bool = True
    evaluations: Literal["equal-episodes", "paper"] | int = "equal-episodes"

    @field_validator("evaluations")
    @classmethod
    def _positive(cls, value: str | int) -> str | int:
        if isinstance(value, int) and value <= 0:
            raise ValueError(f"must be positive, got {value}")
        if isinstance(value, int) and value > MAX_BATCH_EVALUATIONS:
            raise ValueError(f"must be at most {MAX_BATCH_EVALUATIONS:,}, got {value:,}")
        return value

    def budget(self, *, stages: int, evaluations: int) -> int:
        """Evaluations of one batch run for a progressive design of ``stages`` x ``evaluations``.

        Equal episodes: :func:`currigen.curriculum.equal_episode_budget` (the definition a
        batch ``RunConfig`` uses too).
        """
        from currigen.curriculum import equal_episode_budget

        if self.evaluations == "paper":
            return PAPER_BATCH_EVALUATIONS
        if self.evaluations == "equal-episodes":
            return equal_episode_budget(evaluations, stages)
        return int(self.evaluations)


class CampaignSettings(_Strict):
    """The design shared by all methods (table ``[campaign]``).

    Attributes:
        name: Campaign name, shown in the report.
        description: Free text, shown in the report.
        repetitions: Runs per method (paper: 10).
        seed: Base seed; repetition k gets the k-th child of ``SeedSequence(seed)``.
        seeds: Explicit per-repetition seeds instead of ``seed`` (length ``repetitions``).
        stages: Curriculum stages (paper: 8).
        evaluations: Fitness evaluations per stage (paper: 10,000).
        test_arenas: Test-arena spec passed to every run as ``RunConfig.test_cases``
            (``"builtin:test"`` or an arena file path), or a list of them: every set is then
            scored and compared on its own, and pooled; None keeps the run default.
        claims: ``"paper"`` adds "The paper's claims" to the statistics and the report: each
            claim of the paper that the methods can test, with our measurement and verdict
            (``currigen.experiments._claims``); None for none.
        equivalence_margin: The ``m`` of the verdict "equivalent within +-m": two methods are
            equivalent on a metric when the 90 % interval of their median difference lies
            inside ``(-m, m)`` (in the metric's unit; see ``currigen.experiments._effects``).
        profile: The domain's semantics profile of every method that names none (navigation:
            ``paper``, ``jgea``, ``jgea-jan29``); None keeps the domain's default. Results of
            two profiles are kept apart: methods are compared within one profile only.
    """

    name: str
    description: str = ""
    repetitions: int = Field(10, ge=1, le=MAX_REPETITIONS)
    seed: Seed | None = None
    seeds: list[Seed] | None = Field(None, max_length=MAX_REPETITIONS)
    stages: int = Field(8, ge=1, le=MAX_STAGES)
    evaluations: int = Field(10_000, ge=1, le=MAX_EVALUATIONS)
    test_arenas: str | list[str] | None = None
    equivalence_margin: float = Field(DEFAULT_MARGIN, gt=0, le=1e6)
    claims: Literal["paper"] | None = None
    profile: str | None = Field(None, min_length=1)

    @model_validator(mode="after")
    def _one_seed_source(self) -> CampaignSettings:
        if self.seeds is not None and len(self.seeds) != self.repetitions:
            raise ValueError(
                f"seeds has {len(self.seeds)} entries but repetitions = {self.repetitions}; "
                "give one seed per repetition or use 'seed' for derived seeds"
            )
        if self.seeds is None and self.seed is None:
            raise ValueError("give 'seed' (base seed) or 'seeds' (one per repetition)")
        if self.seeds is not None and self.seed is not None:
            raise ValueError("give either 'seed' or 'seeds', not both")
        return self

    def rep_seeds(self) -> list[int]:
        """One seed per repetition, shared by all methods (common random numbers)."""
        if self.seeds is not None:
            return list(self.seeds)
        children = np.random.SeedSequence(self.seed).spawn(self.repetitions)
        return [int(c.generate_state(1, dtype=np.uint32)[0]) for c in children]


class Campaign(_Strict):
    """A whole campaign file.

    Attributes:
        campaign: The shared design.
        batch: The batch variant; omit the table to skip RQ2.
        defaults: ``RunConfig`` fields applied to every method before its own. Runs draw
            only the pictures their teachers are sent (``pictures = "sent"``) unless this or
            a method says ``pictures = "all"``.
        methods: The compared methods, in display order (this order fixes figure colours).
    """

    campaign: CampaignSettings
    batch: BatchSpec = Field(default_factory=lambda: BatchSpec(enabled=False))
    defaults: dict[str, Any] = Field(default_factory=dict)
    methods: list[MethodSpec] = Field(min_length=1)

    @model_validator(mode="after")
    def _unique_names(self) -> Campaign:
        names = [m.name for m in self.methods]
        dupes = sorted({n for n in names if names.count(n) > 1})
        if dupes:
            raise ValueError(f"method names must be unique; repeated: {', '.join(dupes)}")
        return self

    def method(self, name: str) -> MethodSpec:
        """The method called ``name``."""
        for m in self.methods:
            if m.name == name:
                return m
        raise KeyError(f"no method {name!r}; known: {', '.join(m.name for m in self.methods)}")

    def batch_budget(self) -> int | None:
        """Evaluations of each batch run, or None when the batch variant is off."""
        if not self.batch.enabled:
            return None
        s = self.campaign
        return self.batch.budget(stages=s.stages, evaluations=s.evaluations)

    def run_config(self, method: MethodSpec, seed: int) -> dict[str, Any]:
        """The ``RunConfig`` fields of one progressive repetition, as a plain dict.

        The teacher's options gather, in this order (a later one wins): the ``[defaults]``
        options that the method's teacher takes, the method's ``prompt`` and provider fields,
        its ``overrides`` and its ``teacher_options`` table. Unset optional fields are left
        out, so ``RunConfig``'s own defaults apply.
        """
        s = self.campaign
        fields: dict[str, Any] = {
            "teacher": _teacher_spec(method.teacher),
            "feedback": method.feedback,
            "stages": s.stages,
            "evaluations": s.evaluations,
            "seed": seed,
            "test_cases": s.test_arenas,
            "administration": "progressive",
        }
        config = {k: v for k, v in fields.items() if v is not None}
        # A campaign's runs draw only what their teachers are sent (the rest costs about a
        # tenth of a run, and `currigen report RUN` draws it from the saved states when
        # wanted); `pictures = "all"` in [defaults] or a method brings back every picture.
        defaults, overrides = (
            upgrade_run_config(dict(t)) for t in (self.defaults, method.overrides)
        )
        merged = {"pictures": "sent", **defaults, **config, **overrides}
        merged["teacher_options"] = _teacher_options(
            config["teacher"],
            defaults.get("teacher_options", {}),
            _sugar(method),
            overrides.get("teacher_options", {}),
            method.teacher_options,
        )
        profile = self.profile_of(method)
        if profile is not None:
            merged["optimizer"] = {**dict(merged.get("optimizer") or {}), "profile": profile}
        return merged

    def profile_of(self, method: MethodSpec) -> str | None:
        """The profile ``method`` runs under: its own, else the campaign's, else the one its
        optimizer options name (None: the domain's default)."""
        if method.profile is not None:
            return method.profile
        if self.campaign.profile is not None:
            return self.campaign.profile
        # As run_config merges them: a method's optimizer options replace the defaults'.
        options = method.overrides.get("optimizer", self.defaults.get("optimizer")) or {}
        return dict(options).get("profile")

    def profiles(self) -> dict[str, list[str]]:
        """Method names by profile (``""`` for the domain's default), in method order."""
        groups: dict[str, list[str]] = {}
        for m in self.methods:
            groups.setdefault(self.profile_of(m) or "", []).append(m.name)
        return groups

    def check_run_configs(self, source: str | Path = "<campaign>") -> None:
        """Resolve everything the runs will need, now, not in every worker: each teacher spec
        and the files it names, the domain with its test cases and optimizer options, the
        provider and model of LLM methods, and every method's ``RunConfig``.

        Raises:
            CampaignError: listing every problem, each naming ``source`` and the field.
        """
        from currigen.experiments._campaign_check import listing, run_problems

        problems = run_problems(self, source)
        if problems:
            raise CampaignError(listing(source, problems))


def _teacher_spec(spec: str) -> str:
    """A teacher spec whose argument is a path (``file:``, ``replay:``) with that path made
    absolute, as the command line does, so a worker in another directory finds the file."""
    from currigen.curriculum import TeacherError
    from currigen.teachers import check_spec
    from currigen.teachers._registry import split_spec

    try:
        plugin = check_spec(spec)
    except TeacherError:
        return spec  # reported by the run checks
    name, argument = split_spec(spec)
    if not plugin.path_argument or not argument:
        return spec
    scheme, sep, rest = argument.partition(":")
    if scheme == "builtin":  # a set the domain ships, not a path
        return spec
    if sep and "/" not in scheme:  # a case spec such as run:DIR keeps its scheme
        return f"{name}:{scheme}:{Path(rest).resolve()}"
    return f"{name}:{Path(argument).resolve()}"


def _sugar(method: MethodSpec) -> dict[str, Any]:
    """The teacher options the method's ``prompt`` and provider fields give."""
    sugar: dict[str, Any] = {}
    if method.prompt is not None:
        sugar["prompt"] = method.prompt
    try:
        settings = method.provider_settings()
    except RuntimeError:  # an unknown teacher (TeacherError): the run checks report it
        settings = None
    if settings is not None:
        sugar["provider"] = settings
    return sugar


def _teacher_options(spec: str, defaults: dict, *layers: dict) -> dict[str, Any]:
    """The teacher options of one method: the defaults its teacher takes, then ``layers``.

    Validated by the teacher and kept as :func:`currigen.teachers.recorded` keeps them (a
    template folder made absolute, since workers may run elsewhere); left as given when the
    teacher or an option is wrong, for the run checks to report.
    """
    from currigen.teachers import check_spec, options_model, recorded, teacher_options

    try:
        own = options_model(check_spec(spec)).model_fields
    except (RuntimeError, TypeError, ImportError):  # TeacherError, PluginError, a bad model
        own = {}
    merged = {k: v for k, v in defaults.items() if k in own}
    for layer in layers:
        merged.update(layer)
    try:
        return recorded(teacher_options(spec, merged))
    except (RuntimeError, TypeError, ImportError):
        return merged


def _validated(
    data: dict[str, Any], source: str | Path, *, check_runs: bool
) -> tuple[Campaign | None, list[str]]:
    """The campaign of ``data`` and every problem of it, found in one pass.

    A schema error stops pydantic before the checks that need the whole model (one seed
    source, unique names) and before the run checks, so one pass would report only the first
    kind. Instead the fields at fault are set aside (:func:`pruned`) and the rest is checked
    again, until it validates; the run checks then run on what is left.
    """
    from currigen.experiments._campaign_check import (
        error_locations,
        pruned,
        run_problems,
        schema_problems,
    )

    problems: list[str] = []
    set_aside: list[tuple] = []
    attempt: Any = data
    for _ in range(8):  # each round removes at least one field; a handful always suffice
        try:
            campaign = Campaign.model_validate(attempt)
        except ValidationError as error:
            for loc, problem in zip(error_locations(error), schema_problems(error), strict=True):
                # A table's own check after one of its fields was set aside judges the
                # default that took its place (repetitions = 10 for a bad count): not a problem.
                stale = any(loc == gone[: len(loc)] and loc != gone for gone in set_aside)
                if not stale and problem not in problems:
                    problems.append(problem)
            set_aside += error_locations(error)
            attempt = pruned(attempt, error)
            if attempt is None:
                return None, problems
            continue
        if check_runs:
            problems += [p for p in run_problems(campaign, source) if p not in problems]
        return (None if problems else campaign), problems
    return None, problems


def parse_campaign(data: dict[str, Any], *, source: str | Path = "<campaign>") -> Campaign:
    """Validate an already-parsed campaign mapping.

    Raises:
        CampaignError: naming ``source`` and every offending field.
    """
    return _checked(data, source, check_runs=False)


def _checked(data: dict[str, Any], source: str | Path, *, check_runs: bool) -> Campaign:
    from currigen.experiments._campaign_check import listing

    try:
        campaign, problems = _validated(data, source, check_runs=check_runs)
    except RecursionError:
        raise CampaignError(f"{source}: tables nested too deeply; flatten them") from None
    if campaign is None:
        raise CampaignError(listing(source, problems))
    return campaign


def load_campaign(path: str | Path, *, check_runs: bool = True) -> Campaign:
    """Read and validate a campaign TOML file.

    Args:
        path: The TOML file.
        check_runs: Also resolve every teacher, file, arena set, provider and run
            configuration (:meth:`Campaign.check_run_configs`), so a typo fails here instead of
            in every worker.

    Raises:
        CampaignError: if the file is missing, unreadable, not UTF-8 or TOML, breaks the
            schema, or (with ``check_runs``) names something that cannot run; every problem
            is listed in one message.
    """
    from currigen.experiments._campaign_check import read_campaign_toml

    path = Path(path)
    return _checked(read_campaign_toml(path), path, check_runs=check_runs)
