"""MAP-Elites with JGEA's rules: strict replacement, JGEA's bins and the seeded warm start."""

from __future__ import annotations

import numpy as np
import pytest

from currigen.gp import Tree
from currigen.qd import BagArchive, MapElitesConfig, seeded_population, warm_start_population


def _leaf(v: float) -> Tree:
    return Tree(np.array([11], np.int8), np.array([v]))


def _insert(archive, trees, fitness, descriptors):
    f = np.asarray(fitness, float)
    return archive.insert(trees, f, np.asarray(descriptors, float), f[:, None], f[:, None])


def test_without_replace_on_tie_an_equal_newcomer_leaves_the_elite_in_place():
    archive = BagArchive(1, replace_on_tie=False)
    a, b, c = (_leaf(v) for v in (1.0, 2.0, 3.0))
    assert _insert(archive, [a], [0.5], [[0.01, 0.01]]) == 1
    assert _insert(archive, [b], [0.5], [[0.02, 0.02]]) == 0  # equal: kept out
    assert archive.elites()[0].solution == a
    assert _insert(archive, [c], [0.4], [[0.03, 0.03]]) == 1  # strictly better: replaces
    assert archive.elites()[0].solution == c


def test_in_one_batch_the_first_of_equal_newcomers_wins_without_replace_on_tie():
    archive = BagArchive(1, replace_on_tie=False)
    trees = [_leaf(v) for v in (1.0, 2.0, 3.0)]
    _insert(archive, trees, [0.3, 0.3, 0.7], [[0.0, 0.0]] * 3)
    assert archive.elites()[0].solution == trees[0]


def test_jgea_bins_divide_before_they_scale_and_clip_to_the_edges():
    ranges = ((-0.25, 0.25), (-0.25, 0.25))
    archive = BagArchive(1, ranges=ranges, binning="jgea")
    points = np.array([[-0.25, 0.25], [-9.0, 9.0], [0.0, -0.2], [0.049999999, 0.05]])
    grid = archive.ribs_archive.int_to_grid_index(archive.cell_of(points))
    # JGEA: min((int) (((clip(v) - lo) / (hi - lo)) * 10), 9); -0.2 gives 0.0999... * 10,
    # just below 1, so bin 0 (pyribs' epsilon would make it 1).
    assert grid.tolist() == [[0, 9], [0, 9], [5, 0], [5, 6]]


def test_a_descriptor_just_below_a_bin_edge_stays_below_it_under_jgea_but_not_pyribs():
    # pyribs adds an epsilon of 1e-6 before it truncates; JGEA does not.
    ranges = ((-0.25, 0.25),) * 2
    below = np.nextafter(0.05, 0.0) - 1e-9
    points = np.array([[below, below]])
    jgea = BagArchive(1, ranges=ranges, binning="jgea")
    ribs = BagArchive(1, ranges=ranges)
    assert jgea.ribs_archive.int_to_grid_index(jgea.cell_of(points)).tolist() == [[5, 5]]
    assert ribs.ribs_archive.int_to_grid_index(ribs.cell_of(points)).tolist() == [[6, 6]]


def test_a_nan_descriptor_falls_in_bin_zero_as_javas_int_cast_puts_it():
    archive = BagArchive(1, ranges=((-0.25, 0.25),) * 2, binning="jgea")
    grid = archive.ribs_archive.int_to_grid_index(archive.cell_of(np.array([[np.nan, 0.2]])))
    assert grid.tolist() == [[0, 9]]


class _CountingGenotype:
    """Solutions are strings; a mutant says which operator made it and from what."""

    def random(self, rng, n):
        return [f"fresh{i}" for i in range(n)]

    def mutate_all(self, rng, parents):
        return [f"first({p})" for p in parents]

    def mutate_any_all(self, rng, parents):
        return [f"any({p})" for p in parents]


def test_seeded_population_has_one_seed_forty_nine_mutants_of_seeds_and_fifty_fresh():
    seeds = [f"s{i}" for i in range(25)]
    config = MapElitesConfig(warm_start="seeded")
    pop = seeded_population(seeds, np.random.default_rng(0), config, _CountingGenotype())
    assert len(pop) == 100
    assert pop[0] == "s0"  # round(100 * 0.01) = 1 seed as it is, the first
    mutants = pop[1:50]
    assert all(m.startswith("any(s") for m in mutants)  # every operator, not only the first
    parents = [m[4:-1] for m in mutants]
    assert len(set(parents)) < len(parents)  # drawn with replacement
    assert pop[50:] == [f"fresh{i}" for i in range(50)]


def test_seeded_population_repeats_the_seeds_when_there_are_fewer_than_the_seeded_share():
    config = MapElitesConfig(n_pop=10, warm_start="seeded", seeded_rate=0.5, mutated_rate=0.2)
    pop = seeded_population(["a", "b"], np.random.default_rng(0), config, _CountingGenotype())
    assert pop[:5] == ["a", "b", "a", "b", "a"]
    assert len(pop) == 10 and pop[7:] == ["fresh0", "fresh1", "fresh2"]


def test_a_genotype_without_mutate_any_all_uses_its_mutation_in_the_seeded_warm_start():
    class _OneOperator:
        random = _CountingGenotype.random
        mutate_all = _CountingGenotype.mutate_all

    config = MapElitesConfig(n_pop=4, warm_start="seeded", seeded_rate=0.0, mutated_rate=0.5)
    pop = seeded_population(["a"], np.random.default_rng(0), config, _OneOperator())
    assert pop == ["first(a)", "first(a)", "fresh0", "fresh1"]


def test_the_seeded_warm_start_takes_the_best_previous_elites_best_first_as_seeds():
    archive = BagArchive(1)
    trees = [_leaf(float(v)) for v in range(40)]
    fitness = np.linspace(1.0, 0.0, 40)  # the last tree is the best
    desc = np.stack([np.linspace(-0.45, 0.45, 40), np.zeros(40)], axis=1)
    _insert(archive, trees, fitness, desc)
    snap = archive.snapshot()
    config = MapElitesConfig(warm_start="seeded")
    pop = warm_start_population(snap, np.random.default_rng(3), config, _CountingGenotype())
    assert pop[0] == snap.best().solution


def test_seeded_and_mutated_rates_that_sum_above_one_are_refused():
    with pytest.raises(ValueError, match="sum <= 1"):
        MapElitesConfig(seeded_rate=0.6, mutated_rate=0.5)
