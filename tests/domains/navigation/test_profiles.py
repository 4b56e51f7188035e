"""The navigation plug-in's profiles: paper as today, jgea as the authors' search and simulator."""

from __future__ import annotations

import numpy as np
import pytest
from sim.jgea_oracle_data import golden_runs, oracle_arenas, parsed_trees, stable_runs

from currigen.domains.navigation import NavigationOptions, NavigationProblem, train_stage
from currigen.domains.navigation._jgea_batch import JgeaEvaluator
from currigen.domains.navigation.sim import Evaluator
from currigen.domains.navigation.sim._jgea import simulate_jgea
from currigen.gp import JgeaTreeGenotype, TreeGenotype


def test_the_default_profile_is_paper_with_the_papers_rules():
    options = NavigationOptions.from_mapping({})
    assert options.profile == "paper" and not options.is_jgea
    me = options.map_elites
    assert me.replace_on_tie and me.warm_start == "elites" and me.binning == "pyribs"
    assert options.descriptor_range == (-0.5, 0.5)
    problem = NavigationProblem(options)
    assert isinstance(problem.genotype, TreeGenotype) and isinstance(problem.evaluator, Evaluator)


@pytest.mark.parametrize(("name", "operators"), [("jgea", "jan11"), ("jgea-jan29", "jan29")])
def test_a_jgea_profile_sets_jgeas_search_and_the_authors_simulator(name, operators):
    options = NavigationOptions.from_mapping({"profile": name})
    me = options.map_elites
    assert not me.replace_on_tie and me.warm_start == "seeded" and me.binning == "jgea"
    assert (me.seeded_rate, me.mutated_rate) == (0.01, 0.49)
    assert options.descriptor_range == (-0.25, 0.25)
    problem = NavigationProblem(options)
    assert isinstance(problem.genotype, JgeaTreeGenotype)
    assert isinstance(problem.evaluator, JgeaEvaluator)
    assert problem.evaluator.operators == operators and problem.evaluator.cell_size == 0.1


def test_an_option_the_run_sets_wins_over_its_profiles_setting():
    options = NavigationOptions.from_mapping(
        {"profile": "jgea", "replace_on_tie": True, "descriptor_range": [-1, 1], "cell_size": 0.05}
    )
    assert options.map_elites.replace_on_tie and options.descriptor_range == (-1.0, 1.0)
    assert options.cell_size == 0.05 and options.map_elites.warm_start == "seeded"


@pytest.mark.parametrize(
    ("options", "message"),
    [
        ({"profile": "java"}, "unknown profile 'java'; choose one of paper, jgea, jgea-jan29"),
        ({"cell_size": 0.1}, "cell_size applies to the jgea profiles"),
        ({"profile": "jgea", "cell_size": -1}, "cell_size must be a positive number"),
        ({"profile": "jgea", "mutation": {"subtree_probability": 0.5}}, "subtree mutation only"),
    ],
)
def test_options_that_mean_nothing_under_a_profile_are_refused_with_the_fix(options, message):
    with pytest.raises(ValueError, match=message):
        NavigationOptions.from_mapping(options)


def test_the_jgea_evaluator_gives_the_authors_fitness_and_descriptors():
    arenas = list(oracle_arenas().values())
    trees = parsed_trees()
    golden = {(r["tree"], r["arena"]): r for r in golden_runs("jan11")}
    evaluator = JgeaEvaluator()
    ids = ["r00", "r03", "r04"]
    batch = evaluator.evaluate([trees[i] for i in ids], arenas)
    names = list(oracle_arenas())
    stable = [
        (p, c)
        for p, t in enumerate(ids)
        for c, n in enumerate(names)
        if stable_runs("jan11")[f"{t}@{n}"]
    ]
    assert len(stable) > 30  # chaotic runs are the oracle tests' business
    for p, c in stable:
        run = golden[(ids[p], names[c])]
        got = (batch.fitness, batch.final_distance, batch.mean_distance)
        want = (run["fitness"], run["final_d"], run["mean_d"])
        assert [g[p, c] for g in got] == pytest.approx(want, abs=1e-9)  # the oracle's bar
        assert tuple(batch.descriptors[p, c]) == pytest.approx((run["dx"], run["dy"]), abs=1e-9)
        assert batch.collisions[p, c] == run["n_collision_steps"]
    again = evaluator.evaluate([trees[i] for i in ids], arenas)
    assert np.array_equal(again.fitness, batch.fitness)
    assert evaluator.stats.episodes_simulated == len(ids) * len(arenas)  # the rest from cache


def test_trajectories_come_back_in_the_arenas_frame_with_y_upward():
    arena = oracle_arenas()["emptySW2NE"]  # start (0.2, 0.85) in JGEA's frame, y downward
    batch = JgeaEvaluator().evaluate([parsed_trees()["r00"]], [arena], trajectories=True)
    assert batch.trajectories.shape == (1, 1, 600, 3)
    assert tuple(batch.trajectories[0, 0, 0, :2]) == pytest.approx((0.2, 0.15))
    assert tuple(batch.final_position[0, 0]) == tuple(batch.trajectories[0, 0, -1, :2])


def test_a_jgea_stage_is_jgeas_map_elites_on_the_authors_simulator():
    arenas = [oracle_arenas()[n] for n in ("emptySW2NE", "midBarrierSW2NE")]
    options = NavigationOptions.from_mapping({"profile": "jgea", "n_pop": 20, "n_batch": 20})
    result = train_stage(arenas, evaluations=60, seed=1, options=options)
    assert result.evaluations == 60
    assert result.archive.descriptor_ranges == ((-0.25, 0.25), (-0.25, 0.25))
    # s*'s descriptors are the bag means of the kernel's normalized final offsets.
    run = simulate_jgea([result.best], arenas)
    assert result.descriptors.tolist() == [run.dx[0].mean(), run.dy[0].mean()]
    assert result.best_fitness == run.fitness[0].mean()
    warm = train_stage(arenas, evaluations=40, seed=2, options=options, warm_start=result.archive)
    assert warm.evaluations == 40


def test_under_jgea_the_teacher_is_told_the_grid_cell_side_the_simulator_reads():
    from currigen.domains import make_plugin

    paper = make_plugin("navigation", None, {}).domain.describe()
    jgea = make_plugin("navigation", None, {"profile": "jgea", "cell_size": 0.08}).domain.describe()
    assert "1 m x 1 m" in paper.task and "1/15 m wide" in paper.case_format
    assert "1.2 m x 1.2 m" in jgea.task and "Each cell is 0.08 m wide." in jgea.case_format
