"""The final policy chosen on validation, s_v, beside the paper's s*.

s* is the archive member with the lowest fitness on the training bag. The archive often holds
better generalists, but picking the best one on the test cases (``archive_best_test``) needs
the test cases, so it is an oracle. s_v is the honest alternative: after every stage the
assessor scores every archive member on a *selection bag* and s_v is the one with the lowest
mean fitness there. The bag is drawn by the domain (``CaseGenerator.validation_cases``) from a
seed stream of its own (:func:`currigen.curriculum._seeding.selection_seed`), so drawing it
changes no other random choice of the run. It is never a test case (only the assessor holds
those), and it is disjoint from the teacher's validation bags: the procedural teacher draws its
own from its teacher seed, modality ``v`` from another stream, and any case of the latter that
the selection bag happens to repeat is dropped here.

The run records ``f_val`` (s_v on the selection bag) and ``f_val_test`` (s_v on the test
cases) in every stage's metrics and writes s_v to ``best_validated.json``. ``select`` says
which policy ``best.json`` holds: ``train`` (s*, the paper's) or ``validation`` (s_v).
"""

from __future__ import annotations

import inspect
from collections.abc import Iterable
from typing import Any

from currigen.curriculum._cases import CaseGenerator

BEST_VALIDATED = "best_validated.json"

#: Cases in the selection bag. Scoring the archive on them costs about 1-2 % of a run's wall
#: time at the paper's budget (docs/evidence.md has the measurement), well under the 5 % bound.
SELECTION_SIZE = 12


def accepts_selection(assessor: Any) -> bool:
    """Whether ``assessor.assess`` takes a ``selection`` bag (assessors written before it do
    not, and their runs simply record no s_v)."""
    try:
        parameters = inspect.signature(assessor.assess).parameters
    except (TypeError, ValueError):
        return False
    return "selection" in parameters


def selection_bag(
    domain: Any, *, seed: int, n: int, exclude: Iterable[Any] = ()
) -> list[Any] | None:
    """The selection bag, or None when the domain draws no cases.

    Args:
        domain: The run's domain.
        seed: :func:`selection_seed` of the run seed.
        n: Cases to draw.
        exclude: Cases the bag must not repeat (modality ``v``'s validation bag), compared by
            their text.
    """
    if not isinstance(domain, CaseGenerator):
        return None
    taken = {domain.case_text(c) for c in exclude}
    return [c for c in domain.validation_cases(seed=seed, n=n) if domain.case_text(c) not in taken]
