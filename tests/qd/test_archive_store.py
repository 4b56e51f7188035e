"""The archive's own cell arrays hold exactly what the pyribs-backed archive held.

``reference_archive.ReferenceBagArchive`` is the archive as it was (every elite stored in a
pyribs ``GridArchive``); the same inserts must give the same acceptances, elites, best elite,
samples (with the same draws) and pyribs contents, objective nudges included.
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from reference_archive import ReferenceBagArchive

import currigen.qd._stage as stage_module
from currigen.qd import BagArchive, BagEvaluation, MapElitesConfig, run_stage
from currigen.qd._archive import _rank_key

# Few distinct values, so that ties with stored elites and within a batch are common.
FITNESS = (0.0, 0.25, 0.25, 0.5, 1.0, 1e-300, np.inf, np.nan)


def _same_elites(got, want) -> None:
    assert len(got) == len(want)
    for g, w in zip(got, want, strict=True):
        assert g.solution is w.solution and g.cell == w.cell
        assert type(g.cell) is int and type(g.fitness) is float
        assert np.float64(g.fitness).tobytes() == np.float64(w.fitness).tobytes()
        for name in ("descriptors", "case_fitness", "case_quality"):
            a, b = getattr(g, name), getattr(w, name)
            assert a.dtype == b.dtype and a.shape == b.shape and a.tobytes() == b.tobytes()


def _same_ribs(got, want) -> None:
    a, b = got.data(), want.data()
    ia, ib = np.argsort(a["index"]), np.argsort(b["index"])
    assert len(got) == len(want)
    for name in ("index", "objective", "measures", "fitness", "case_fitness", "case_quality"):
        assert a[name][ia].tobytes() == b[name][ib].tobytes(), name
    assert all(x is y for x, y in zip(a["solution"][ia], b["solution"][ib], strict=True))


# pyribs' running objective sum overflows with the huge nudged objectives of infinite fitness.
@pytest.mark.filterwarnings("ignore::RuntimeWarning")
@settings(max_examples=80, deadline=None)
@given(
    st.integers(0, 2**32 - 1),
    st.sampled_from([1, 2, 3, 10]),
    st.integers(1, 3),
    st.integers(1, 3),
    st.integers(1, 6),
)
def test_inserts_give_what_the_pyribs_archive_gave(seed, bins, n_dims, n_cases, rounds):
    rng = np.random.default_rng(seed)
    ranges = [(-0.5, 0.5), (0.0, 2.0), (-3.0, -1.0)][:n_dims]
    new = BagArchive(n_cases, bins=bins, ranges=ranges)
    old = ReferenceBagArchive(n_cases, bins=bins, ranges=ranges)
    lo = np.array([r[0] for r in ranges])
    hi = np.array([r[1] for r in ranges])
    for _ in range(rounds):
        p = int(rng.integers(1, 30))
        solutions = [object() for _ in range(p)]
        fitness = np.array([FITNESS[i] for i in rng.integers(len(FITNESS), size=p)])
        fitness = np.where(rng.random(p) < 0.3, rng.uniform(0, 1, p), fitness)
        # Descriptors beyond the ranges too, and a few cells only (to make collisions).
        span = hi - lo
        desc = lo + span * rng.integers(-1, 3, size=(p, n_dims)) / 2.0
        desc = desc + rng.uniform(-0.1, 0.1, size=(p, n_dims)) * span
        case_fitness = rng.uniform(0, 1, size=(p, n_cases))
        case_quality = rng.uniform(0, 1, size=(p, n_cases))
        args = (fitness, desc, case_fitness, case_quality)
        assert new.insert(solutions, *args) == old.insert(solutions, *args)
        assert len(new) == len(old)
        _same_elites(new.elites(), old.elites())
        if len(old):
            _same_elites([new.best()], [min(old.elites(), key=_rank_key)])
            r_new, r_old = np.random.default_rng(seed), np.random.default_rng(seed)
            assert all(
                a is b for a, b in zip(new.sample(r_new, 7), old.sample(r_old, 7), strict=True)
            )
            assert r_new.bit_generator.state == r_old.bit_generator.state
        _same_ribs(new.ribs_archive, old.ribs_archive)
        assert np.array_equal(new.cell_of(desc), old.cell_of(desc))


def test_an_empty_archive_has_no_best_and_an_empty_pyribs_view():
    archive = BagArchive(2)
    with pytest.raises(ValueError, match="empty"):
        archive.best()
    assert len(archive.ribs_archive) == 0 and archive.elites() == []


def test_non_finite_descriptors_are_refused_as_before():
    for archive in (BagArchive(1), ReferenceBagArchive(1)):
        with pytest.raises(ValueError):
            archive.insert([object()], np.array([0.5]), np.array([[np.nan, 0.0]]),
                           np.zeros((1, 1)), np.zeros((1, 1)))  # fmt: skip
        assert len(archive) == 0


class _ReferenceStageArchive(ReferenceBagArchive):
    """The old archive with what the stage asks of it (``best`` was ``min`` over elites)."""

    def __init__(self, n_cases, *, replace_on_tie=True, binning="pyribs", **kwargs):
        assert replace_on_tie and binning == "pyribs"  # the old archive had only these rules
        super().__init__(n_cases, **kwargs)

    def best(self):
        return min(self.elites(), key=_rank_key)

    snapshot = BagArchive.snapshot


class _Vectors:
    def random(self, rng, n):
        return [tuple(rng.uniform(-1, 1, 2)) for _ in range(n)]

    def mutate_all(self, rng, parents):
        return [tuple(np.asarray(p) + rng.normal(0, 0.2, 2)) for p in parents]

    def to_json(self, solution):
        return list(solution)

    def from_json(self, data):
        return tuple(data)


def _evaluate(solutions):
    x = np.round(np.asarray(solutions, dtype=float), 1)  # coarse, so fitness ties are common
    gap = x[:, None, :] - np.array([[0.3, -0.2], [-0.4, 0.1]])[None]
    error = np.abs(gap).sum(axis=2)
    return BagEvaluation(fitness=error, quality=error, solved=error < 0.1, descriptors=gap)


def _stage(warm=None):
    return run_stage(
        _evaluate, genotype=_Vectors(), case_names=["a", "b"], descriptor_ranges=[(-1, 1)] * 2,
        evaluations=400, seed=7, config=MapElitesConfig(n_pop=30, n_batch=20, bins=5),
        warm_start=warm,
    )  # fmt: skip


def test_a_warm_started_stage_is_the_same_as_with_the_pyribs_archive(monkeypatch):
    new = [_stage()]
    new.append(_stage(new[0].archive))
    monkeypatch.setattr(stage_module, "BagArchive", _ReferenceStageArchive)
    old = [_stage()]
    old.append(_stage(old[0].archive))
    for a, b in zip(new, old, strict=True):
        assert a.best == b.best and a.best_fitness == b.best_fitness
        for name in ("evaluations", "fitness", "quality", "best_fitness", "archive_size"):
            assert np.array_equal(getattr(a.progression, name), getattr(b.progression, name))
        assert [e.solution for e in a.archive.elites] == [e.solution for e in b.archive.elites]
        assert [e.fitness for e in a.archive.elites] == [e.fitness for e in b.archive.elites]
