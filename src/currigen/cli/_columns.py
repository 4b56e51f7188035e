"""The column names of the tables the CLI prints, and what each one means.

One place, so that ``run``, ``resume``, ``train``, ``evaluate``, their ``--help`` and the README
use the same names as the report and the campaign tables (``f(s*; C_test)`` and so on), and
the per-arena table of one policy that ``train`` and ``evaluate`` print with them.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from typing import Any

F = "f"
FINAL_DISTANCE = "d(600) (m)"
REACHED = "reached"
MEAN_FINAL_DISTANCE = "mean d(600)"
F_TRAIN = "f(s*; C_train)"
F_TEST = "f(s*; C_test)"
ARCHIVE_BEST_TEST = "min_s f(s; C_test)"

# Short enough that "  name  meaning" fits 80 columns in --help.
MEANINGS: dict[str, str] = {
    F: "fitness, 0.9 d(600) + 0.1 mean distance; lower is better",
    FINAL_DISTANCE: "distance to the target after the 600 steps, in metres",
    REACHED: "d(600) < 0.05 m",
    MEAN_FINAL_DISTANCE: "s*'s d(600) (m) averaged over C_train, as the teacher is told",
    F_TRAIN: "f of s*, the run's best policy, on C_train, the cases so far",
    F_TEST: "f of s* on C_test, the held-out test arenas no teacher sees",
    ARCHIVE_BEST_TEST: "the lowest f on C_test of any policy in the archive",
}

#: The legend under the tables of single policies (``train``, ``evaluate``).
POLICY_LEGEND = (
    "f = 0.9 d(600) + 0.1 mean distance over the 600 steps (lower is better); "
    "reached: d(600) < 0.05 m"
)


def help_epilog(*names: str) -> str:
    """A ``--help`` paragraph listing ``names`` with their meaning (click keeps its lines)."""
    width = max(len(n) for n in names)
    lines = [f"  {n:<{width}}  {MEANINGS[n]}" for n in names]
    return "\b\nColumns:\n" + "\n".join(lines)


def policy_table(title: Any, arenas: Iterable[Mapping[str, Any]]):
    """The rich table of one policy's results per arena (``train``, ``evaluate``).

    ``arenas`` are the per-arena records of a policy report: ``name``, ``fitness``,
    ``final_distance`` and ``reached``. The caller may add a section of totals.
    """
    from rich.table import Table

    table = Table(title=title, caption=POLICY_LEGEND, caption_justify="left")
    table.add_column("arena")
    table.add_column(F, justify="right")
    table.add_column(FINAL_DISTANCE, justify="right")
    table.add_column(REACHED, justify="center")
    for r in arenas:
        table.add_row(r["name"], f"{r['fitness']:.4f}", f"{r['final_distance']:.4f}",
                      "yes" if r["reached"] else "no")  # fmt: skip
    return table
