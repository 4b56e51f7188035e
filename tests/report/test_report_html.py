import json
import re

import pytest
from click.testing import CliRunner
from report_helpers import HOSTILE, make_campaign_dir, make_run

from currigen.cli.main import cli
from currigen.report import ReportError, detect_kind, render_report, write_report


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory):
    return make_run(tmp_path_factory.mktemp("run") / "run")


@pytest.fixture(scope="module")
def campaign_dir(tmp_path_factory):
    return make_campaign_dir(tmp_path_factory.mktemp("campaign"))


def test_kind_is_detected_from_the_directory_contents(run_dir, campaign_dir, tmp_path):
    assert detect_kind(run_dir) == "run" and detect_kind(campaign_dir) == "campaign"
    with pytest.raises(ReportError, match="neither a run directory"):
        detect_kind(tmp_path)


def test_run_report_escapes_model_text(run_dir):
    html = render_report(run_dir)
    assert HOSTILE not in html and "<b>reaches</b>" not in html
    assert "&lt;script&gt;alert(&#x27;x&#x27;)&lt;/script&gt;" in html
    assert "<script" not in html.lower()


def test_run_report_is_self_contained(run_dir):
    html = render_report(run_dir)
    sources = re.findall(r'(?:src|href)="([^"]*)"', html)
    assert sources and all(s.startswith("data:image/") for s in sources)
    assert "<link" not in html and "@import" not in html and "url(" not in html


def test_run_report_shows_every_message_stage_and_image_sent(run_dir):
    html = render_report(run_dir)
    entries = [json.loads(line) for line in (run_dir / "transcript.jsonl").open()]
    sent = sum(len(e["images"]) for e in entries)
    assert html.count('class="message ') == len(entries)
    assert html.count('alt="image sent: ') == sent > 0
    for k in (1, 2, 3):
        assert f'id="stage-{k}"' in html
    assert html.count('<table class="grid"') == 3
    assert "Test results of the final s*" in html and "Configuration" in html


def test_run_report_of_an_interrupted_run_still_renders(tmp_path):
    run = make_run(tmp_path / "run", hostile=False)
    summary = json.loads((run / "summary.json").read_text())
    summary["status"], summary["stages"] = "failed", summary["stages"][:1]
    summary["error"] = "RuntimeError: <lost connection>"
    (run / "summary.json").write_text(json.dumps(summary))
    with (run / "transcript.jsonl").open("a") as f:
        f.write('{"seq": 99, "stage"')  # torn last line
    html = render_report(run)
    assert "status-failed" in html and "&lt;lost connection&gt;" in html


def test_campaign_report_has_methods_figures_and_statistics(campaign_dir):
    html = render_report(campaign_dir)
    assert "a &lt;b&gt;tiny&lt;/b&gt; campaign" in html
    assert "40000 evaluations (paper)" in html
    for heading in (
        "Methods",
        "Figures",
        "Statistics",
        "Significance matrix",
        "Progressive versus batch",
    ):
        assert heading in html
    assert html.count("data:image/png;base64,") >= 7


def test_report_command_writes_report_html(run_dir):
    result = CliRunner().invoke(cli, ["report", str(run_dir)])
    assert result.exit_code == 0, result.output
    assert (run_dir / "report.html").exists() and str(run_dir / "report.html") in result.output


def test_report_command_refuses_other_directories(tmp_path):
    result = CliRunner().invoke(cli, ["report", str(tmp_path)])
    assert result.exit_code != 0 and "neither a run directory" in result.output


def test_write_report_returns_the_path(campaign_dir):
    assert write_report(campaign_dir, analyse=False) == campaign_dir / "report.html"
