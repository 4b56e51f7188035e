"""The configuration of one curriculum run (``config.json`` in the run directory)."""

from __future__ import annotations

from typing import Any, Literal

from pydantic import AliasChoices, BaseModel, ConfigDict, Field, field_validator, model_validator

from currigen._legacy import upgrade_run_config
from currigen.curriculum._protocols import Feedback
from currigen.curriculum._selection import SELECTION_SIZE
from currigen.curriculum._test_sets import check_set_labels


def equal_episode_budget(evaluations: int, stages: int) -> int:
    """Evaluations of a batch stage that cost as many episodes as the progressive schedule.

    A progressive run of ``stages`` x ``evaluations`` spends ``sum_{k=1..n} evaluations * k``
    episodes; one batch evaluation costs ``n`` episodes, hence ``evaluations * (n + 1) / 2``
    (45,000 for 8 x 10,000), rounded half up. The one definition of the batch budget.
    """
    return (evaluations * (stages + 1) + 1) // 2


#: Bounds shared by every entry point (``currigen run``, ``train``, campaign files), so a typo
#: fails at once instead of optimizing until killed. Seeds are stored as signed 64-bit
#: integers (results tables, NumPy); a stage of ten million evaluations is a thousand times
#: the paper's and takes days; a batch stage spends at most as much as 100 such stages.
MAX_SEED = 2**63 - 1
MAX_STAGES = 100
MAX_EVALUATIONS = 10_000_000
MAX_BATCH_EVALUATIONS = MAX_EVALUATIONS * MAX_STAGES

#: Fields that change no result, only what is drawn along the way: a run directory written with
#: one value continues with another (see ``RunDirectory.check``).
RESULT_NEUTRAL_FIELDS = frozenset({"pictures", "select"})

# Keys that must never reach disk, whatever a teacher's options (its provider settings) hold.
_SECRET_KEYS = frozenset({"api_key", "apikey", "key", "token", "secret", "password"})


def _secrets(value: Any, path: str = "") -> list[str]:
    """The dotted paths of secret-named keys with a value, at any depth of ``value``."""
    if not isinstance(value, dict):
        return []
    found = []
    for key, item in value.items():
        where = f"{path}{key}"
        if str(key).lower() in _SECRET_KEYS and item:
            found.append(where)
        found += _secrets(item, where + ".")
    return found


class RunConfig(BaseModel):
    """One run: a teacher, a domain, the stage schedule and the safety rules.

    Attributes:
        teacher: Teacher spec (``"procedural"``, ``"llm"``, ``"file:cur.txt"``, ...).
        teacher_options: The teacher's own options, opaque to the loop: the teacher declares
            and validates them (``currigen.teachers.TeacherPlugin.options``), e.g. ``prompt``
            and ``provider`` (the LLM provider settings) for the teachers that talk to a
            language model, ``candidates`` for ``hybrid``. Only the options given are kept;
            the rest take the teacher's defaults. Secrets are never stored; name an
            environment variable instead (``api_key_env``).
        feedback: Feedback modality: ``n``, ``np`` (+ progression plot) or ``npb``
            (+ behaviour image); a trailing ``v`` (``nv``, ``npv``, ``npbv``) adds the
            validation signal (see ``validation_size``); None for a teacher that is
            sent no feedback in any modality (the offline teachers; ``run_curriculum`` records
            None for them).
        domain: Domain plug-in name.
        stages: Number of stages, and of cases in the curriculum.
        evaluations: Fitness evaluations per stage (progressive administration).
        seed: Run seed; every stage and teacher seed derives from it.
        test_cases: Held-out cases for generalization metrics (``"builtin:test"`` or a path),
            or a list of such sets, each scored on its own and then pooled (see
            :mod:`currigen.curriculum._test_sets`); never shown to the teacher or the
            optimizer. A list of one is recorded as that one spec.
        administration: ``"progressive"`` (design §1) or ``"batch"``: ONE stage on all cases of
            a fixed curriculum with ``batch_evaluations``.
        batch_evaluations: Budget of the batch stage; None means equal episodes with the
            progressive schedule, ``evaluations * (stages + 1) / 2`` (45,000 for 8 x 10,000).
        repair_tries: How many times a rejected case goes back to the teacher.
        repair_fallback: After that: ``"repair"`` (the domain's minimal repair, else a random
            case) or ``"stop"`` (the run fails with the problems).
        optimizer: Options passed to the domain's optimizer (e.g. MAP-Elites settings).
        image_size: Longest side, in pixels, of the feedback images (None: the renderer's
            own size; at least 640). For providers that bill images by their pixels; text
            keeps its size.
        top_k: How many archive elites adaptive teachers may probe candidates with.
        validation_size: Cases in the validation bag of modality ``v``, drawn by the domain.
        validation_seed: Seed of that bag; None derives it from ``seed`` (its own stream).
            Never the test cases, never trained on.
        pictures: Which stage pictures a run draws as it goes. ``"all"``: every stage's
            progression plot, behaviour sheet and test sheet, for the run's report.
            ``"sent"``: only those the teacher is sent (its feedback modality); the others
            are drawn from the saved stage states when they are first wanted
            (``currigen report``, :func:`draw_missing_pictures`). A campaign's runs use
            ``"sent"``: nobody reads their pictures during the campaign, and drawing is about
            a tenth of a run. It changes no result, so a run may be continued with either.
        select: Which policy ``best.json`` holds: ``"train"``, s* (the archive member best on
            the training bag, the paper's choice), or ``"validation"``, s_v (the member best on
            the selection bag; see :mod:`currigen.curriculum._selection`). Both are recorded
            either way (s_v in ``best_validated.json``); it changes no other result.
        selection_size: Cases in the selection bag that picks s_v, drawn by the domain from
            a seed stream of its own (never a test case).
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    teacher: str = "procedural"
    teacher_options: dict[str, Any] = Field(default_factory=dict)
    feedback: Feedback | None = "npb"
    domain: str = "navigation"
    stages: int = Field(8, ge=1, le=MAX_STAGES)
    evaluations: int = Field(10_000, ge=1, le=MAX_EVALUATIONS)
    seed: int = Field(0, ge=0, le=MAX_SEED)
    test_cases: str | list[str] = Field(
        "builtin:test", validation_alias=AliasChoices("test_cases", "test_arenas")
    )
    administration: Literal["progressive", "batch"] = "progressive"
    batch_evaluations: int | None = Field(None, ge=1, le=MAX_BATCH_EVALUATIONS)
    repair_tries: int = Field(2, ge=0, le=10)
    repair_fallback: Literal["repair", "stop"] = "repair"
    optimizer: dict[str, Any] = Field(default_factory=dict)
    top_k: int = Field(8, ge=1)
    image_size: int | None = Field(None, ge=640, le=8192)
    validation_size: int = Field(12, ge=1, le=64)
    validation_seed: int | None = Field(None, ge=0, le=MAX_SEED)
    pictures: Literal["all", "sent"] = "all"
    select: Literal["train", "validation"] = "train"
    selection_size: int = Field(SELECTION_SIZE, ge=1, le=64)

    @field_validator("teacher")
    @classmethod
    def _teacher_not_empty(cls, value: str) -> str:
        if not value.strip():
            raise ValueError("teacher spec is empty; use e.g. 'procedural' or 'file:PATH'")
        return value.strip()

    @field_validator("test_cases")
    @classmethod
    def _test_sets(cls, value: str | list[str]) -> str | list[str]:
        if isinstance(value, str):
            return value
        check_set_labels(value)
        return value[0] if len(value) == 1 else list(value)

    @model_validator(mode="before")
    @classmethod
    def _moved_teacher_fields(cls, data: Any) -> Any:
        # provider, prompt, candidates and manual_timeout_s were fields before they became
        # teacher options; old run directories and campaign files still name them.
        return upgrade_run_config(data)

    @field_validator("teacher_options")
    @classmethod
    def _no_secrets(cls, value: dict[str, Any]) -> dict[str, Any]:
        leaked = sorted(_secrets(value))
        if leaked:
            raise ValueError(
                f"teacher options hold a secret ({', '.join(leaked)}); pass the name of an "
                "environment variable instead (api_key_env)"
            )
        return value

    @model_validator(mode="after")
    def _resolve_batch(self) -> RunConfig:
        if self.administration == "batch" and self.batch_evaluations is None:
            budget = equal_episode_budget(self.evaluations, self.stages)
            object.__setattr__(self, "batch_evaluations", budget)
        return self

    @property
    def stage_count(self) -> int:
        """Optimizer stages actually run: ``stages``, or 1 in batch administration."""
        return 1 if self.administration == "batch" else self.stages

    def stage_budget(self) -> int:
        """Evaluations per optimizer stage."""
        if self.administration == "batch":
            assert self.batch_evaluations is not None
            return self.batch_evaluations
        return self.evaluations

    def to_json_dict(self) -> dict[str, Any]:
        """The resolved configuration as written to ``config.json``."""
        return self.model_dump(mode="json")
