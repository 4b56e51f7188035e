"""Typed records of a run: ``summary.json`` and each stage's ``case.json`` (see
docs/architecture.md, "Run directory")."""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field

from currigen.curriculum._metrics import CaseScore, StageMetrics
from currigen.curriculum._protocols import CaseProblem, CaseProposal, Usage
from currigen.curriculum._validation import ValidationRecord

__all__ = [
    "CaseRecord",
    "CaseScore",
    "CurriculumCase",
    "ProblemRecord",
    "RunSummary",
    "StageImages",
    "StageMetrics",
    "StageRecord",
    "Totals",
    "UsageRecord",
]

#: The version of the run-directory layout and records that this code writes. Format 1 had no
#: marker; :mod:`currigen._legacy` reads it.
RUN_FORMAT = "currigen-run/2"


class _Record(BaseModel):
    model_config = ConfigDict(extra="forbid")


class UsageRecord(_Record):
    input_tokens: int = 0
    output_tokens: int = 0
    cost_usd: float | None = None

    @classmethod
    def of(cls, usage: Usage) -> UsageRecord:
        return cls(
            input_tokens=usage.input_tokens,
            output_tokens=usage.output_tokens,
            cost_usd=usage.cost_usd,
        )

    def to_usage(self) -> Usage:
        return Usage(
            input_tokens=self.input_tokens, output_tokens=self.output_tokens, cost_usd=self.cost_usd
        )


class StageImages(_Record):
    """Run-relative paths of a stage's pictures; None for one not drawn (yet).

    A run with ``pictures="sent"`` draws only what its teacher is sent; the others are drawn
    when first wanted, into the stage folder, without changing this record.
    """

    progression: str | None = None
    behaviour: str | None = None
    test: str | None = None
    validation: str | None = None


class CurriculumCase(_Record):
    """One case of a batch curriculum (batch administration only)."""

    case_name: str
    case: str
    understood: str
    reasoning: str
    source: Literal["teacher", "repaired", "fallback"]


class StageRecord(_Record):
    """One entry of ``summary.json["stages"]``: the case added at this stage and the results."""

    stage: int
    case_name: str
    case: str
    understood: str
    reasoning: str
    source: Literal["teacher", "repaired", "fallback"]
    metrics: StageMetrics
    evaluations: int
    wall_time_s: float
    usage: UsageRecord
    images: StageImages
    # Seconds the teacher took to choose this stage's case (feedback, probe, its own scoring
    # and any LLM latency); not part of wall_time_s, which is the optimizer's stage.
    teacher_time_s: float = 0.0
    # Modality v: s* and the archive on the validation bag (validation.json of the stage).
    validation: ValidationRecord | None = None
    # Batch administration trains once on the whole curriculum; its cases are listed here.
    curriculum: list[CurriculumCase] | None = None


class Totals(_Record):
    wall_time_s: float = 0.0
    teacher_time_s: float = 0.0
    evaluations: int = 0
    input_tokens: int = 0
    output_tokens: int = 0
    cost_usd: float | None = None


class RunSummary(_Record):
    """``summary.json``; rewritten atomically after every stage."""

    format: str = RUN_FORMAT
    status: Literal["running", "complete", "failed"]
    error: str | None = None
    config: dict[str, Any]
    stages: list[StageRecord] = Field(default_factory=list)
    totals: Totals = Field(default_factory=Totals)
    # What the run was expected to cost before it started (currigen.estimate), kept beside
    # ``totals``; None when nothing was estimated (offline teachers, runs of older versions).
    estimate: dict[str, Any] | None = None

    def with_totals(self) -> RunSummary:
        """Recompute ``totals`` from the stages."""
        costs = [s.usage.cost_usd for s in self.stages if s.usage.cost_usd is not None]
        totals = Totals(
            wall_time_s=sum(s.wall_time_s for s in self.stages),
            teacher_time_s=sum(s.teacher_time_s for s in self.stages),
            evaluations=sum(s.evaluations for s in self.stages),
            input_tokens=sum(s.usage.input_tokens for s in self.stages),
            output_tokens=sum(s.usage.output_tokens for s in self.stages),
            cost_usd=sum(costs) if costs else None,
        )
        return self.model_copy(update={"totals": totals})


class ProblemRecord(_Record):
    code: str
    message: str
    location: str | None = None


class CaseRecord(_Record):
    """``stages/stage_NN/case.json``: the accepted proposal, written before the stage runs.

    It is the commit point of a teacher answer: a resumed run reuses it instead of asking the
    teacher again.
    """

    stage: int
    case_name: str
    case: str
    understood: str
    reasoning: str
    source: Literal["teacher", "repaired", "fallback"]
    teacher: str
    attempts: int
    raw: str | None = None
    proposed_case: str
    problems: list[ProblemRecord] = Field(default_factory=list)
    repairs: list[str] = Field(default_factory=list)
    usage: UsageRecord = Field(default_factory=UsageRecord)
    notes: dict[str, Any] = Field(default_factory=dict)
    teacher_time_s: float = 0.0

    def proposal(self) -> CaseProposal:
        """The teacher's proposal as accepted (the canonical case text)."""
        return CaseProposal(
            case_text=self.case,
            understood=self.understood,
            reasoning=self.reasoning,
            source=self.teacher,
            attempts=self.attempts,
            raw=self.raw,
            problems=tuple(CaseProblem(p.code, p.message, p.location) for p in self.problems),
            usage=self.usage.to_usage(),
            notes=dict(self.notes),
        )
