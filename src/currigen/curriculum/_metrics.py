"""The domain-neutral metrics contract: what a stage's assessment reports per case.

Every domain scores a policy on a case with four numbers the loop understands, plus whatever
else it wants to keep:

* ``fitness``: what the optimizer minimizes (lower is better);
* ``quality``: what the teacher is shown (lower is better; the domain's
  :class:`~currigen.curriculum.QualityScale` says how to read it);
* ``solved``: whether the case counts as solved, in the domain's own sense;
* ``extras``: a free mapping of further per-case numbers the domain records (navigation keeps
  its final, mean and minimum distance and its collisions there). The loop stores them and
  never reads them.

These records are written to ``metrics.json`` and ``summary.json``; records of run-directory
format 1 are read too (see :mod:`currigen._legacy`).
"""

from __future__ import annotations

from typing import Any

from pydantic import BaseModel, ConfigDict, Field, model_validator

from currigen._legacy import upgrade_case_score

ExtraValue = float | int | bool | str | None


class CaseScore(BaseModel):
    """One policy on one case.

    Attributes:
        name: The case's name (``s0`` for training cases, the held-out case's own name).
        fitness: Per-case fitness (lower is better).
        quality: Per-case quality, the number a teacher sees (lower is better).
        solved: Whether the case counts as solved.
        extras: Further per-case numbers, domain-defined (JSON scalars).
    """

    model_config = ConfigDict(extra="forbid")

    name: str
    fitness: float
    quality: float
    solved: bool
    extras: dict[str, ExtraValue] = Field(default_factory=dict)

    @model_validator(mode="before")
    @classmethod
    def _read_format_1(cls, data: Any) -> Any:
        return upgrade_case_score(data)


class TestSetScore(BaseModel):
    """One held-out set of a run that has several (``StageMetrics.test_sets``).

    Attributes:
        name: The set's label (:func:`currigen.curriculum._test_sets.set_label`).
        cases: Its cases' names in the per-case scores (``<label>/<case>``).
        f_test: s* on the set.
        archive_best_test: The lowest fitness on the set of any archive member.
        f_val_test: s_v on the set, or None when the run chose no s_v.
    """

    model_config = ConfigDict(extra="forbid")
    __test__ = False  # not a test class, whatever pytest reads into its name

    name: str
    cases: list[str]
    f_test: float
    archive_best_test: float
    f_val_test: float | None = None


#: The one name of each stage metric, wherever a person reads it: the CLI's tables and
#: totals, the run and campaign reports (design §4's notation; lower is better for all).
METRIC_NAMES = {
    "f_train": "f(s*; C_train)",
    "f_test": "f(s*; C_test)",
    "archive_best_test": "min_s f(s; C_test)",
    "f_val_test": "f(s_v; C_test)",
}


class StageMetrics(BaseModel):
    """A stage's assessment (``metrics.json``): train and held-out numbers of its results.

    Attributes:
        f_train: ``f(s*; C_train)``, the fitness of the best policy on the training bag.
        f_test: ``f(s*; C_test)`` on the held-out cases, or None without any.
        archive_best_test: The lowest held-out fitness of any archive member, or None.
        quality_mean: Mean quality of s* over the training bag (what the teacher is told).
        train: Per-case scores of s* on the training bag, in bag order.
        test: Per-case scores of s* on the held-out cases.
        f_val: ``f(s_v; C_val)``: the fitness of s_v, the archive member chosen on the
            selection bag, on that bag; None for a run that chose none.
        f_val_test: ``f(s_v; C_test)``, s_v on the held-out cases; None without either.
        test_sets: With several held-out sets, each set's own numbers (the fields above are
            then pooled over all their cases); None, and left out of the records, with one.
    """

    model_config = ConfigDict(extra="forbid")

    f_train: float
    f_test: float | None
    archive_best_test: float | None
    quality_mean: float
    train: list[CaseScore]
    test: list[CaseScore]
    f_val: float | None = None
    f_val_test: float | None = None
    test_sets: list[TestSetScore] | None = Field(None, exclude_if=lambda v: v is None)
