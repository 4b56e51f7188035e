"""Stage feedback, built from what the run directory holds.

Feedback is always rebuilt from the committed stage record and the stage folder, in a straight
run as in a resumed one, so a teacher sees byte-identical feedback either way.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from typing import Any

from currigen.curriculum._protocols import CaseProbe, CaseProposal, Feedback, StageFeedback
from currigen.curriculum._records import StageRecord
from currigen.curriculum._rundir import RunDirectory, read_record
from currigen.curriculum._validation import (
    VALIDATION_JSON,
    VALIDATION_PNG,
    ValidationRecord,
    wants_validation,
)


def case_name(index: int) -> str:
    """``s0`` for the first case of a curriculum (the paper's legend)."""
    return f"s{index}"


def build_feedback(
    record: StageRecord,
    *,
    run_dir: RunDirectory,
    case_texts: Sequence[str],
    n_stages: int,
    feedback: Feedback,
    probe: CaseProbe | None,
) -> StageFeedback:
    """The feedback after ``record.stage``: the per-case ``quality`` the assessment recorded."""
    train = record.metrics.train
    quality = tuple(float(c.quality) for c in train)
    fitness = tuple(float(c.fitness) for c in train)
    folder = run_dir.stage_dir(record.stage)
    progression = folder / "progression.png"
    behaviour = folder / "behaviour.png"
    validation, validation_png = None, None
    if wants_validation(feedback):
        validation = read_record(folder / VALIDATION_JSON, ValidationRecord)
        if "b" in feedback:
            validation_png = (folder / VALIDATION_PNG).read_bytes()
    return StageFeedback(
        stage=record.stage,
        n_stages=n_stages,
        feedback=feedback,
        case_names=tuple(c.name for c in train),
        case_texts=tuple(case_texts),
        quality=quality,
        fitness=fitness,
        best_fitness=float(record.metrics.f_train),
        quality_mean=float(record.metrics.quality_mean),
        newest_quality=quality[-1],
        progression_png=progression.read_bytes() if progression.exists() else None,
        behaviour_png=behaviour.read_bytes() if behaviour.exists() else None,
        probe=probe,
        validation=validation,
        validation_png=validation_png,
    )


def feedback_text(feedback: StageFeedback) -> str:
    """A plain numeric summary, recorded for teachers that do not write the transcript."""
    rows = ", ".join(
        f"{n}={q:.3f}" for n, q in zip(feedback.case_names, feedback.quality, strict=True)
    )
    text = (
        f"Stage {feedback.stage} of {feedback.n_stages} done. Quality of the best policy "
        f"(lower is better): newest case {feedback.newest_quality:.3f}; per case {rows}; "
        f"mean {feedback.quality_mean:.3f}."
    )
    v = feedback.validation
    if v is not None:
        text += (
            f" On {len(v.case_names)} validation cases never trained on: best policy mean "
            f"{v.quality_mean:.3f}, {v.solved_count} solved; best archive member mean "
            f"{v.archive_best_mean:.3f}."
        )
    return text


def response_text(proposal: CaseProposal, case_key: str) -> str:
    """The proposal as the JSON response object a teacher would have written."""
    obj: dict[str, Any] = {
        case_key: proposal.case_text,
        "understood": proposal.understood,
        "reasoning": proposal.reasoning,
    }
    return json.dumps(obj, indent=2)
