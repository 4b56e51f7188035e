"""Loads the authors' simulator outputs in ``tests/data/oracle/`` (see its README)."""

from __future__ import annotations

import gzip
import json
from dataclasses import dataclass
from functools import cache
from pathlib import Path

import numpy as np

from currigen.domains.navigation.sim._jgea import JgeaArena
from currigen.gp import Tree
from currigen.gp._jgea_syntax import parse_jgea_tree

ORACLE = Path(__file__).resolve().parents[3] / "data" / "oracle"
VARIANTS = ("jan11", "jan29")


@dataclass(frozen=True)
class OracleTree:
    id: str
    kind: str
    height: int
    size: int
    text: str


@cache
def oracle_trees() -> tuple[OracleTree, ...]:
    """The 54 trees of ``trees.txt``, in file order."""
    out = []
    for line in (ORACLE / "trees.txt").read_text(encoding="utf-8").splitlines():
        if line.startswith("#") or not line.strip():
            continue
        tid, kind, height, size, text = line.split("\t")
        out.append(OracleTree(tid, kind, int(height), int(size), text))
    return tuple(out)


@cache
def parsed_trees() -> dict[str, Tree]:
    return {t.id: parse_jgea_tree(t.text) for t in oracle_trees()}


def arena_of(record: dict) -> JgeaArena:
    """An ``arenas.json`` entry as a :class:`JgeaArena` (walls in JGEA's point order)."""
    walls = np.array([[*p1, *p2] for p1, p2 in record["walls"]], dtype=np.float64)
    return JgeaArena(
        segments=walls.reshape(-1, 4),
        start=tuple(record["start"]),
        heading=record["startHeading"],
        target=tuple(record["target"]),
        extent=tuple(record["extent"]),
    )


@cache
def oracle_arenas() -> dict[str, JgeaArena]:
    """The 16 arenas of ``arenas.txt`` by name, in file order."""
    data = json.loads((ORACLE / "arenas.json").read_text(encoding="utf-8"))
    return {a["name"]: arena_of(a) for a in data["arenas"]}


@cache
def golden_runs(variant: str) -> tuple[dict, ...]:
    """The ``run`` records of ``golden-<variant>.jsonl.gz``."""
    with gzip.open(ORACLE / f"golden-{variant}.jsonl.gz", "rt", encoding="utf-8") as f:
        records = [json.loads(line) for line in f if line.strip()]
    return tuple(r for r in records if r["type"] == "run")


@cache
def stable_runs(variant: str) -> dict[str, bool]:
    """``tree@arena`` -> whether 1-ulp math changes leave the run within 1e-9."""
    with gzip.open(ORACLE / "crosscheck.json.gz", "rt", encoding="utf-8") as f:
        runs = json.load(f)["runs"][variant]
    return {key: entry["stable"] for key, entry in runs.items()}
