from pathlib import Path

import pytest
from experiments_helpers import make_campaign

from currigen.experiments import BatchSpec, CampaignError, load_campaign, parse_campaign, plan_jobs

CAMPAIGNS = Path(__file__).parents[2] / "campaigns"


def _minimal(**campaign):
    return {
        "campaign": {"name": "x", "seed": 1, **campaign},
        "methods": [{"name": "expert", "teacher": "expert"}],
    }


@pytest.mark.parametrize(
    "name",
    ["paper.toml", "smoke.toml", "teachers.toml", "teachers-2k.toml", "teachers-validation.toml"],
)
def test_shipped_campaign_files_validate_against_run_config(name):
    campaign = load_campaign(CAMPAIGNS / name)  # check_runs: every method through RunConfig
    assert campaign.methods


def test_paper_campaign_has_the_paper_design_and_equal_episode_batch():
    c = load_campaign(CAMPAIGNS / "paper.toml")
    assert (c.campaign.repetitions, c.campaign.stages, c.campaign.evaluations) == (10, 8, 10000)
    assert {"n", "np", "npb", "static", "hybrid", "random", "expert", "procedural"} == {
        m.name for m in c.methods
    }
    assert c.batch_budget() == 45_000


def test_the_teacher_campaigns_compare_the_same_teachers_at_two_budgets():
    full, short = (load_campaign(CAMPAIGNS / f) for f in ("teachers.toml", "teachers-2k.toml"))
    # teachers.toml is issue 27's rerun: 30 repetitions on three test sets, issue 7's seed.
    assert (full.campaign.repetitions, full.campaign.stages, full.campaign.evaluations) == (
        30, 8, 10_000)  # fmt: skip
    assert full.campaign.test_arenas == ["builtin:test", "builtin:test-wide", "builtin:jgea-test"]
    assert full.campaign.seed == 7007
    assert (short.campaign.stages, short.campaign.evaluations) == (8, 2_000)
    teachers = {m.name: m.teacher for m in full.methods}
    assert teachers.keys() == {"expert", "random", "procedural-v1", "procedural"}
    assert teachers.items() <= {m.name: m.teacher for m in short.methods}.items()
    assert teachers["procedural-v1"] == "procedural:v1" and teachers["procedural"] == "procedural"
    # The methods the rerun leaves out keep a file of their own, paired with issue 7's runs.
    rest = load_campaign(CAMPAIGNS / "teachers-validation.toml")
    assert rest.campaign.seed == 7007 and rest.campaign.test_arenas == "builtin:test"
    feedback = {m.name: m.feedback for m in rest.methods}
    assert (feedback["hybrid"], feedback["hybrid-v"]) == ("npb", "npbv")
    assert rest.method("procedural-noval").teacher == "procedural:validation_size=0"


def test_unknown_key_error_names_the_file_and_the_field(tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text(
        '[campaign]\nname = "x"\nseed = 1\nrepetitons = 3\n'
        '[[methods]]\nname = "e"\nteacher = "expert"\n'
    )
    with pytest.raises(CampaignError) as info:
        load_campaign(path)
    assert str(path) in str(info.value) and "campaign.repetitons" in str(info.value)


def test_invalid_run_config_override_is_reported_with_the_method_name(tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text(
        '[campaign]\nname = "x"\nseed = 1\n'
        '[[methods]]\nname = "e"\nteacher = "expert"\n'
        "[methods.overrides]\nrepair_tries = 99\n"
    )
    with pytest.raises(CampaignError, match=r"(?s)method .e.*repair_tries"):
        load_campaign(path)


def test_missing_file_and_broken_toml_give_campaign_errors(tmp_path):
    with pytest.raises(CampaignError, match="not found"):
        load_campaign(tmp_path / "nope.toml")
    (tmp_path / "broken.toml").write_text("[campaign\n")
    with pytest.raises(CampaignError, match="not valid TOML"):
        load_campaign(tmp_path / "broken.toml")


def test_base_seed_gives_distinct_reproducible_seeds_per_repetition():
    a = parse_campaign(_minimal(repetitions=5)).campaign.rep_seeds()
    b = parse_campaign(_minimal(repetitions=5)).campaign.rep_seeds()
    assert a == b and len(set(a)) == 5


def test_explicit_seeds_must_match_the_repetitions():
    data = _minimal(repetitions=3, seeds=[1, 2])
    del data["campaign"]["seed"]
    with pytest.raises(CampaignError, match="seeds has 2 entries"):
        parse_campaign(data)
    data["campaign"]["seeds"] = [4, 5, 6]
    assert parse_campaign(data).campaign.rep_seeds() == [4, 5, 6]


@pytest.mark.parametrize(
    ("mode", "expected"), [("equal-episodes", 45_000), ("paper", 40_000), (12_345, 12_345)]
)
def test_batch_budget_modes(mode, expected):
    assert BatchSpec(evaluations=mode).budget(stages=8, evaluations=10_000) == expected


def test_duplicate_method_names_are_rejected():
    data = _minimal()
    data["methods"] *= 2
    with pytest.raises(CampaignError, match="repeated: expert"):
        parse_campaign(data)


def test_llm_methods_without_a_key_are_skipped_with_the_variable_named(tmp_path):
    data = _minimal()
    data["methods"].append(
        {"name": "npb", "teacher": "llm", "feedback": "npb", "model": "claude-sonnet-4-5"}
    )
    campaign = parse_campaign(data)
    progressive, _, skipped = plan_jobs(campaign, tmp_path, environ={})
    assert {j.method for j in progressive} == {"expert"}
    assert "ANTHROPIC_API_KEY" in skipped["npb"]
    progressive, _, skipped = plan_jobs(campaign, tmp_path, environ={"ANTHROPIC_API_KEY": "k"})
    assert {j.method for j in progressive} == {"expert", "npb"} and not skipped


def test_local_openai_compatible_endpoint_needs_no_key():
    data = _minimal()
    data["methods"].append(
        {
            "name": "local",
            "teacher": "llm",
            "provider": "openai",
            "model": "llama3.2-vision",
            "base_url": "http://localhost:11434/v1",
        }
    )
    assert parse_campaign(data).method("local").missing_key({}) is None


def test_run_config_carries_design_seed_and_provider_settings():
    data = _minimal(stages=4, evaluations=50, test_arenas="builtin:test")
    data["methods"].append(
        {
            "name": "np",
            "teacher": "llm",
            "feedback": "np",
            "model": "m",
            "provider_options": {"max_tokens": 9000},
        }
    )
    c = parse_campaign(data)
    config = c.run_config(c.method("np"), seed=11)
    assert config == {
        "teacher": "llm",
        "feedback": "np",
        "stages": 4,
        "evaluations": 50,
        "seed": 11,
        "test_cases": "builtin:test",
        "administration": "progressive",
        "teacher_options": {
            "provider": {"provider": "anthropic", "model": "m", "max_tokens": 9000}
        },
        "pictures": "sent",
    }


def test_campaign_runs_draw_only_what_is_sent_unless_the_campaign_asks_for_every_picture():
    data = _minimal()
    c = parse_campaign(data)
    assert c.run_config(c.methods[0], seed=1)["pictures"] == "sent"
    data = _minimal()
    data["defaults"] = {"pictures": "all"}
    c = parse_campaign(data)
    assert c.run_config(c.methods[0], seed=1)["pictures"] == "all"


def test_jobs_are_repetition_major_and_batch_jobs_point_at_their_progressive_run(tmp_path):
    progressive, batch, _ = plan_jobs(make_campaign(reps=2), tmp_path)
    assert [j.key for j in progressive] == [
        "expert/rep_01",
        "random/rep_01",
        "expert/rep_02",
        "random/rep_02",
    ]
    assert batch[0].source_dir == progressive[0].out_dir
    assert batch[0].out_dir.endswith("rep_01_batch") and batch[0].batch_budget == 200


def test_selecting_an_unknown_method_is_an_error(tmp_path):
    with pytest.raises(ValueError, match="unknown methods"):
        plan_jobs(make_campaign(), tmp_path, methods=["nope"])


def test_a_campaign_with_problems_of_every_kind_lists_them_all_in_one_pass(tmp_path):
    # Bounds, the seed source, a teacher, a file, an arena set and a model: pydantic stops at
    # the first kind, the run checks come after; all six must come back at once.
    path = tmp_path / "six.toml"
    path.write_text(
        '[campaign]\nname = "x"\nrepetitions = 0\nseeds = [1, 1]\ntest_arenas = "nope.txt"\n'
        '[[methods]]\nname = "a"\nteacher = "nosuch"\n'
        '[[methods]]\nname = "b"\nteacher = "file:missing.txt"\n'
        '[[methods]]\nname = "c"\nteacher = "llm"\nmodel = ""\n'
    )
    with pytest.raises(CampaignError) as info:
        load_campaign(path)
    text = str(info.value)
    assert "(6 problems)" in text, text
    for named in ("campaign.repetitions", "1 repeated", "nosuch", "missing.txt", "nope.txt"):
        assert named in text, (named, text)
    assert "methods[2]).model" in text


@pytest.mark.parametrize(
    ("table", "field"),
    [
        ("seed = 9223372036854775808", "campaign.seed"),
        ("seed = 1\nevaluations = 10000001", "campaign.evaluations"),
    ],
)
def test_campaign_seeds_and_budgets_have_the_bounds_of_a_run(tmp_path, table, field):
    from currigen.curriculum import MAX_EVALUATIONS, MAX_SEED, RunConfig

    path = tmp_path / "c.toml"
    method = '[[methods]]\nname = "e"\nteacher = "expert"\n'
    path.write_text(f'[campaign]\nname = "x"\n{table}\n{method}')
    with pytest.raises(CampaignError, match=field):
        load_campaign(path)
    with pytest.raises(ValueError):
        RunConfig(seed=MAX_SEED + 1)
    with pytest.raises(ValueError):
        RunConfig(evaluations=MAX_EVALUATIONS + 1)


@pytest.mark.parametrize("provider", ['""', '"/etc/passwd"', '"anthropic"'])
def test_provider_settings_on_an_offline_method_are_refused(tmp_path, provider):
    path = tmp_path / "c.toml"
    path.write_text(
        f'[campaign]\nname = "x"\nseed = 1\n[[methods]]\nname = "e"\nteacher = "expert"\n'
        f"provider = {provider}\n"
    )
    with pytest.raises(CampaignError, match=r"methods\[0\]\)\.provider: the 'expert' teacher"):
        load_campaign(path)


def test_a_bad_override_is_named_as_an_override(tmp_path):
    path = tmp_path / "c.toml"
    path.write_text(
        '[campaign]\nname = "x"\nseed = 1\n[[methods]]\nname = "e"\nteacher = "expert"\n'
        "overrides = {a = 1}\n"
    )
    with pytest.raises(CampaignError, match=r"methods\[0\]\)\.overrides\.a: Extra inputs"):
        load_campaign(path)
