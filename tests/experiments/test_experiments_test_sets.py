"""Several test sets: each scored, compared and reported on its own, then pooled."""

import pandas as pd
import pytest
from experiments_helpers import run_synthetic

from currigen.curriculum import RunConfig, run_curriculum, set_label
from currigen.domains import make_plugin
from currigen.experiments import parse_campaign
from currigen.experiments._comparisons import flips
from currigen.report import write_report

SETS = ["builtin:test", "builtin:test-wide"]


@pytest.fixture(scope="module")
def two_sets(tmp_path_factory):
    """Three methods x 8 reps on two test sets; on 'test-wide' the expert is made worse."""
    out = tmp_path_factory.mktemp("sets")
    data = {
        "campaign": {
            "name": "sets",
            "repetitions": 8,
            "seed": 7,
            "stages": 3,
            "evaluations": 100,
            "test_arenas": SETS,
        },
        "methods": [{"name": m, "teacher": m} for m in ("expert", "procedural", "random")],
    }
    run_synthetic(parse_campaign(data, source="sets.toml"), out)
    return out


def test_a_set_is_known_by_its_builtin_name_or_file_stem():
    assert set_label("builtin:test-wide") == "test-wide"
    assert set_label("arenas/held_out.txt") == "held_out"
    assert set_label("run:runs/demo/") == "run-demo"


def test_a_list_of_one_set_is_recorded_as_that_set_and_repeated_labels_are_refused():
    assert RunConfig(test_cases=["builtin:test"]).test_cases == "builtin:test"
    assert RunConfig(test_cases=SETS).test_cases == SETS
    with pytest.raises(ValueError, match="label test"):
        RunConfig(test_cases=["builtin:test", "elsewhere/test.txt"])
    with pytest.raises(ValueError, match="empty list"):
        RunConfig(test_cases=[])


def test_results_carry_each_sets_metrics_beside_the_pooled_ones(two_sets):
    results = pd.read_csv(two_sets / "results.csv")
    for label in ("test", "test-wide"):
        for metric in ("f_test", "archive_best_test", "f_val_test"):
            assert results[f"{metric}@{label}"].notna().all()
    # Equal sets of six cases: the pooled value is the mean of the two.
    pooled = (results["f_test@test"] + results["f_test@test-wide"]) / 2
    assert results["f_test"].to_numpy() == pytest.approx(pooled.to_numpy())


def test_every_pair_gets_a_verdict_on_each_set_and_pooled(two_sets):
    comparisons = pd.read_csv(two_sets / "comparisons.csv", keep_default_na=False)
    f_test = comparisons[(comparisons["measure"] == "f_test")]
    assert sorted(set(f_test["test_set"])) == ["pooled", "test", "test-wide"]
    assert len(f_test) == 3 * 3  # 3 pairs x (2 sets + pooled)
    assert set(comparisons.loc[comparisons["measure"] == "f_train", "test_set"]) == {""}


def test_a_pair_whose_verdict_flips_between_sets_is_flagged(two_sets):
    table = pd.read_csv(two_sets / "stats" / "verdicts_by_set.csv")
    row = table[
        (table["measure"] == "f_test") & (table["a"] == "expert") & (table["b"] == "random")
    ]
    assert row["test"].iloc[0].startswith("better") and row["test-wide"].iloc[0].startswith("worse")
    assert bool(row["flips"].iloc[0])
    steady = table[(table["measure"] == "f_test") & (table["a"] == "procedural")]
    assert not steady["flips"].any()


def test_only_decisive_verdicts_that_disagree_are_a_flip():
    assert flips(["better", "worse"])
    assert flips(["equivalent", "better"])
    assert not flips(["better", "inconclusive", "better"])
    assert not flips(["inconclusive", "inconclusive"])


def test_the_assessor_scores_each_set_and_pools_their_cases(tmp_path):
    sets = ["builtin:test", "builtin:classic"]
    config = RunConfig(
        teacher="expert", stages=1, evaluations=100, seed=2, pictures="sent", test_cases=sets
    )
    summary = run_curriculum(config, tmp_path / "run", plugin=make_plugin("navigation", sets))
    m = summary.stages[-1].metrics
    assert [s.name for s in m.test_sets] == ["test", "classic"]
    assert [t.name for t in m.test] == [c for s in m.test_sets for c in s.cases]
    assert all(c.startswith("classic/") for c in m.test_sets[1].cases)
    sizes = [len(s.cases) for s in m.test_sets]
    pooled = sum(n * s.f_test for n, s in zip(sizes, m.test_sets, strict=True)) / sum(sizes)
    assert m.f_test == pytest.approx(pooled)
    assert m.archive_best_test >= min(s.archive_best_test for s in m.test_sets)
    assert m.f_val_test == pytest.approx(
        sum(n * s.f_val_test for n, s in zip(sizes, m.test_sets, strict=True)) / sum(sizes)
    )
    html = write_report(tmp_path / "run").read_text()
    assert "<th>test set</th>" in html and "<td>classic</td>" in html
