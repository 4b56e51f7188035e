"""The MAP-Elites archive: a grid of elites with the replacement rule of design §5.

The grid is pyribs' ``GridArchive`` (its ``index_of`` decides the cell of a descriptor), and
the archive can be read as one (:attr:`BagArchive.ribs_archive`). pyribs replaces an elite
only on strict improvement of its (maximized) objective, while the method replaces on
``f(new) <= f(old)`` and inserts a batch in order. Every insertion is therefore decided on the
exact fitness, and the elites are kept in the archive's own per-cell arrays (design §5 keeps
pyribs "unless measurement shows that it costs real time": its ``retrieve`` and ``add`` were
most of the time the archive took in a full run). The pyribs view holds the per-cell
winners with objective ``-f``, nudged by one ulp on ties as pyribs would need to accept them.
JGEA's rules (a strict improvement only, and its own bin formula) are options of the archive,
for the ``jgea`` profile.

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


def _jgea_bins(measures: np.ndarray, ranges, bins: tuple[int, ...]) -> np.ndarray:
    """JGEA's bin of each descriptor (``MapElites.Descriptor.coordinate`` at JGEA 15a32de1):
    ``min((int) (normalize(v) * n), n - 1)``, where ``normalize`` clips to the range first.

    Java's ``(int)`` of NaN is 0, so a NaN descriptor lands in bin 0 as it does there.
    """
    out = np.empty(measures.shape, dtype=np.int64)
    for d, ((lo, hi), n) in enumerate(zip(ranges, bins, strict=True)):
        normalized = (np.minimum(np.maximum(measures[:, d], lo), hi) - lo) / (hi - lo)
        scaled = np.nan_to_num(normalized * n, nan=0.0)
        out[:, d] = np.minimum(scaled.astype(np.int64), n - 1)
    return out


def _rank_key(e: Elite) -> tuple[float, int]:
    return (e.fitness, e.cell)  # ties broken by cell index, so ranking is deterministic


class BagArchive:
    """A grid of elites over the descriptor space.

    The elites live in one array per field, indexed by cell; the grid geometry (which cell a
    descriptor falls in) is pyribs' ``GridArchive.index_of``; :attr:`ribs_archive` gives the
    elites as a pyribs archive.

    Args:
        n_cases: Size of the bag the elites were evaluated on.
        bins: Bins per descriptor (one number for all, or one per descriptor).
        ranges: ``(low, high)`` of each descriptor; values outside fall in the edge bins.
        replace_on_tie: Whether a newcomer of equal fitness replaces the elite (design §5);
            False: only a strictly better one does (JGEA's archive).
        binning: Whose rule puts a descriptor in a bin: ``"pyribs"`` (``index_of``) or
            ``"jgea"`` (see :class:`~currigen.qd.MapElitesConfig`).
    """

    def __init__(
        self,
        n_cases: int,
        *,
        bins: int | Sequence[int] = 10,
        ranges: Sequence[tuple[float, float]] = ((-0.5, 0.5), (-0.5, 0.5)),
        replace_on_tie: bool = True,
        binning: str = "pyribs",
    ) -> None:
        self.n_cases = n_cases
        self.replace_on_tie = bool(replace_on_tie)
        if binning not in ("pyribs", "jgea"):
            raise ValueError(f"binning must be 'pyribs' or 'jgea', got {binning!r}")
        self.binning = binning
        self.ranges = check_ranges(ranges)
        n_dims = len(self.ranges)
        self.bins = (int(bins),) * n_dims if np.ndim(bins) == 0 else tuple(int(b) for b in bins)
        if len(self.bins) != n_dims:
            raise ValueError(f"{len(self.bins)} bin counts for {n_dims} descriptor ranges")
        self._grid = self._empty_ribs_archive()
        n_cells = int(np.prod(self.bins))
        self._occupied = np.zeros(n_cells, dtype=bool)
        self._solution = np.empty(n_cells, dtype=object)
        self._fitness = np.zeros(n_cells)
        # What pyribs would hold as the objective: -fitness, nudged up by an ulp where a
        # newcomer tied (pyribs only replaces on a strict improvement).
        self._objective = np.zeros(n_cells)
        self._measures = np.zeros((n_cells, n_dims))
        self._case_fitness = np.zeros((n_cells, n_cases))
        self._case_quality = np.zeros((n_cells, n_cases))
        self._ribs_view: GridArchive | None = None

    def _empty_ribs_archive(self) -> GridArchive:
        return GridArchive(
            solution_dim=(),
            dims=list(self.bins),
            ranges=list(self.ranges),
            solution_dtype=object,
            extra_fields={
                "fitness": ((), np.float64),
                "case_fitness": ((self.n_cases,), np.float64),
                "case_quality": ((self.n_cases,), np.float64),
            },
        )

    @property
    def ribs_archive(self) -> GridArchive:
        """The elites as a pyribs ``GridArchive`` (e.g. for ``ribs.visualize``).

        It is built from the elites when asked for after a change; changing it does not
        change this archive.
        """
        if self._ribs_view is None:
            view = self._empty_ribs_archive()
            cells = np.flatnonzero(self._occupied)
            if len(cells):
                view.add(
                    self._solution[cells],
                    self._objective[cells],
                    self._measures[cells],
                    fitness=self._fitness[cells],
                    case_fitness=self._case_fitness[cells],
                    case_quality=self._case_quality[cells],
                )
            self._ribs_view = view
        return self._ribs_view

    @property
    def n_descriptors(self) -> int:
        return len(self.ranges)

    def __len__(self) -> int:
        return int(np.count_nonzero(self._occupied))

    def _measures_of(self, descriptors: np.ndarray) -> np.ndarray:
        return np.asarray(descriptors, dtype=np.float64).reshape(-1, self.n_descriptors)

    def cell_of(self, descriptors: np.ndarray) -> np.ndarray:
        """Flat cell indices, ``(n,)``, of ``(n, D)`` descriptors (clipped to the edges)."""
        measures = self._measures_of(descriptors)
        if self.binning == "pyribs":
            return self._grid.index_of(measures)
        return self._grid.grid_to_int_index(_jgea_bins(measures, self.ranges, self.bins))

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
        ``f(new) <= f(old)`` (``f(new) < f(old)`` without ``replace_on_tie``).

        Args:
            solutions: P solutions.
            fitness: ``(P,)`` fitness on the bag.
            descriptors: ``(P, D)`` descriptors.
            case_fitness: ``(P, C)`` per-case fitness.
            case_quality: ``(P, C)`` per-case quality.
        """
        fitness = np.asarray(fitness, dtype=np.float64)
        measures = self._measures_of(descriptors)
        cells = self.cell_of(measures)
        stored = np.where(self._occupied[cells], self._fitness[cells], np.inf)
        best = dict(zip(cells.tolist(), stored.tolist(), strict=True))
        winners: dict[int, int] = {}
        entered = 0
        ties = self.replace_on_tie
        for k, (cell, f) in enumerate(zip(cells.tolist(), fitness.tolist(), strict=True)):
            if f < best[cell] or (ties and f == best[cell]):
                best[cell] = f
                winners[cell] = k
                entered += 1
        if not winners:
            return 0
        won = np.array(sorted(winners), dtype=np.int64)
        picks = np.array([winners[c] for c in won.tolist()], dtype=np.int64)
        objective = -fitness[picks]
        floor = np.where(self._occupied[won], self._objective[won], -np.inf)
        # A tie (or a sub-ulp gain) is nudged above the stored objective, as pyribs needs.
        objective = np.where(objective > floor, objective, np.nextafter(floor, np.inf))
        if not np.isfinite(objective).all():
            raise ValueError("objective must be finite (an elite's fitness was -inf)")
        n = len(fitness)
        self._occupied[won] = True
        for cell, k in zip(won.tolist(), picks.tolist(), strict=True):
            self._solution[cell] = solutions[k]
        self._fitness[won] = fitness[picks]
        self._objective[won] = objective
        self._measures[won] = measures[picks]
        self._case_fitness[won] = np.asarray(case_fitness, dtype=np.float64).reshape(n, -1)[picks]
        self._case_quality[won] = np.asarray(case_quality, dtype=np.float64).reshape(n, -1)[picks]
        self._ribs_view = None
        return entered

    def _elite(self, cell: int) -> Elite:
        return Elite(
            solution=self._solution[cell],
            fitness=float(self._fitness[cell]),
            descriptors=self._measures[cell].copy(),
            cell=cell,
            case_fitness=self._case_fitness[cell].copy(),
            case_quality=self._case_quality[cell].copy(),
        )

    def elites(self) -> list[Elite]:
        """All elites, ordered by cell index."""
        return [self._elite(cell) for cell in np.flatnonzero(self._occupied).tolist()]

    def best(self) -> Elite:
        """The elite of lowest fitness (``s*``); ties go to the lowest cell index."""
        cells = np.flatnonzero(self._occupied)
        if not len(cells):
            raise ValueError("the archive is empty; insert at least one solution first")
        # No NaN fitness ever enters (``NaN <= x`` is false), so argmin is the minimum, and
        # it takes the first, lowest, cell of a tie.
        return self._elite(int(cells[np.argmin(self._fitness[cells])]))

    def sample(self, rng: np.random.Generator, n: int) -> list[Any]:
        """Draws ``n`` elites' solutions uniformly with replacement (cell order fixes the draw)."""
        order = np.flatnonzero(self._occupied)
        picks = rng.integers(len(order), size=n)
        return self._solution[order[picks]].tolist()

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
