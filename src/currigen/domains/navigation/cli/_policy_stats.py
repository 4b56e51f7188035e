"""``currigen policy stats``: how well formulas print over many real policies.

It finds every ``best.json`` under the given paths (a run's final s*, each stage's s*, a
``train`` output) and, with ``--elites N``, N elites of every ``archive.json`` (the best ones
first), then times :func:`currigen.gp.readable_formula` on each from a cold SymPy cache, as a
fresh ``currigen policy show`` would. The summary gives, per kind of policy, the share that
printed a formula and LaTeX, the share under the time budget, and the median node counts
before and after simplification.
"""

from __future__ import annotations

import json
import statistics
import time
from collections.abc import Iterator
from dataclasses import asdict, dataclass
from pathlib import Path

from currigen.domains.navigation.cli._common import CliError

KINDS = ("final", "stage", "elite", "policy")


@dataclass(frozen=True)
class FormulaRecord:
    """One policy's formula measurement (seconds are wall time, cpu_seconds process time)."""

    source: str
    kind: str
    tree_nodes: int
    rewritten_nodes: int
    nodes: int
    method: str
    seconds: float
    cpu_seconds: float
    printed: bool
    note: str


def find_policies(paths: list[str], elites: int) -> Iterator[tuple[str, str, object]]:
    """``(source, kind, tree)`` for every policy under ``paths``, in a stable order."""
    from currigen.gp import N_INPUTS, TreeGenotype, load_policy
    from currigen.qd import ArchiveSnapshot

    for raw in paths:
        path = Path(raw)
        if not path.exists():
            raise CliError(f"{path} does not exist; pass run directories or policy files")
        files = [path] if path.is_file() else sorted(path.rglob("*.json"))
        for file in files:
            if file.name == "archive.json" and elites > 0:
                snapshot = ArchiveSnapshot.load(file, TreeGenotype())
                for rank, elite in enumerate(snapshot.best_k(elites)):
                    yield f"{file}#elite{rank}", "elite", elite.solution
            elif file.name == "best.json" or path.is_file():
                kind = _kind(file)
                yield str(file), kind, load_policy(file, n_inputs=N_INPUTS).tree


def _kind(file: Path) -> str:
    if file.parent.parent.name == "stages":
        return "stage"
    if (file.parent / "stages").is_dir():
        return "final"
    return "policy"


def measure(source: str, kind: str, tree, *, time_limit: float, inputs: str) -> FormulaRecord:
    """Times one formula from a cold SymPy cache."""
    from sympy.core.cache import clear_cache

    from currigen.domains.navigation._inputs import NAVIGATION_INPUTS
    from currigen.gp import readable_formula

    clear_cache()
    wall, cpu = time.monotonic(), time.process_time()
    try:
        formula = readable_formula(
            tree, time_limit=time_limit, inputs=inputs, space=NAVIGATION_INPUTS
        )
    except Exception as exc:  # a measurement records a failure instead of stopping
        return FormulaRecord(
            source,
            kind,
            tree.size,
            tree.size,
            tree.size,
            "failed",
            time.monotonic() - wall,
            time.process_time() - cpu,
            False,
            f"{type(exc).__name__}: {exc}",
        )
    return FormulaRecord(
        source=source,
        kind=kind,
        tree_nodes=formula.tree_nodes,
        rewritten_nodes=formula.rewritten_nodes,
        nodes=formula.nodes,
        method=formula.method,
        seconds=time.monotonic() - wall,
        cpu_seconds=time.process_time() - cpu,
        printed=bool(formula.text and formula.latex),
        note=formula.note,
    )


def summary_rows(records: list[FormulaRecord], budget: float) -> list[dict]:
    """One row per kind present, then one for all policies."""
    groups = [(k, [r for r in records if r.kind == k]) for k in KINDS]
    groups = [(k, rs) for k, rs in groups if rs] + [("all", records)]
    rows = []
    for kind, rs in groups:
        med = statistics.median
        rows.append(
            {
                "kind": kind,
                "policies": len(rs),
                "printed_pct": 100.0 * sum(r.printed for r in rs) / len(rs),
                "under_budget_pct": 100.0 * sum(r.seconds < budget for r in rs) / len(rs),
                "median_s": med(r.seconds for r in rs),
                "max_s": max(r.seconds for r in rs),
                "median_cpu_s": med(r.cpu_seconds for r in rs),
                "median_tree_nodes": med(r.tree_nodes for r in rs),
                "median_rewritten_nodes": med(r.rewritten_nodes for r in rs),
                "median_nodes": med(r.nodes for r in rs),
                "sympy_pct": 100.0 * sum(r.method == "sympy" for r in rs) / len(rs),
            }
        )
    return rows


def write_json(path: str, records: list[FormulaRecord], rows: list[dict], settings: dict) -> None:
    from currigen._atomic import atomic_write_text

    payload = {"settings": settings, "summary": rows, "policies": [asdict(r) for r in records]}
    atomic_write_text(Path(path), json.dumps(payload, indent=1))
