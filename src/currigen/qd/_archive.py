"""The MAP-Elites archive: a pyribs ``GridArchive`` with the replacement rule of SPEC §5.

pyribs replaces an elite only on strict improvement of its (maximized) objective, while the
method replaces on ``f(new) <= f(old)`` and inserts a batch in order. We therefore decide every
insertion ourselves on the exact fitness (kept in the ``fitness`` field) and hand pyribs only
the per-cell winners, nudging the objective by one ulp on ties so that pyribs accepts them.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from ribs.archives import GridArchive

from currigen._atomic import atomic_write_text
from currigen.gp import Tree


@dataclass(frozen=True)
class Elite:
    """One archive elite.

    Attributes:
        tree: The policy (genotype as evolved, unsimplified).
        fitness: ``f(s; C)``, the mean ``f_single`` over the bag (lower is better).
        descriptors: ``(2,)`` mean final ``x - x_target`` and ``y - y_target``, metres.
        cell: Flat cell index in the grid.
        case_fitness: ``(C,)`` ``f_single`` on each case of the bag.
        case_final_distance: ``(C,)`` final distance on each case, metres.
    """

    tree: Tree
    fitness: float
    descriptors: np.ndarray
    cell: int
    case_fitness: np.ndarray
    case_final_distance: np.ndarray

    def to_dict(self) -> dict:
        return {
            "cell": self.cell,
            "fitness": self.fitness,
            "descriptors": self.descriptors.tolist(),
            "case_fitness": self.case_fitness.tolist(),
            "case_final_distance": self.case_final_distance.tolist(),
            "tree": self.tree.to_dict(),
        }

    @classmethod
    def from_dict(cls, data: dict) -> Elite:
        return cls(
            tree=Tree.from_dict(data["tree"]),
            fitness=float(data["fitness"]),
            descriptors=np.array(data["descriptors"], dtype=np.float64),
            cell=int(data["cell"]),
            case_fitness=np.array(data["case_fitness"], dtype=np.float64),
            case_final_distance=np.array(data["case_final_distance"], dtype=np.float64),
        )


def _rank_key(e: Elite) -> tuple[float, int]:
    return (e.fitness, e.cell)  # ties broken by cell index, so ranking is deterministic


class BagArchive:
    """A 2-D grid of elites over the descriptor space.

    Args:
        n_cases: Size of the bag the elites were evaluated on.
        bins: Bins per descriptor.
        descriptor_range: Domain of each descriptor, metres.
    """

    def __init__(self, n_cases: int, *, bins: int = 10, descriptor_range=(-0.5, 0.5)) -> None:
        self.n_cases = n_cases
        self.bins = bins
        self.descriptor_range = tuple(descriptor_range)
        self._archive = GridArchive(
            solution_dim=(),
            dims=[bins, bins],
            ranges=[self.descriptor_range, self.descriptor_range],
            solution_dtype=object,
            extra_fields={
                "fitness": ((), np.float64),
                "case_fitness": ((n_cases,), np.float64),
                "case_final_distance": ((n_cases,), np.float64),
            },
        )

    @property
    def ribs_archive(self) -> GridArchive:
        """The underlying pyribs archive (e.g. for ``ribs.visualize``)."""
        return self._archive

    def __len__(self) -> int:
        return len(self._archive)

    def cell_of(self, descriptors: np.ndarray) -> np.ndarray:
        """Flat cell indices, ``(n,)``, of ``(n, 2)`` descriptors (clipped to the edges)."""
        return self._archive.index_of(np.asarray(descriptors, dtype=np.float64).reshape(-1, 2))

    def insert(
        self,
        trees: Sequence[Tree],
        fitness: np.ndarray,
        descriptors: np.ndarray,
        case_fitness: np.ndarray,
        case_final_distance: np.ndarray,
    ) -> int:
        """Inserts a batch in order; returns how many entered (counting later overwrites).

        An empty cell accepts the newcomer; an occupied cell is replaced if
        ``f(new) <= f(old)``.
        """
        fitness = np.asarray(fitness, dtype=np.float64)
        cells = self.cell_of(descriptors)
        occupied, current = self._archive.retrieve(np.asarray(descriptors).reshape(-1, 2))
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
        solutions = np.empty(len(picks), dtype=object)
        for i, k in enumerate(picks):
            solutions[i] = trees[k]
        self._archive.add(
            solutions,
            objective,
            np.asarray(descriptors, dtype=np.float64).reshape(-1, 2)[picks],
            fitness=fitness[picks],
            case_fitness=np.asarray(case_fitness).reshape(len(fitness), -1)[picks],
            case_final_distance=np.asarray(case_final_distance).reshape(len(fitness), -1)[picks],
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
                tree=data["solution"][i],
                fitness=float(data["fitness"][i]),
                descriptors=np.array(data["measures"][i], dtype=np.float64),
                cell=int(data["index"][i]),
                case_fitness=np.array(data["case_fitness"][i], dtype=np.float64),
                case_final_distance=np.array(data["case_final_distance"][i], dtype=np.float64),
            )
            for i in order
        ]

    def sample_trees(self, rng: np.random.Generator, n: int) -> list[Tree]:
        """Draws ``n`` elites' trees uniformly with replacement (cell order fixes the draw)."""
        data = self._archive.data(["solution", "index"])
        order = np.argsort(data["index"], kind="stable")
        picks = rng.integers(len(order), size=n)
        return [data["solution"][order[i]] for i in picks]

    def snapshot(self, case_names: Sequence[str] = ()) -> ArchiveSnapshot:
        return ArchiveSnapshot(
            elites=tuple(self.elites()),
            bins=self.bins,
            descriptor_range=self.descriptor_range,
            case_names=tuple(case_names),
        )


@dataclass(frozen=True)
class ArchiveSnapshot:
    """A saved archive: its elites and the grid that held them."""

    elites: tuple[Elite, ...]
    bins: int = 10
    descriptor_range: tuple[float, float] = (-0.5, 0.5)
    case_names: tuple[str, ...] = ()

    def best(self) -> Elite:
        """The elite with the lowest fitness (``s*``); ties go to the lowest cell index."""
        if not self.elites:
            raise ValueError("the archive is empty; run at least one evaluation first")
        return min(self.elites, key=_rank_key)

    def best_k(self, k: int) -> list[Elite]:
        """The ``k`` elites of lowest fitness, best first."""
        return sorted(self.elites, key=_rank_key)[:k]

    def to_dict(self) -> dict:
        return {
            "format": "currigen-archive/1",
            "bins": self.bins,
            "descriptor_range": list(self.descriptor_range),
            "case_names": list(self.case_names),
            "elites": [e.to_dict() for e in self.elites],
        }

    @classmethod
    def from_dict(cls, data: dict) -> ArchiveSnapshot:
        if data.get("format") != "currigen-archive/1":
            raise ValueError(
                f"not a currigen archive snapshot (format={data.get('format')!r}); expected "
                "an archive.json written by currigen train or currigen run"
            )
        return cls(
            elites=tuple(Elite.from_dict(e) for e in data["elites"]),
            bins=int(data["bins"]),
            descriptor_range=tuple(data["descriptor_range"]),
            case_names=tuple(data.get("case_names", ())),
        )

    def save(self, path: str | Path) -> None:
        """Writes the snapshot as JSON, atomically (floats round-trip exactly)."""
        atomic_write_text(Path(path), json.dumps(self.to_dict()))

    @classmethod
    def load(cls, path: str | Path) -> ArchiveSnapshot:
        path = Path(path)
        try:
            data = json.loads(path.read_text())
        except FileNotFoundError as exc:
            raise FileNotFoundError(f"no archive snapshot at {path}") from exc
        except json.JSONDecodeError as exc:
            raise ValueError(f"{path} is not valid JSON ({exc}); the snapshot is damaged") from exc
        return cls.from_dict(data)
