"""The paper's claims section: checked where the methods can test them, listed where not."""

import pandas as pd
import pytest
from experiments_helpers import run_synthetic

from currigen.experiments import parse_campaign
from currigen.report import write_report


@pytest.fixture(scope="module")
def offline_paper(tmp_path_factory):
    """The paper's design with its LLM methods skipped (no key) and three offline ones."""
    mp = pytest.MonkeyPatch()
    mp.delenv("ANTHROPIC_API_KEY", raising=False)
    out = tmp_path_factory.mktemp("claims")
    llm = [
        {"name": n, "teacher": "llm", "feedback": n, "provider": "anthropic"}
        for n in ("n", "np", "npb")
    ]
    data = {
        "campaign": {
            "name": "paper",
            "repetitions": 6,
            "seed": 3,
            "stages": 3,
            "evaluations": 100,
            "claims": "paper",
        },
        "batch": {"evaluations": "equal-episodes"},
        "methods": [
            *llm,
            {"name": "static", "teacher": "llm-static", "provider": "anthropic"},
            *({"name": m, "teacher": m} for m in ("random", "expert", "procedural")),
        ],
    }
    try:
        run_synthetic(parse_campaign(data, source="paper.toml"), out)
    finally:
        mp.undo()
    return out


def _claims(root) -> pd.DataFrame:
    return pd.read_csv(root / "stats" / "claims.csv", keep_default_na=False).set_index("claim")


def test_every_claim_gets_a_row_and_the_llm_ones_say_they_need_a_key(offline_paper):
    claims = _claims(offline_paper)
    assert len(claims) == 6
    for claim in (
        "every LLM curriculum beats Random on test",
        "N+P and N+P+B are equivalent to Expert",
        "progressive administration beats batch for N+P and N+P+B",
        "the N+P+B median f(s*; C_test) is about 0.22 and its archive-best about 0.13",
    ):
        assert claims.loc[claim, "verdict"] == "untested"
        assert "ANTHROPIC_API_KEY" in claims.loc[claim, "needs"]


def test_the_offline_methods_test_the_claims_about_stages(offline_paper):
    claims = _claims(offline_paper)
    # The made-up runs improve over the stages, Random too, so Random's claim fails here.
    random = claims.loc["Random does not improve on test across stages"]
    assert random["verdict"] == "fails" and random["measurement"].startswith("Random: final")
    falls = claims.loc["test f falls across stages for every method but Random"]
    assert falls["verdict"] == "holds (partly untested)"
    assert "Expert:" in falls["measurement"] and "N+P+B" in falls["needs"]


def test_the_report_renders_the_claims_section_first(offline_paper):
    html = write_report(offline_paper).read_text()
    assert "The paper&#x27;s claims" in html or "The paper's claims" in html
    assert html.index('id="claims"') < html.index('id="design"')
    assert html.count('class="verdict untested"') == 4


def test_a_campaign_without_claims_has_no_such_section(analysed_campaign):
    assert not (analysed_campaign / "stats" / "claims.csv").exists()
    assert 'id="claims"' not in write_report(analysed_campaign).read_text()


@pytest.fixture(scope="module")
def two_profiles(tmp_path_factory):
    """Random, expert and a teacher told to play N+P+B (as a replayed curriculum would; the
    synthetic backend reads no case files), under two profiles."""
    out = tmp_path_factory.mktemp("claims-profiles")
    methods = []
    for profile in ("paper", "jgea"):
        methods += [
            {"name": f"random-{profile}", "teacher": "random", "profile": profile},
            {"name": f"expert-{profile}", "teacher": "expert", "profile": profile},
            {
                "name": f"replay-{profile}",
                "teacher": "procedural",
                "role": "N+P+B",
                "profile": profile,
            },
        ]
    data = {
        "campaign": {
            "name": "profiles",
            "repetitions": 5,
            "seed": 4,
            "stages": 3,
            "evaluations": 100,
            "claims": "paper",
        },
        "methods": methods,
    }
    run_synthetic(parse_campaign(data, source="profiles.toml"), out)
    return out


def test_claims_are_checked_once_per_profile_on_its_own_methods(two_profiles):
    table = pd.read_csv(two_profiles / "stats" / "claims.csv", keep_default_na=False)
    assert list(table.columns)[0] == "profile"
    assert table.groupby("profile").size().to_dict() == {"jgea": 6, "paper": 6}
    for profile, rows in table.groupby("profile"):
        other = "paper" if profile == "jgea" else "jgea"
        assert not rows["measurement"].str.contains(f"-{other}").any()
        stages = rows.set_index("claim").loc["Random does not improve on test across stages"]
        assert stages["verdict"] != "untested"


def test_a_methods_role_puts_a_replayed_curriculum_in_the_paper_s_n_p_b_claims(two_profiles):
    table = pd.read_csv(two_profiles / "stats" / "claims.csv", keep_default_na=False)
    rows = table.set_index(["profile", "claim"])
    value = rows.loc[
        ("paper", "the N+P+B median f(s*; C_test) is about 0.22 and its archive-best about 0.13")
    ]
    assert value["verdict"] != "untested" and "f_test: median" in value["measurement"]
    versus = rows.loc[("jgea", "N+P and N+P+B are equivalent to Expert")]
    assert "N+P+B vs Expert" in versus["measurement"] and "N+P:" in versus["needs"]
    html = write_report(two_profiles).read_text()
    assert "<th>profile</th><th>claim</th>" in html and "checked once per profile" in html


def test_a_role_the_paper_does_not_have_is_refused():
    from currigen.experiments import CampaignError

    data = {
        "campaign": {"name": "x", "repetitions": 2, "seed": 1, "stages": 2, "evaluations": 100},
        "methods": [{"name": "a", "teacher": "expert", "role": "Oracle"}],
    }
    with pytest.raises(CampaignError, match="role"):
        parse_campaign(data, source="x.toml")
