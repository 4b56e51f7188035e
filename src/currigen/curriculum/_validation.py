"""The validation signal of feedback modality ``v``: how s* and the archive do on unseen cases.

The paper closes by asking whether generalization numbers in the feedback would let a teacher
anticipate how its curriculum transfers. Modality ``v`` answers with a *validation bag*: cases
the domain draws from a seed of the run's own (a stream of the run seed, or ``validation_seed``),
never from the held-out test cases, and never trained on. After every stage the loop scores s*
and every archive member on it with the optimizer's probe and writes ``validation.json`` (and,
with ``b``, ``validation.png``, s*'s behaviour on the bag) into the stage folder. Feedback is
rebuilt from those files, so a resumed run tells its teacher the same numbers.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
from pydantic import BaseModel, ConfigDict

from currigen.curriculum._cases import CaseGenerator, QualityScale
from currigen.curriculum._optimizing import Optimizer

VALIDATION_JSON = "validation.json"
VALIDATION_PNG = "validation.png"

# The probe scores the top-k archive members; this many covers every archive in practice,
# so "archive" below means the whole archive.
_WHOLE_ARCHIVE = 1_000_000


class ValidationBagError(ValueError):
    """Modality ``v`` was asked of a domain that cannot draw validation cases."""


class ValidationRecord(BaseModel):
    """``stages/stage_NN/validation.json`` (quality: lower is better, in the domain's unit).

    Attributes:
        case_names: The validation cases' names (``v0_<kind>``, ... for navigation).
        quality: s*'s quality on each case.
        solved: Whether s*'s quality is below the domain's "optimal" threshold, per case.
        quality_mean: s*'s mean quality over the bag.
        archive_best_mean: The lowest mean quality over the bag of any archive member.
        archive_size: How many archive members were scored.
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    case_names: list[str]
    quality: list[float]
    solved: list[bool]
    quality_mean: float
    archive_best_mean: float
    archive_size: int

    @property
    def solved_count(self) -> int:
        return sum(self.solved)


def wants_validation(feedback: str | None) -> bool:
    """Whether a feedback modality carries the validation signal."""
    return feedback is not None and "v" in feedback


def run_validation_bag(domain: Any, config: Any) -> tuple[list[Any], list[str]]:
    """The validation bag of a run of ``config`` (a ``RunConfig``) and its case names.

    The seed is ``config.validation_seed``, else one derived from the run's seed. Cases are
    opaque; a case's name is its ``name`` attribute when it has one (``v<i>`` otherwise).
    """
    from currigen.curriculum._seeding import validation_seed

    seed = config.validation_seed
    seed = validation_seed(config.seed) if seed is None else seed
    cases = validation_cases(domain, seed=seed, n=config.validation_size)
    names = [str(getattr(c, "name", "") or f"v{i}") for i, c in enumerate(cases)]
    return cases, names


def validation_cases(domain: Any, *, seed: int, n: int) -> list[Any]:
    """The run's validation bag, drawn by the domain (``CaseGenerator.validation_cases``).

    Raises:
        ValidationBagError: the domain does not generate cases.
    """
    if not isinstance(domain, CaseGenerator):
        raise ValidationBagError(
            f"feedback 'v' needs a domain that draws its own cases, and {type(domain).__name__} "
            "does not implement CaseGenerator.validation_cases; choose a feedback without 'v'"
        )
    return list(domain.validation_cases(seed=seed, n=n))


def measure_validation(
    optimizer: Optimizer,
    state: Any,
    cases: Sequence[Any],
    case_names: Sequence[str],
    scale: QualityScale,
) -> ValidationRecord:
    """Score s* and the whole archive of ``state`` on the validation bag."""
    result = optimizer.probe(state, top_k=_WHOLE_ARCHIVE)(list(cases))
    star = np.asarray(result.best, dtype=float)
    archive = np.asarray(result.elites, dtype=float).reshape(-1, len(cases))
    return ValidationRecord(
        case_names=list(case_names),
        quality=[float(q) for q in star],
        solved=[bool(q < scale.optimal_below) for q in star],
        quality_mean=float(star.mean()),
        archive_best_mean=float(archive.mean(axis=1).min()),
        archive_size=int(archive.shape[0]),
    )
