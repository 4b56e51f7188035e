"""``--dry-run`` cost estimates: the published image rules, the table, and the estimate checked
against what the fake server then receives (the same token rule, counted from the wire)."""

from __future__ import annotations

import base64
import io
import json

import pytest
from click.testing import CliRunner

from currigen.cli.main import cli
from currigen.curriculum import RunConfig
from currigen.domains.navigation.arena import load_builtin
from currigen.estimate import Calibration, estimate_run
from currigen.estimate._tokens import anthropic_image_tokens, openai_image_tokens
from fake_llm import FakeLLMServer, Reply

KEY_ENV = "CURRIGEN_TEST_KEY"
FIXED = Calibration(seconds_per_episode=0.001, episodes=800, seconds=0.8)
EXPERT = load_builtin("expert")


def _reply(k: int) -> str:
    """A reply as a model writes one: the case, and two explanations of ordinary length."""
    understood = (
        f"After stage {k} the best policy reaches the earlier targets; the newest arena "
        "is still far from solved and the plot shows the distance falling slowly. "
    )
    reasoning = (
        "I keep the start and the target apart and add a wall between them that the "
        "robot has to go around, with one opening on the left side. " * 4
    )
    grid = EXPERT[k % len(EXPERT)].grid
    return json.dumps({"grid": grid, "understood": understood, "reasoning": reasoning}, indent=2)


@pytest.fixture(autouse=True)
def _fast(monkeypatch):
    monkeypatch.setenv(KEY_ENV, "sk-test")
    monkeypatch.setattr(
        "currigen.estimate._table.calibrate", lambda domain="navigation", options=None, **_: FIXED
    )


def test_image_token_rules_give_the_providers_published_examples():
    # Anthropic: w*h/750, after scaling to a long edge of 1568 px and about 1600 tokens.
    assert anthropic_image_tokens(1000, 1000) == 1334
    assert 1585 <= anthropic_image_tokens(1092, 1092) <= 1600  # the docs' ~1590
    assert anthropic_image_tokens(4000, 4000) == 1600  # scaled down, not billed in full
    assert anthropic_image_tokens(1568, 300) == 628
    # OpenAI, detail high: 85 + 170 per 512 px tile after fitting 2048 and a 768 px short side.
    assert openai_image_tokens(1024, 1024) == 765
    assert openai_image_tokens(2048, 4096) == 1105
    assert openai_image_tokens(300, 371) == 255


def test_dry_run_of_the_paper_campaign_prints_every_method_and_a_total_and_calls_nothing(tmp_path):
    result = CliRunner().invoke(cli, ["campaign", "campaigns/paper.toml", "--dry-run"])
    assert result.exit_code == 0, result.output
    for name in (
        "n",
        "np",
        "npb",
        "static",
        "hybrid",
        "random",
        "expert",
        "procedural",
        "batch (RQ2)",
        "total",
        "LLM req",
        "in tok",
        "out tok",
        "USD",
        "episodes",
        "wall",
        "claude-sonnet-4-5",
        "2025-10",
        "0.00",
    ):
        assert name in result.output
    assert "57.60M" in result.output  # 8 x 10 x 360,000 progressive + 80 x 360,000 batch
    assert not (tmp_path / "runs").exists()


def test_a_model_without_a_price_is_estimated_as_unknown_price_without_a_key(monkeypatch):
    monkeypatch.delenv("OPENAI_API_KEY", raising=False)
    args = [
        "run",
        "--teacher",
        "llm",
        "--provider",
        "openai",
        "--model",
        "my-local-model",
        "--feedback",
        "np",
        "--stages",
        "3",
        "--dry-run",
    ]
    result = CliRunner().invoke(cli, args)
    assert result.exit_code == 0, result.output
    assert "unknown price" in result.output and "openai/my-local-model" in result.output
    priced = CliRunner().invoke(cli, [*args, "--prices", "1,2"])
    assert priced.exit_code == 0 and "unknown price" not in priced.output
    bad = CliRunner().invoke(cli, [*args, "--prices", "cheap"])
    assert bad.exit_code == 2 and "IN,OUT" in bad.output


def _wire_run(fake, out, provider: str, *extra: str, stages: int, feedback: str):
    fake.script(*(Reply(_reply(k)) for k in range(stages)))
    url = fake.anthropic_base_url if provider == "anthropic" else fake.openai_base_url
    args = [
        "run",
        "--teacher",
        "llm",
        "--provider",
        provider,
        "--model",
        "fake-model",
        "--base-url",
        url,
        "--api-key-env",
        KEY_ENV,
        "--prompt",
        "paper",
        "--feedback",
        feedback,
        "--stages",
        str(stages),
        "--evals",
        "40",
        "--seed",
        "5",
        "--quiet",
        "--out",
        str(out),
        *extra,
    ]
    return CliRunner().invoke(cli, args)


def _config(fake, provider: str, stages: int, feedback: str, **options) -> RunConfig:
    url = fake.anthropic_base_url if provider == "anthropic" else fake.openai_base_url
    settings = {
        "provider": provider,
        "model": "fake-model",
        "base_url": url,
        "api_key_env": KEY_ENV,
        **options,
    }
    return RunConfig(
        teacher="llm", feedback=feedback, provider=settings, stages=stages, evaluations=40, seed=5
    )


@pytest.mark.slow
def test_a_thinking_run_over_the_anthropic_wire_matches_its_estimate_within_30_percent(tmp_path):
    with FakeLLMServer(count_tokens=True) as fake:
        config = _config(fake, "anthropic", 3, "npb", thinking_budget=2000)
        estimate = estimate_run(config)
        out = tmp_path / "run"
        result = _wire_run(
            fake, out, "anthropic", "--thinking-budget", "2000", stages=3, feedback="npb"
        )
        assert result.exit_code == 0, result.output
        sent = sum(r.input_tokens for r in fake.requests)
        bodies = [r.body for r in fake.requests]
    assert len(bodies) == estimate.requests == 3
    assert all(b["thinking"] == {"type": "enabled", "budget_tokens": 2000} for b in bodies)
    _paper_texts_and_full_legends(bodies[-1])
    assert abs(estimate.input_tokens - sent) <= 0.3 * sent, (estimate.input_tokens, sent)
    summary = json.loads((out / "summary.json").read_text())
    assert summary["estimate"]["input_tokens"] == estimate.input_tokens
    assert summary["totals"]["input_tokens"] == sent  # the fake reports what it counted
    entries = [json.loads(x) for x in (out / "transcript.jsonl").read_text().splitlines()]
    thoughts = [e["thinking"] for e in entries if e["role"] == "assistant"]
    assert thoughts == ["(fake thinking within a budget of 2000 tokens)"] * 3
    assert all("thinking" not in e for e in entries if e["role"] == "user")
    report = (out / "report.html").read_text()
    assert report.count('<details class="thinking">') == 3
    assert "Estimated before the run, and actual" in report
    from currigen.estimate import estimate_vs_actual

    rows = {label: (est, act) for label, est, act in estimate_vs_actual(summary, entries)}
    assert rows["LLM requests"] == (3, 3) and rows["input tokens"][1] == sent
    assert rows["optimizer episodes"] == (40 * (1 + 2 + 3),) * 2


def _paper_texts_and_full_legends(body: dict) -> None:
    """The paper's text with nothing added, and every behaviour sheet with its whole legend."""
    from PIL import Image

    from currigen.domains.navigation.arena._render import legend_labels

    legend = f"legend: {', '.join(legend_labels(with_trajectories=True))}"
    assert "system" not in body  # the paper preset sends no system prompt
    sheets = 0
    for message in body["messages"]:
        if message["role"] != "user":
            continue
        parts = message["content"]
        parts = [{"type": "text", "text": parts}] if isinstance(parts, str) else parts
        text = "".join(p["text"] for p in parts if p["type"] == "text").lower()
        for added in ("easy", "radius", "600 steps", " of 3", "3 arenas", "stage 2"):
            assert added not in text
        images = [p for p in parts if p["type"] == "image"]
        for part in images[1::2]:  # progression plot, then behaviour sheet
            png = base64.b64decode(part["source"]["data"])
            assert Image.open(io.BytesIO(png)).info["Description"] == legend
            sheets += 1
    assert sheets == 2  # after stages 1 and 2


@pytest.mark.slow
def test_every_openai_option_reaches_the_wire_and_the_estimate_holds(tmp_path):
    with FakeLLMServer(count_tokens=True) as fake:
        options = {
            "temperature": 0.3,
            "max_tokens": 3000,
            "token_limit_field": "max_completion_tokens",
            "timeout_s": 30.0,
        }
        estimate = estimate_run(_config(fake, "openai", 2, "np", **options))
        flags = (
            "--temperature",
            "0.3",
            "--max-tokens",
            "3000",
            "--token-limit-field",
            "max_completion_tokens",
            "--timeout",
            "30",
            "--no-report",
        )
        result = _wire_run(fake, tmp_path / "run", "openai", *flags, stages=2, feedback="np")
        assert result.exit_code == 0, result.output
        sent = sum(r.input_tokens for r in fake.requests)
        body = fake.requests[-1].body
    assert body["temperature"] == 0.3 and body["max_completion_tokens"] == 3000
    assert "max_tokens" not in body
    assert abs(estimate.input_tokens - sent) <= 0.3 * sent, (estimate.input_tokens, sent)


@pytest.mark.slow
def test_a_validation_feedback_run_matches_its_estimate_within_30_percent(tmp_path):
    with FakeLLMServer(count_tokens=True) as fake:
        config = _config(fake, "anthropic", 3, "npbv")
        estimate = estimate_run(config)
        without_v = estimate_run(_config(fake, "anthropic", 3, "npb"))
        result = _wire_run(fake, tmp_path / "run", "anthropic", stages=3, feedback="npbv")
        assert result.exit_code == 0, result.output
        sent = sum(r.input_tokens for r in fake.requests)
    assert estimate.input_tokens > without_v.input_tokens  # the numbers and a third image
    assert abs(estimate.input_tokens - sent) <= 0.3 * sent, (estimate.input_tokens, sent)


def _text(*args: str, width: int = 80) -> str:
    result = CliRunner().invoke(cli, list(args), terminal_width=width)
    assert result.exit_code == 0, result.output
    return result.output


def test_a_dry_run_piped_at_80_columns_shows_every_number_whole(tmp_path):
    long_path = tmp_path / ("a-rather-long-folder-name-" * 3) / "cases.txt"
    long_path.parent.mkdir(parents=True)
    long_path.write_text("".join(f"c{i} {a.grid}\n" for i, a in enumerate(EXPERT)))
    out = _text("run", "--teacher", f"file:{long_path}", "--dry-run")
    assert "…" not in out, out
    assert f"teacher: file:{long_path}" in out
    row = next(line for line in out.splitlines() if line.lstrip().startswith("run "))
    # 360,000 episodes x 1 ms x 0.9, the ratio of a whole progressive run to the calibration
    assert row.split()[-4:] == ["1", "360.0k", "5", "min"], row  # no LLM columns offline


def test_the_campaign_rows_add_up_to_the_total_with_workers():
    from rich.console import Console

    from currigen.estimate import Estimate, estimate_table

    rows = [
        Estimate("a", 10, 0, 0, 0, 0, 0.0, None, 100, 600.0, 600.0),
        Estimate("b", 10, 0, 0, 0, 0, 0.0, None, 100, 1200.0, 1200.0),
    ]
    console = Console(file=io.StringIO(), width=80)
    console.print(estimate_table(rows, title="t", workers=2, overhead_s=30.0))
    lines = console.file.getvalue().splitlines()
    walls = {line.split()[0]: line.split()[-2:] for line in lines if line.split()}
    assert walls["a"] == ["5", "min"] and walls["b"] == ["10", "min"]  # each over 2 workers
    assert walls["analysis"] == ["30", "s"] and walls["total"] == ["16", "min"]  # 5+10+0.5


def test_the_wall_time_model_reproduces_the_committed_paper_campaign_within_30_percent():
    # docs/reproduction/paper-s15: campaigns/paper.toml, methods expert, random, procedural,
    # --workers 2, measured 1,961 s (32 min 41 s) on 2026-12-23. The calibration that day is
    # today's scaled by the kernel's speed then and now (221 ns per robot-step then, in
    # docs/reproduction/bench/2026-12-23-s15-full-run.json; docs/cost-estimate.md).
    from currigen.estimate._table import CAMPAIGN_OVERHEAD_S, campaign_estimates, total
    from currigen.experiments import load_campaign

    that_day = Calibration(seconds_per_episode=0.204e-3, episodes=2000, seconds=0.41, parallel=2)
    rows = campaign_estimates(
        load_campaign("campaigns/paper.toml"),
        ["expert", "random", "procedural"],
        calibration=that_day,
        parallel=2,
    )
    wall = total(rows).wall_s / 2 + CAMPAIGN_OVERHEAD_S
    assert 0.7 * 1961 <= wall <= 1.3 * 1961, wall
