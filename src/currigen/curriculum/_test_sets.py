"""Several held-out test sets in one run: their labels and how their cases are named.

A run's ``test_cases`` is one spec (``"builtin:test"``, a file, ``run:DIR``) or a list of them.
With a list, every set is scored on its own and then pooled: the stage's ``f_test``,
``archive_best_test`` and ``f_val_test`` are over the union of the sets' cases (every case
weighs the same), and ``StageMetrics.test_sets`` holds each set's own three numbers. A set is
known by its *label*: the name of a built-in set, the stem of a file, ``run-<folder>`` for a
run's curriculum. Its cases are named ``<label>/<case>`` in the per-case scores, so two sets
may hold cases of the same name. One set keeps today's records exactly: plain case names and
no ``test_sets``.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import PurePath

#: Between a set's label and a case's name, in the per-case scores of several sets.
SEPARATOR = "/"

_BUILTIN, _RUN = "builtin:", "run:"


def set_label(spec: str) -> str:
    """The label of a test-set spec: ``builtin:test-wide`` -> ``test-wide``, ``arenas/x.txt``
    -> ``x``, ``run:runs/demo`` -> ``run-demo``."""
    if spec.startswith(_BUILTIN):
        return spec[len(_BUILTIN) :]
    if spec.startswith(_RUN):
        return "run-" + PurePath(spec[len(_RUN) :].rstrip("/")).name
    return PurePath(spec).stem or spec


def set_specs(test_cases: str | Sequence[str]) -> list[str]:
    """The specs of a run's ``test_cases``, as a list (one for a single spec)."""
    return [test_cases] if isinstance(test_cases, str) else list(test_cases)


def check_set_labels(specs: Sequence[str]) -> None:
    """Raise ``ValueError`` for an empty list or two sets of the same label."""
    if not specs:
        raise ValueError("test_cases is an empty list; give one spec or several")
    labels = [set_label(s) for s in specs]
    repeated = sorted({x for x in labels if labels.count(x) > 1})
    if repeated:
        raise ValueError(
            f"two test sets have the label {', '.join(repeated)} (a set is known by its "
            "built-in name or file stem); rename a file so that every label is unique"
        )
