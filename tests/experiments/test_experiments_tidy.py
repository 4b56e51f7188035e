import json

import pandas as pd

from currigen.experiments import METRICS, final_rows, tidy_results

BASE = ["method", "variant", "rep", "seed", "stage", "n_cases", *METRICS]
TAIL = [
    "evaluations",
    "wall_time_s",
    "input_tokens",
    "output_tokens",
    "cost_usd",
    "batch_budget",
    "status",
]


def test_results_have_one_row_per_method_variant_rep_and_stage(analysed_campaign):
    results = pd.read_csv(analysed_campaign / "results.csv")
    # 3 methods x 4 reps x (3 progressive stages + 1 batch stage)
    assert len(results) == 3 * 4 * 4
    assert results.groupby(["method", "variant", "rep", "stage"]).size().max() == 1
    assert list(results.columns[: len(BASE)]) == BASE and list(results.columns[-7:]) == TAIL
    tests = [c for c in results.columns if c.startswith("test_")]
    names = {c.removeprefix("test_").rsplit("_", 1)[0] for c in tests if c.endswith("_quality")}
    assert names and all(f"test_{n}_solved" in tests for n in names)
    assert all(f"test_{n}_final_distance" in tests for n in names)  # the domain's extras


def test_parquet_and_csv_hold_the_same_table(analysed_campaign):
    csv = pd.read_csv(analysed_campaign / "results.csv")
    parquet = pd.read_parquet(analysed_campaign / "results.parquet")
    assert list(csv.columns) == list(parquet.columns) and len(csv) == len(parquet)
    pd.testing.assert_series_equal(csv.f_test, parquet.f_test)


def test_batch_budget_is_filled_on_batch_rows_only(analysed_campaign):
    results = tidy_results(analysed_campaign)
    assert results.loc[results.variant == "batch", "batch_budget"].eq(200).all()
    assert results.loc[results.variant == "progressive", "batch_budget"].isna().all()
    assert results.loc[results.variant == "batch", "n_cases"].eq(3).all()


def test_rows_follow_campaign_method_order_with_progressive_first(analysed_campaign):
    results = tidy_results(analysed_campaign)
    assert list(dict.fromkeys(results.method)) == ["expert", "procedural", "random"]
    assert results.variant.iloc[0] == "progressive"


def test_seed_comes_from_the_run_config_and_is_shared_across_methods(analysed_campaign):
    results = tidy_results(analysed_campaign)
    seeds = results[results.stage == 1].groupby("rep")["seed"].nunique()
    assert seeds.eq(1).all()
    config = json.loads((analysed_campaign / "campaign.json").read_text())
    assert sorted(results.seed.unique()) == sorted(config["rep_seeds"])


def test_final_rows_keep_the_last_stage_of_complete_runs(analysed_campaign):
    final = final_rows(tidy_results(analysed_campaign))
    assert len(final) == 12 and final.stage.eq(3).all()


def test_an_empty_campaign_directory_gives_an_empty_table_with_the_columns(tmp_path):
    results = tidy_results(tmp_path)
    assert results.empty and "f_test" in results.columns
