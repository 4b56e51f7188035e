"""The MAP-Elites archive: a pyribs ``GridArchive`` with the replacement rule of SPEC §5.

pyribs replaces an elite only on strict improvement of its (maximized) objective, while the
method replaces on ``f(new) <= f(old)`` and inserts a batch in order. We therefore decide every
insertion ourselves on the exact fitness (kept in the ``fitness`` field) and hand pyribs only
the per-cell winners, nudging the objective by one ulp on ties so that pyribs accepts them.

Solutions are opaque objects (``solution_dtype=object``); the archive only stores them. A
snapshot is written with the genotype's JSON codec.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from ribs.archives import GridArchive

from currigen._atomic import atomic_write_text
from currigen._legacy import upgrade_archive
from currigen.qd._config import check_ranges
from currigen.qd._genotype import Genotype

ARCHIVE_FORMAT = "currigen-archive/2"


@dataclass(frozen=True)
class Elite:
    """One archive elite.

    Attributes:
        solution: The solution (for GP, the tree as evolved, unsimplified).
        fitness: ``f(s; C)``, the mean per-case fitness over the bag (lower is better).
        descriptors: ``(D,)`` mean per-case descriptors over the bag.
        cell: Flat cell index in the grid.
        case_fitness: ``(C,)`` fitness on each case of the bag.
        case_quality: ``(C,)`` quality on each case of the bag.
    """

    solution: Any
    fitness: float
    descriptors: np.ndarray
    cell: int
    case_fitness: np.ndarray
    case_quality: np.ndarray

    def to_dict(self, genotype: Genotype) -> dict:
        return {
            "cell": self.cell,
            "fitness": self.fitness,
            "descriptors": self.descriptors.tolist(),
            "case_fitness": self.case_fitness.tolist(),
            "case_quality": self.case_quality.tolist(),
            "solution": genotype.to_json(self.solution),
        }

    @classmethod
    def from_dict(cls, data: dict, genotype: Genotype) -> Elite:
        return cls(
            solution=genotype.from_json(data["solution"]),
            fitness=float(data["fitness"]),
            descriptors=np.array(data["descriptors"], dtype=np.float64),
            cell=int(data["cell"]),
            case_fitness=np.array(data["case_fitness"], dtype=np.float64),
            case_quality=np.array(data["case_quality"], dtype=np.float64),
        )


def _rank_key(e: Elite) -> tuple[float, int]:
    return (e.fitness, e.cell)  # ties broken by cell index, so ranking is deterministic


class BagArchive:
    """A grid of elites over the descriptor space.

    Args:
        n_cases: Size of the bag the elites were evaluated on.
        bins: Bins per descriptor (one number for all, or one per descriptor).
        ranges: ``(low, high)`` of each descriptor; values outside fall in the edge bins.
    """

    def __init__(
        self,
        n_cases: int,
        *,
        bins: int | Sequence[int] = 10,
        ranges: Sequence[tuple[float, float]] = ((-0.5, 0.5), (-0.5, 0.5)),
    ) -> None:
        self.n_cases = n_cases
        self.ranges = check_ranges(ranges)
        n_dims = len(self.ranges)
        self.bins = (int(bins),) * n_dims if np.ndim(bins) == 0 else tuple(int(b) for b in bins)
        if len(self.bins) != n_dims:
            raise ValueError(f"{len(self.bins)} bin counts for {n_dims} descriptor ranges")
        self._archive = GridArchive(
            solution_dim=(),
            dims=list(self.bins),
            ranges=list(self.ranges),
            solution_dtype=object,
            extra_fields={
                "fitness": ((), np.float64),
                "case_fitness": ((n_cases,), np.float64),
                "case_quality": ((n_cases,), np.float64),
            },
        )

    @property
    def ribs_archive(self) -> GridArchive:
        """The underlying pyribs archive (e.g. for ``ribs.visualize``)."""
        return self._archive

    @property
    def n_descriptors(self) -> int:
        return len(self.ranges)

    def __len__(self) -> int:
        return len(self._archive)

    def _measures(self, descriptors: np.ndarray) -> np.ndarray:
        return np.asarray(descriptors, dtype=np.float64).reshape(-1, self.n_descriptors)

    def cell_of(self, descriptors: np.ndarray) -> np.ndarray:
        """Flat cell indices, ``(n,)``, of ``(n, D)`` descriptors (clipped to the edges)."""
        return self._archive.index_of(self._measures(descriptors))

    def insert(
        self,
        solutions: Sequence[Any],
        fitness: np.ndarray,
        descriptors: np.ndarray,
        case_fitness: np.ndarray,
        case_quality: np.ndarray,
    ) -> int:
        """Inserts a batch in order; returns how many entered (counting later overwrites).

        An empty cell accepts the newcomer; an occupied cell is replaced if
        ``f(new) <= f(old)``.

        Args:
            solutions: P solutions.
            fitness: ``(P,)`` fitness on the bag.
            descriptors: ``(P, D)`` descriptors.
            case_fitness: ``(P, C)`` per-case fitness.
            case_quality: ``(P, C)`` per-case quality.
        """
        fitness = np.asarray(fitness, dtype=np.float64)
        measures = self._measures(descriptors)
        cells = self._archive.index_of(measures)
        occupied, current = self._archive.retrieve(measures)
        best: dict[int, float] = {}
        stored_objective: dict[int, float] = {}
        for k, cell in enumerate(cells.tolist()):
            if cell not in best:
                best[cell] = float(current["fitness"][k]) if occupied[k] else np.inf
                stored_objective[cell] = float(current["objective"][k]) if occupied[k] else -np.inf
        winners: dict[int, int] = {}
        entered = 0
        for k, cell in enumerate(cells.tolist()):
            if fitness[k] <= best[cell]:
                best[cell] = float(fitness[k])
                winners[cell] = k
                entered += 1
        if not winners:
            return 0
        picks = np.array([winners[c] for c in sorted(winners)], dtype=np.int64)
        objective = -fitness[picks]
        floor = np.array([stored_objective[c] for c in sorted(winners)])
        # pyribs needs a strict improvement; a tie (or a sub-ulp gain) is nudged above it.
        objective = np.where(objective > floor, objective, np.nextafter(floor, np.inf))
        chosen = np.empty(len(picks), dtype=object)
        for i, k in enumerate(picks):
            chosen[i] = solutions[k]
        self._archive.add(
            chosen,
            objective,
            measures[picks],
            fitness=fitness[picks],
            case_fitness=np.asarray(case_fitness).reshape(len(fitness), -1)[picks],
            case_quality=np.asarray(case_quality).reshape(len(fitness), -1)[picks],
        )
        return entered

    def elites(self) -> list[Elite]:
        """All elites, ordered by cell index."""
        if len(self._archive) == 0:
            return []
        data = self._archive.data()
        order = np.argsort(data["index"], kind="stable")
        return [
            Elite(
                solution=data["solution"][i],
                fitness=float(data["fitness"][i]),
                descriptors=np.array(data["measures"][i], dtype=np.float64),
                cell=int(data["index"][i]),
                case_fitness=np.array(data["case_fitness"][i], dtype=np.float64),
                case_quality=np.array(data["case_quality"][i], dtype=np.float64),
            )
            for i in order
        ]

    def sample(self, rng: np.random.Generator, n: int) -> list[Any]:
        """Draws ``n`` elites' solutions uniformly with replacement (cell order fixes the draw)."""
        data = self._archive.data(["solution", "index"])
        order = np.argsort(data["index"], kind="stable")
        picks = rng.integers(len(order), size=n)
        return [data["solution"][order[i]] for i in picks]

    def snapshot(self, case_names: Sequence[str] = ()) -> ArchiveSnapshot:
        return ArchiveSnapshot(
            elites=tuple(self.elites()),
            bins=self.bins,
            descriptor_ranges=self.ranges,
            case_names=tuple(case_names),
        )


@dataclass(frozen=True)
class ArchiveSnapshot:
    """A saved archive: its elites and the grid that held them."""

    elites: tuple[Elite, ...]
    bins: tuple[int, ...] = (10, 10)
    descriptor_ranges: tuple[tuple[float, float], ...] = ((-0.5, 0.5), (-0.5, 0.5))
    case_names: tuple[str, ...] = ()

    def best(self) -> Elite:
        """The elite with the lowest fitness (``s*``); ties go to the lowest cell index."""
        if not self.elites:
            raise ValueError("the archive is empty; run at least one evaluation first")
        return min(self.elites, key=_rank_key)

    def best_k(self, k: int) -> list[Elite]:
        """The ``k`` elites of lowest fitness, best first."""
        return sorted(self.elites, key=_rank_key)[:k]

    def to_dict(self, genotype: Genotype) -> dict:
        return {
            "format": ARCHIVE_FORMAT,
            "bins": list(self.bins),
            "descriptor_ranges": [list(r) for r in self.descriptor_ranges],
            "case_names": list(self.case_names),
            "elites": [e.to_dict(genotype) for e in self.elites],
        }

    @classmethod
    def from_dict(cls, data: dict, genotype: Genotype) -> ArchiveSnapshot:
        """Read :meth:`to_dict`'s output, or a ``currigen-archive/1`` snapshot."""
        data = upgrade_archive(data)
        if data.get("format") != ARCHIVE_FORMAT:
            raise ValueError(
                f"not a currigen archive snapshot (format={data.get('format')!r}); expected "
                "an archive.json written by currigen train or currigen run"
            )
        return cls(
            elites=tuple(Elite.from_dict(e, genotype) for e in data["elites"]),
            bins=tuple(int(b) for b in data["bins"]),
            descriptor_ranges=check_ranges(data["descriptor_ranges"]),
            case_names=tuple(data.get("case_names", ())),
        )

    def save(self, path: str | Path, genotype: Genotype) -> None:
        """Writes the snapshot as JSON, atomically (floats round-trip exactly)."""
        atomic_write_text(Path(path), json.dumps(self.to_dict(genotype)))

    @classmethod
    def load(cls, path: str | Path, genotype: Genotype) -> ArchiveSnapshot:
        path = Path(path)
        try:
            data = json.loads(path.read_text())
        except FileNotFoundError as exc:
            raise FileNotFoundError(f"no archive snapshot at {path}") from exc
        except json.JSONDecodeError as exc:
            raise ValueError(f"{path} is not valid JSON ({exc}); the snapshot is damaged") from exc
        return cls.from_dict(data, genotype)
