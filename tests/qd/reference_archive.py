"""The archive as it was before issue 12 (every elite kept in pyribs): an oracle for tests."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
from ribs.archives import GridArchive

from currigen.qd._archive import Elite
from currigen.qd._config import check_ranges


class ReferenceBagArchive:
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
