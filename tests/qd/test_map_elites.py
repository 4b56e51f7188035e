"""MAP-Elites: replacement rule, binning, warm start, progression and snapshots."""

from __future__ import annotations

import numpy as np
import pytest

from currigen.domains.navigation import train_stage as run_stage
from currigen.domains.navigation.arena import load_builtin
from currigen.gp import Tree, TreeGenotype, ramped_half_and_half
from currigen.qd import ArchiveSnapshot, BagArchive, MapElitesConfig
from currigen.qd import warm_start_population as warm

TREES = TreeGenotype()


def _leaf(v: float) -> Tree:
    return Tree(np.array([11], np.int8), np.array([v]))


def _insert(archive, trees, fitness, descriptors):
    f = np.asarray(fitness, float)
    return archive.insert(trees, f, np.asarray(descriptors, float), f[:, None], f[:, None])


def test_an_empty_cell_accepts_and_an_occupied_cell_is_replaced_on_less_or_equal_fitness():
    archive = BagArchive(1)
    a, b, c, d = (_leaf(v) for v in (1.0, 2.0, 3.0, 4.0))
    assert _insert(archive, [a], [0.5], [[0.01, 0.01]]) == 1
    assert _insert(archive, [b], [0.6], [[0.02, 0.02]]) == 0  # worse: rejected
    assert _insert(archive, [c], [0.5], [[0.02, 0.02]]) == 1  # equal: replaces
    assert archive.elites()[0].solution == c
    assert _insert(archive, [d], [0.4], [[0.03, 0.03]]) == 1  # better: replaces
    assert archive.elites()[0].solution == d and archive.elites()[0].fitness == 0.4


def test_a_batch_is_inserted_in_order_so_the_last_of_equal_newcomers_wins():
    archive = BagArchive(1)
    trees = [_leaf(v) for v in (1.0, 2.0, 3.0)]
    _insert(archive, trees, [0.3, 0.3, 0.7], [[0.0, 0.0]] * 3)
    (elite,) = archive.elites()
    assert elite.solution == trees[1] and elite.fitness == 0.3
    # A tie with the stored elite, twice in a row, keeps replacing it.
    _insert(archive, [trees[2]], [0.3], [[0.0, 0.0]])
    _insert(archive, [trees[0]], [0.3], [[0.0, 0.0]])
    assert archive.elites()[0].solution == trees[0]


def test_descriptors_fall_into_ten_equal_bins_and_outside_values_clip_to_the_edges():
    archive = BagArchive(1)
    cells = archive.cell_of(np.array([[-0.45, -0.45], [0.45, 0.45], [-3.0, 9.0], [0.05, -0.05]]))
    grid = archive.ribs_archive.int_to_grid_index(cells)
    assert grid.tolist() == [[0, 0], [9, 9], [0, 9], [5, 4]]


def test_warm_start_takes_the_best_quarter_their_mutants_and_fresh_trees():
    rng = np.random.default_rng(0)
    archive = BagArchive(1)
    trees = ramped_half_and_half(rng, 60)
    desc = rng.uniform(-0.5, 0.5, (60, 2))
    _insert(archive, trees, rng.uniform(0, 1, 60), desc)
    snap = archive.snapshot()
    config = MapElitesConfig()
    pop = warm(snap, np.random.default_rng(1), config, TREES)
    best = [e.solution for e in snap.best_k(25)]
    assert len(pop) == 100
    assert pop[:25] == best
    assert all(m != b for m, b in zip(pop[25:50], best, strict=True))
    assert not set(pop[50:]) & set(best)


def test_a_stage_spends_exactly_its_budget_and_records_progression_per_case():
    arenas = load_builtin("expert")[:2]
    result = run_stage(arenas, evaluations=350, seed=3)
    prog = result.progression
    assert result.evaluations == 350
    assert prog.evaluations.tolist() == [100, 200, 300, 350]
    assert prog.fitness.shape == (4, 2) and prog.quality.shape == (4, 2)
    assert np.all(np.diff(prog.best_fitness) <= 0)  # best-so-far never worsens
    assert result.best_fitness == pytest.approx(result.per_case_fitness.mean())
    assert result.best == result.archive.best().solution


def test_the_same_seed_gives_the_same_stage_and_a_warm_start_is_reproducible(tmp_path):
    arenas = load_builtin("expert")[:2]
    a = run_stage(arenas[:1], evaluations=200, seed=5)
    b = run_stage(arenas[:1], evaluations=200, seed=5)
    assert a.best == b.best and np.array_equal(a.progression.fitness, b.progression.fitness)
    a.archive.save(tmp_path / "archive.json", TREES)
    loaded = ArchiveSnapshot.load(tmp_path / "archive.json", TREES)
    assert [e.solution for e in loaded.elites] == [e.solution for e in a.archive.elites]
    assert [e.fitness for e in loaded.elites] == [e.fitness for e in a.archive.elites]
    w1 = run_stage(arenas, evaluations=200, seed=6, warm_start=a.archive)
    w2 = run_stage(arenas, evaluations=200, seed=6, warm_start=loaded)
    assert w1.best == w2.best and w1.best_fitness == w2.best_fitness


def test_a_damaged_snapshot_gives_a_clear_error(tmp_path):
    path = tmp_path / "archive.json"
    path.write_text("{not json")
    with pytest.raises(ValueError, match="damaged"):
        ArchiveSnapshot.load(path, TREES)
    path.write_text('{"format": "something-else"}')
    with pytest.raises(ValueError, match="currigen archive"):
        ArchiveSnapshot.load(path, TREES)
