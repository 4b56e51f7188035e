"""The columns of navigation's per-arena tables (``train``, ``evaluate``) and what each means.

The names are those of every other table (:mod:`currigen.cli._columns`), with navigation's
own: the final distance ``d(600)`` and whether the target was reached.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from typing import Any

from currigen.cli import _columns as core
from currigen.cli._columns import F

FINAL_DISTANCE = "d(600) (m)"
REACHED = "reached"

# Short enough that "  name  meaning" fits 80 columns in --help.
MEANINGS: dict[str, str] = {
    **core.MEANINGS,
    F: "fitness, 0.9 d(600) + 0.1 mean distance; lower is better",
    FINAL_DISTANCE: "distance to the target after the 600 steps, in metres",
    REACHED: "d(600) < 0.05 m",
}

#: The legend under the tables of single policies (``train``, ``evaluate``).
POLICY_LEGEND = (
    "f = 0.9 d(600) + 0.1 mean distance over the 600 steps (lower is better); "
    "reached: d(600) < 0.05 m"
)


def help_epilog(*names: str) -> str:
    """A ``--help`` paragraph listing ``names`` with navigation's meanings."""
    return core.help_epilog(*names, meanings=MEANINGS)


def policy_table(title: Any, arenas: Iterable[Mapping[str, Any]]):
    """The rich table of one policy's results per arena (``train``, ``evaluate``).

    ``arenas`` are the per-arena records of a policy report: ``name``, ``fitness``,
    ``final_distance`` and ``reached``. The caller may add a section of totals.
    """
    from rich.table import Table

    table = Table(title=title, caption=POLICY_LEGEND, caption_justify="left")
    # Numbers keep their width at 80 columns; only a long arena name folds onto more lines.
    table.add_column("arena", overflow="fold")
    table.add_column(F, justify="right", no_wrap=True, min_width=6)
    table.add_column(FINAL_DISTANCE, justify="right", no_wrap=True, min_width=len(FINAL_DISTANCE))
    table.add_column(REACHED, justify="center", no_wrap=True, min_width=len(REACHED))
    for r in arenas:
        table.add_row(
            r["name"],
            f"{r['fitness']:.4f}",
            f"{r['final_distance']:.4f}",
            "yes" if r["reached"] else "no",
        )
    return table
