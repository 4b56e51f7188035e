"""campaign --plan: the repetitions a comparison needs, and their time from the pilot's runs."""

import json

import pytest
from experiments_helpers import make_campaign

from currigen.experiments._plan import plan_campaign, run_seconds
from currigen.experiments._tidy import read_results


def test_the_time_is_the_repetitions_times_both_methods_runs_scaled_by_the_design(
    analysed_campaign,
):
    # The pilot ran 3 stages x 100 evaluations; plan twice the evaluations per stage.
    campaign = make_campaign(methods=("expert", "random"), reps=5, evaluations=200)
    plans = plan_campaign(campaign, analysed_campaign, workers=2)
    seconds = run_seconds(analysed_campaign, read_results(analysed_campaign / "results.csv"))
    state = json.loads((analysed_campaign / "campaign_state.json").read_text())
    assert all(r.get("wall_time_s") for r in state["runs"].values())
    plan = next(p for p in plans if p.metric == "f_test")
    assert (plan.a, plan.b) == ("expert", "random") and plan.needed is not None
    per_rep = sum(seconds[(m, v)] for m in ("expert", "random") for v in ("progressive", "batch"))
    assert plan.seconds == pytest.approx(plan.needed * per_rep * 2.0 / 2)
    assert {p.metric for p in plans} == {"f_test", "archive_best_test", "f_val_test"}


def test_methods_the_pilot_did_not_run_are_left_out(analysed_campaign):
    campaign = make_campaign(methods=("expert", "llm-static"), reps=5)
    assert plan_campaign(campaign, analysed_campaign) == []


def _plan(pilot_runs: int):
    from currigen.experiments._plan import PairPlan

    return PairPlan("f_test", "a", "b", pilot_runs, 0.05, 12, 60.0)


def test_a_plan_from_fewer_than_five_pilot_runs_warns_that_it_cannot_be_trusted():
    from currigen.experiments._plan import format_plan

    thin = format_plan([_plan(3), _plan(8)], workers=2, repetitions=10)
    assert "Warning: 1 comparison(s) rest on fewer than 5 pilot runs" in thin
    assert "as few as 3" in thin and "plan again" in thin
    assert "Warning" not in format_plan([_plan(5)], workers=2, repetitions=10)
