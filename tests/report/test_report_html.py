import html as html_module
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


@pytest.fixture(scope="module")
def run_html(run_dir):
    return render_report(run_dir)


@pytest.fixture(scope="module")
def campaign_html(campaign_dir):
    return render_report(campaign_dir)


def test_kind_is_detected_from_the_directory_contents(run_dir, campaign_dir, tmp_path):
    assert detect_kind(run_dir) == "run" and detect_kind(campaign_dir) == "campaign"
    with pytest.raises(ReportError, match="neither a run directory"):
        detect_kind(tmp_path)


def test_run_report_escapes_model_text(run_html):
    html = run_html
    assert HOSTILE not in html and "<b>reaches</b>" not in html
    assert "&lt;script&gt;alert(&#x27;x&#x27;)&lt;/script&gt;" in html
    assert "<script" not in html.lower()


def test_run_report_is_self_contained(run_html):
    html = run_html
    sources = re.findall(r'(?:src|href)="([^"]*)"', html)
    assert sources and all(s.startswith(("data:image/", "#")) for s in sources)
    assert "<link" not in html and "@import" not in html and "url(" not in html


def test_run_report_shows_every_message_stage_and_image_sent(run_dir, run_html):
    html = run_html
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


def test_campaign_report_has_methods_figures_and_statistics(campaign_html):
    html = campaign_html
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


def _section(html: str, anchor: str) -> str:
    start = html.index(f'id="{anchor}"')
    end = html.find("<section", start + 1)
    return html[start : end if end > 0 else len(html)]


def test_run_report_opens_with_the_headline_whose_numbers_are_those_of_summary_json(
    run_dir, run_html
):
    html = run_html
    assert html.index('id="headline"') < html.index('id="contents"')
    assert html.index('id="contents"') < html.index('id="configuration"')
    test = json.loads((run_dir / "summary.json").read_text())["stages"][-1]["metrics"]
    values = dict(re.findall(r'data-headline="(\w+)" data-value="([^"]+)"', html))
    fitness = sorted(t["fitness"] for t in test["test"])
    assert float(values["mean_f"]) == test["f_test"]
    half = len(fitness) // 2  # an even number of test arenas
    assert (
        len(fitness) % 2 == 0
        and float(values["median_f"]) == (fitness[half - 1] + fitness[half]) / 2
    )
    assert int(values["solved"]) == sum(t["solved"] for t in test["test"])
    headline = _section(html, "headline")
    assert "d(T) &lt; 0.05 m" in headline  # what "reached" means, from sim/_config.py
    assert 'alt="s* on the test arenas"' in headline and "training curve" in headline


def test_run_report_shows_the_formula_of_s_star_wrapped_with_its_glossary(run_html):
    headline = _section(run_html, "headline")
    text = re.search(r'<pre class="formula-text">(.*?)</pre>', headline, re.S).group(1)
    lines = html_module.unescape(text).splitlines()
    assert lines[0].startswith("a' = ") and len(lines) > 1
    assert all(len(line) <= 96 for line in lines)
    glossary = re.search(r'<div class="glossary">(.*?)</div></div><ul', headline, re.S).group()
    assert glossary.count('class="entry"') >= 2 and "<code>target_angle</code>" in glossary
    assert "<summary>LaTeX</summary>" in headline


def test_feedback_after_stage_k_is_filed_under_stage_k_and_images_precede_their_text(run_html):
    html = run_html
    for k in (1, 2):
        section = _section(html, f"stage-{k}")
        assert f"Stage {k} done." in section and f"Stage {k - 1} done." not in section
        assert section.index(f"Feedback after stage {k}") > section.index("Results")
    message = re.search(r'<div class="message user">.*?</div></div>', _section(html, "stage-1"))
    feedback = _section(html, "stage-1").split("Feedback after stage 1")[1]
    assert feedback.index('class="images"') < feedback.index("<pre>") and message


def test_grid_strings_in_messages_keep_whole_rows(run_html):
    html = run_html
    grids = re.findall(r'<span class="gridtext" style="width:([\d.]+)ch">([a-z|]+)</span>', html)
    assert len(grids) == 3
    assert all(float(width) == 16.3 and len(grid) == 15 * 16 - 1 for width, grid in grids)


def test_case_grid_marks_start_and_target_like_the_plots_with_a_legend(run_html):
    from currigen.domains.navigation.arena._render import SYMBOLS

    section = _section(run_html, "stage-1")
    start, target = SYMBOLS["start"].color, SYMBOLS["target"].color
    assert f'<td class="s" style="color:{start}">' in section
    assert f'<td class="t" style="color:{target}">' in section
    legend = re.search(r'<div class="grid-legend">.*?</div>', section).group()
    assert "start" in legend and "target" in legend and "wall" in legend


def test_configuration_is_a_readable_table_with_defaults_marked(run_html):
    html = run_html
    start = html.index('id="configuration"')
    config = html[start : html.index('id="overview"')]
    for raw in (">null<", ">{}<", "None", '{"', ">-<"):
        assert raw not in config
    assert "default</span>" in config and ">set<" in config
    assert "100 fitness evaluations per stage" in config
    assert "no language model was called" not in config  # the synthetic teacher paid


def test_an_offline_run_says_which_settings_its_teacher_ignores(tmp_path):
    from currigen.report._config_table import config_table

    config = {"teacher": "procedural", "feedback": None, "provider": None, "prompt": "paper",
              "image_size": None, "candidates": None, "optimizer": {}, "top_k": 8}  # fmt: skip
    table = config_table(config, {"currigen_version": "9"})
    assert "top_k" in table and "scores candidate cases" in table
    assert "this teacher is sent no plots or images" in table
    # The teacher's own options, and no row for those of other teachers (model, prompt).
    assert "teacher option n_fresh" in table and "fresh candidates per stage" in table
    assert "teacher option provider" not in table and "teacher option prompt" not in table
    assert "not used: no images are sent" in table and "the domain&#x27;s defaults" in table
    assert "written by currigen 9" in table
    sent = config_table({**config, "pictures": "sent"}, {})
    assert "stage pictures" in sent and "the report drew the others from the saved stages" in sent


def test_overview_figure_keeps_legends_off_the_data_and_labels_every_line(run_dir):
    import matplotlib

    from currigen.experiments.figures import distinct_colors, run_progression_figure

    assert all(len(set(distinct_colors(n))) == n for n in range(1, 41))
    run = run_dir
    fig = run_progression_figure(run, solved_below=0.05, solved_label="reached")
    renderer = fig.canvas.get_renderer()
    for ax in fig.axes:
        legend = ax.get_legend().get_window_extent(renderer)
        assert not legend.overlaps(ax.get_window_extent(renderer))
        assert all(not line.get_label().startswith("_") for line in ax.get_lines()
                   if line.get_linestyle() == "--")  # fmt: skip
    right = fig.axes[1]
    labelled = [ln for ln in right.get_lines() if not ln.get_label().startswith("_")]
    colors = [matplotlib.colors.to_hex(ln.get_color()) for ln in labelled[:-1]]
    names = json.loads((run / "summary.json").read_text())["stages"][-1]["metrics"]["test"]
    assert len(colors) == len(set(colors)) == len(names) and labelled[-1].get_label() == "reached"
    matplotlib.pyplot.close(fig)


def test_campaign_report_opens_with_the_comparison_table_and_the_paper_figure(
    campaign_dir, campaign_html
):
    import pandas as pd

    html = campaign_html
    assert html.index('id="headline"') < html.index('id="contents"') < html.index('id="design"')
    headline = _section(html, "headline")
    assert "figures/headline_f_test.pdf" in headline and "data:image/png" in headline
    summary = pd.read_csv(campaign_dir / "stats" / "summary.csv")
    summary = summary[summary["variant"] == "progressive"]
    cells = re.findall(r'data-method="(\w+)" data-metric="(\w+)" data-value="([^"]+)"', headline)
    assert len(cells) == len(summary) == 8  # 2 methods x 4 metrics (f_val_test: issue 27)
    for method, metric, value in cells:
        row = summary[(summary["method"] == method) & (summary["metric"] == metric)]
        assert float(value) == float(row["median"].iloc[0])
    assert headline.count("best</span>") == 4 and "vs best: " in headline and ", p " in headline


def test_a_procedural_run_shows_its_teachers_validation_bag_not_the_unused_modality_one():
    from currigen.report._config_table import config_table

    config = {
        "teacher": "procedural",
        "feedback": None,
        "validation_size": 12,
        "validation_seed": None,
        "select": "train",
        "selection_size": 12,
    }
    table = config_table(config, {})
    assert "validation size 12" not in table and ">validation size<" not in table
    assert "teacher option validation_size" in table and "24" in table  # the screen's bag
    assert "not used: the run&#x27;s validation bag is sent only with feedback nv" in table
    with_v = config_table({**config, "feedback": "npbv"}, {})
    assert "12 cases in the validation bag sent with the feedback" in with_v


def test_the_campaign_report_links_every_run_and_runs_writes_their_reports(campaign_dir, tmp_path):
    import shutil

    root = tmp_path / "campaign"
    shutil.copytree(campaign_dir, root)
    html = render_report(root, analyse=False)
    assert 'href="runs/expert/rep_01"' in html  # the folder, until its report is written
    result = CliRunner().invoke(cli, ["report", str(root), "--runs", "--no-analysis"])
    assert result.exit_code == 0, result.output
    assert (root / "runs" / "expert" / "rep_01" / "report.html").is_file()
    html = (root / "report.html").read_text()
    assert 'href="runs/expert/rep_01/report.html"' in html
    assert 'href="runs/random/rep_03_batch/report.html"' in html


def test_the_run_report_speaks_the_clis_names_and_shows_no_duplicate_column(run_html):
    for name in ("f(s*; C_train)", "f(s*; C_test)", "min_s f(s; C_test)"):
        assert name in run_html
    assert "<th>f train</th>" not in run_html and "<th>archive best test</th>" not in run_html
