"""A campaign's semantics profiles: set campaign-wide or per method, and never pooled."""

from __future__ import annotations

import numpy as np
import pandas as pd

from currigen.experiments import parse_campaign
from currigen.experiments._analysis import campaign_statistics
from currigen.report._campaign_headline import comparison_table


def _campaign(profile=None, methods=()):
    data = {
        "campaign": {"name": "p", "repetitions": 2, "seed": 1, "stages": 2, "evaluations": 50},
        "methods": [{"name": "expert", "teacher": "expert"}, *methods],
    }
    if profile is not None:
        data["campaign"]["profile"] = profile
    return parse_campaign(data, source="test.toml")


def test_a_campaign_wide_profile_reaches_every_run_as_an_optimizer_option():
    campaign = _campaign("jgea", [{"name": "random", "teacher": "random"}])
    for method in campaign.methods:
        assert campaign.run_config(method, 5)["optimizer"] == {"profile": "jgea"}


def test_a_methods_own_profile_wins_over_the_campaigns():
    campaign = _campaign(
        "jgea", [{"name": "paper_expert", "teacher": "expert", "profile": "paper"}]
    )
    assert campaign.run_config(campaign.method("paper_expert"), 5)["optimizer"]["profile"] == (
        "paper"
    )
    assert campaign.profiles() == {"jgea": ["expert"], "paper": ["paper_expert"]}


def test_without_a_profile_the_runs_name_none_and_keep_their_other_optimizer_options():
    campaign = _campaign(
        None, [{"name": "small", "teacher": "expert", "overrides": {"optimizer": {"n_pop": 20}}}]
    )
    assert "optimizer" not in campaign.run_config(campaign.method("expert"), 5)
    assert campaign.run_config(campaign.method("small"), 5)["optimizer"] == {"n_pop": 20}
    assert campaign.profiles() == {"": ["expert", "small"]}


def _results(values: dict[str, tuple[str, list[float]]]) -> pd.DataFrame:
    rows = []
    for method, (profile, finals) in values.items():
        for rep, v in enumerate(finals, start=1):
            rows.append(
                {
                    "method": method,
                    "variant": "progressive",
                    "rep": rep,
                    "seed": rep,
                    "stage": 1,
                    "f_train": v,
                    "f_test": v,
                    "archive_best_test": v,
                    "status": "complete",
                    "profile": profile,
                }
            )
    return pd.DataFrame(rows)


def test_methods_of_two_profiles_are_never_compared_with_each_other():
    rng = np.random.default_rng(0)
    results = _results(
        {
            "expert_paper": ("paper", list(rng.uniform(0.2, 0.3, 8))),
            "random_paper": ("paper", list(rng.uniform(0.4, 0.5, 8))),
            "expert_jgea": ("jgea", list(rng.uniform(0.6, 0.7, 8))),
            "random_jgea": ("jgea", list(rng.uniform(0.6, 0.7, 8))),
        }
    )
    stats = campaign_statistics(results)
    pairs = stats.pairwise["f_test"]
    assert stats.mixes_profiles
    assert sorted(map(tuple, pairs[["method_a", "method_b"]].to_numpy())) == [
        ("expert_jgea", "random_jgea"),
        ("expert_paper", "random_paper"),
    ]
    # Each profile is its own family: one comparison, so Holm leaves its p as it is.
    assert (pairs["p_holm"] == pairs["p"]).all()


def test_one_profile_gives_the_same_pairs_as_before_profiles_existed():
    values = {"a": ("", [0.1, 0.2, 0.3]), "b": ("", [0.4, 0.5, 0.6]), "c": ("", [0.2, 0.3, 0.9])}
    with_profile = campaign_statistics(_results(values)).pairwise["f_test"]
    without = campaign_statistics(_results(values).drop(columns="profile")).pairwise["f_test"]
    pd.testing.assert_frame_equal(with_profile, without)
    assert len(with_profile) == 3


def test_the_report_says_a_campaign_mixes_profiles_and_picks_the_best_within_each(tmp_path):
    results = _results(
        {"expert_paper": ("paper", [0.2, 0.21]), "expert_jgea": ("jgea", [0.6, 0.61])}
    )
    results.to_csv(tmp_path / "results.csv", index=False)
    (tmp_path / "stats").mkdir()
    summary = campaign_statistics(results).summary
    summary.to_csv(tmp_path / "stats" / "summary.csv", index=False)
    html = comparison_table(tmp_path, {})
    assert "mixes semantics profiles" in html and "<th>profile</th>" in html
    assert html.count('<span class="mark">best</span>') == 2 * 3  # per profile, per metric
