"""The column names of the tables the CLI prints, and what each one means.

One place, so that ``run``, ``resume``, their ``--help`` and the README use the same names as
the report and the campaign tables (``f(s*; C_test)`` and so on). A domain's own commands add
their columns (navigation: ``domains/navigation/cli/_columns.py``); the run table heads the
mean quality with the domain's name for it (``DomainView.quality_heading``).
"""

from __future__ import annotations

from collections.abc import Mapping

from currigen.curriculum._metrics import METRIC_NAMES

F = "f"
MEAN_QUALITY = "mean quality"
F_TRAIN = METRIC_NAMES["f_train"]
F_TEST = METRIC_NAMES["f_test"]
ARCHIVE_BEST_TEST = METRIC_NAMES["archive_best_test"]

# Short enough that "  name  meaning" fits 80 columns in --help.
MEANINGS: dict[str, str] = {
    F: "fitness of a policy on a case, as the domain defines it; lower is better",
    MEAN_QUALITY: "s*'s quality averaged over C_train, as the teacher is told (headed by "
    "the domain's name for it)",
    F_TRAIN: "f of s*, the run's best policy, on C_train, the cases so far",
    F_TEST: "f of s* on C_test, the held-out test cases no teacher sees",
    ARCHIVE_BEST_TEST: "the lowest f on C_test of any policy in the archive",
}


def help_epilog(*names: str, meanings: Mapping[str, str] = MEANINGS) -> str:
    """A ``--help`` paragraph listing ``names`` with their meaning (click keeps its lines)."""
    width = max(len(n) for n in names)
    lines = [f"  {n:<{width}}  {meanings[n]}" for n in names]
    return "\b\nColumns:\n" + "\n".join(lines)
