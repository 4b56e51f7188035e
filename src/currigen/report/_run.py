"""The report of one run: the headline (how good s* is), a table of contents, the
configuration, the overview, every stage with its conversation, and the final policy.

Each stage's section shows how its case was chosen (the teacher's answer, repairs), the case,
the stage's results, and then the feedback sent after it (see ``_conversation``).
"""

from __future__ import annotations

import json
from pathlib import Path

from currigen._legacy import upgrade_run_config
from currigen.curriculum import (
    DomainView,
    RunConfig,
    RunDirectory,
    RunSummary,
    draw_missing_pictures,
    stage_pictures,
)
from currigen.curriculum._metrics import METRIC_NAMES
from currigen.curriculum._rundir import split_config_document
from currigen.report._config_table import config_table, totals_table
from currigen.report._conversation import (
    feedback_messages,
    later_messages,
    messages_html,
    proposal_messages,
    read_transcript,
    text_html,
)
from currigen.report._headline import run_headline
from currigen.report._html import case_html, esc, img, img_file, status, table, toc
from currigen.teachers import resolved_options


def _scores(rows: list[dict], caption: str, view: DomainView) -> str:
    """Per-case scores: the contract's columns, headed with the domain's names (``d(600)``,
    ``reached``), then every extra the domain recorded that is not the quality again (for
    navigation the final distance is the quality)."""
    extras = list(dict.fromkeys(k for r in rows for k in (r.get("extras") or {})))
    extras = [
        k for k in extras if any((r.get("extras") or {}).get(k) != r.get("quality") for r in rows)
    ]
    return table(
        (
            [r.get("name"), r.get("fitness"), r.get("quality"), r.get("solved")]
            + [(r.get("extras") or {}).get(k) for k in extras]
            for r in rows
        ),
        ["case", "f", view.quality_label, view.solved_rule().word]
        + [k.replace("_", " ") for k in extras],
        caption=caption,
    )


def run_view(config: dict) -> DomainView:
    """The view of the run's domain, built with the run's optimizer options (a record without
    a domain is from before there were others: the default domain's)."""
    from currigen.domains import domain_view

    name = config.get("domain") or RunConfig.model_fields["domain"].default
    return domain_view(str(name), config.get("optimizer") or {})


def _stage(
    run_dir: Path,
    record: dict,
    transcript: list[dict],
    pictures: dict[str, Path],
    view: DomainView,
) -> str:
    k = record["stage"]
    m = record.get("metrics", {})
    parts = [f'<section class="stage" id="stage-{k}"><h2>Stage {k}</h2>']
    chosen = proposal_messages(transcript, k)
    cases = record.get("curriculum") or [record]
    if chosen:
        what = "the curriculum was" if len(cases) > 1 else f"case {k} was"
        parts.append(f"<h3>How {what} chosen</h3>" + messages_html(run_dir, chosen))
    parts.append("<h3>Case" + ("s" if len(cases) > 1 else "") + " trained on</h3>")
    for c in cases:
        parts.append(
            f'<div class="case">{case_html(str(c.get("case", "")), view)}<dl class="fields">'
            f"<dt>name</dt><dd>{esc(c.get('case_name'))} (source: {esc(c.get('source'))})</dd>"
            f"<dt>understood</dt><dd>{text_html(c.get('understood'))}</dd>"
            f"<dt>reasoning</dt><dd>{text_html(c.get('reasoning'))}</dd></dl></div>"
        )
    usage = record.get("usage") or {}
    cost = usage.get("cost_usd")
    parts.append(
        "<h3>Results</h3>"
        + table(
            [
                [
                    m.get("f_train"),
                    m.get("f_test"),
                    m.get("archive_best_test"),
                    m.get("f_val_test"),
                    m.get("quality_mean"),
                    record.get("evaluations"),
                    record.get("wall_time_s"),
                    "none" if cost is None else f"{cost:.4f}",
                ]
            ],
            [
                METRIC_NAMES["f_train"],
                METRIC_NAMES["f_test"],
                METRIC_NAMES["archive_best_test"],
                f"{METRIC_NAMES['f_val_test']} (s_v: chosen on validation)",
                view.quality_heading,
                "evaluations",
                "wall time (s)",
                "cost (USD)",
            ],
        )
    )
    if m.get("test_sets"):  # several test sets: each on its own (the row above pools them)
        parts.append(
            table(
                [
                    [
                        t["name"],
                        len(t["cases"]),
                        t["f_test"],
                        t["archive_best_test"],
                        t.get("f_val_test"),
                    ]
                    for t in m["test_sets"]
                ],
                [
                    "test set",
                    "cases",
                    METRIC_NAMES["f_test"],
                    METRIC_NAMES["archive_best_test"],
                    METRIC_NAMES["f_val_test"],
                ],
            )
        )
    parts.append(
        '<div class="figures">'
        + _scores(m.get("train", []), "training cases", view)
        + _scores(m.get("test", []), f"test {view.case_noun}s", view)
        + "</div>"
    )
    figs = [
        img_file(pictures[key], key, caption=caption)
        for key, caption in (
            ("progression", "progression of s* during the stage"),
            ("behaviour", "s* on the training cases"),
            ("test", f"s* on the test {view.case_noun}s"),
        )
        if key in pictures
    ]
    parts.append('<div class="figures">' + "".join(figs) + "</div>")
    sent = feedback_messages(transcript, k)
    if sent:
        parts.append(f"<h3>Feedback after stage {k}</h3>" + messages_html(run_dir, sent))
    return "".join(parts) + "</section>"


def _overview_figures(run_dir: Path, stages: list[dict], view: DomainView) -> str:
    from currigen.experiments.figures import archive_heatmap, png_bytes, run_progression_figure

    rule = view.solved_rule()
    overview = run_progression_figure(run_dir, solved_below=rule.threshold, solved_label=rule.short)
    figs = [
        img(
            png_bytes(overview),
            "metrics against stage",
            caption="f of s* on train and test, best archive elite on test, per stage",
        )
    ]
    archive = run_dir / "stages" / f"stage_{stages[-1]['stage']:02d}" / "archive.json"
    if archive.exists():
        try:
            fig = archive_heatmap(archive, title=f"final archive (stage {stages[-1]['stage']})")
            figs.append(
                img(
                    png_bytes(fig),
                    "MAP-Elites archive heatmap",
                    caption="best f per descriptor cell of the last stage's archive",
                )
            )
        except (ValueError, KeyError) as error:
            figs.append(f'<p class="note">archive not drawn: {esc(error)}</p>')
    return "".join(figs[:1]) + '<div class="figures">' + "".join(figs[1:]) + "</div>"


def _stored_formula(run_dir: Path) -> str:
    """The tree exactly as best.json stores it (every node, no rewriting), folded."""
    path = run_dir / "best.json"
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError):
        return ""
    formula = data.get("formula") if isinstance(data, dict) else None
    if not formula:
        return ""
    return (
        "<details><summary>The tree as stored in best.json (every node, not simplified)"
        f'</summary><pre class="formula-text wrap">{esc(formula)}</pre></details>'
    )


def run_report(run_dir: Path) -> tuple[str, str, str]:
    """``(title, subtitle, body)`` of a run's report."""
    # Through the typed records, so that run directories of every format read alike.
    record = RunDirectory(run_dir).read_summary()
    if record is None:
        raise FileNotFoundError(f"{run_dir} holds no summary.json")
    summary = record.model_dump(mode="json")
    config_path = run_dir / "config.json"
    if config_path.exists():
        provenance, config = split_config_document(
            json.loads(config_path.read_text(encoding="utf-8"))
        )
    else:
        provenance, config = {}, summary.get("config", {})
    config = upgrade_run_config(config)
    stages = summary.get("stages", [])
    transcript = read_transcript(run_dir)
    run_status = str(summary.get("status", "running"))
    view = run_view(config)
    body = [f"<p>Status: {status(run_status)}; {len(stages)} stage(s) recorded.</p>"]
    if summary.get("error"):
        body.append(f'<pre class="error">{esc(summary["error"])}</pre>')
    pictures = _stage_pictures(run_dir, record, body)
    last_pictures = pictures.get(stages[-1]["stage"], {}) if stages else {}
    body.append(
        run_headline(run_dir, summary, config, view, test_picture=last_pictures.get("test"))
    )
    sections = [("configuration", "Configuration", 1), ("totals", "Totals", 1)]
    rest = [
        '<h2 id="configuration">Configuration</h2>' + config_table(config, provenance),
        '<h2 id="totals">Totals</h2>'
        + totals_table(summary.get("totals", {}), config)
        + _estimate(summary, transcript),
    ]
    if stages:
        sections.append(("overview", "Overview", 1))
        rest.append('<h2 id="overview">Overview</h2>' + _overview_figures(run_dir, stages, view))
    for stage in stages:
        k = stage["stage"]
        sections.append((f"stage-{k}", f"Stage {k}: {stage.get('case_name', '')}", 2))
        rest.append(_stage(run_dir, stage, transcript, pictures.get(k, {}), view))
    last = stages[-1]["stage"] if stages else 0
    later = later_messages(transcript, last) if last else []
    if later:  # an unfinished next turn of an interrupted run
        sections.append(("after", "After the last stage", 1))
        rest.append('<h2 id="after">After the last stage</h2>' + messages_html(run_dir, later))
    if stages:
        sections.append(("final", "Test results of the final s*", 1))
        rest.append(
            '<h2 id="final">Test results of the final s*</h2>'
            + _scores(stages[-1]["metrics"].get("test", []), f"test {view.case_noun}s", view)
            + _stored_formula(run_dir)
        )
    toc_entries = [("headline", "Final policy s* on the test cases", 1), *sections]
    body.append(toc(_nest_stages(toc_entries)))
    body.extend(rest)
    title = f"Run {run_dir.name}"
    teacher = str(config.get("teacher", "?"))
    prompt = ""
    preset = resolved_options(teacher, config.get("teacher_options", {})).get("prompt")
    if preset:
        prompt = f", prompt {Path(str(preset)).name}"
    feedback = f", feedback {config['feedback']}" if _sent_feedback(config) else ""
    subtitle = (
        f"teacher {teacher}{feedback}{prompt}, seed {config.get('seed', '?')}, "
        f"{config.get('administration', 'progressive')}"
    )
    return title, subtitle, "\n".join(body)


def _stage_pictures(run_dir: Path, summary: RunSummary, body: list[str]) -> dict:
    """Every stage's pictures, drawing first those the run left for later
    (``RunConfig.pictures``); if they cannot be drawn, the report says why and goes on."""
    try:
        return draw_missing_pictures(run_dir)
    except Exception as error:  # noqa: BLE001 - a report must not fail for want of a picture
        body.append(
            f'<p class="note">Some stage pictures were not drawn ({esc(type(error).__name__)}: '
            f"{esc(error)}); the report shows those the run wrote.</p>"
        )
        rd = RunDirectory(run_dir)
        return {s.stage: stage_pictures(rd, s) for s in summary.stages}


def _estimate(summary: dict, transcript: list[dict]) -> str:
    """The cost estimate made before the run beside the actual usage (issue 8, owner llm)."""
    if not summary.get("estimate"):
        return ""
    from currigen.estimate import estimate_vs_actual

    rows = estimate_vs_actual(summary, transcript)
    note = summary["estimate"].get("assumptions", "")
    return "<h3>Estimated before the run, and actual</h3>" + table(
        rows, ["", "estimated", "actual"], caption=f"estimate: {note}"
    )


def _nest_stages(entries: list[tuple[str, str, int]]) -> list[tuple[str, str, int]]:
    """Put the stage entries under one "Stages" entry that links to the first of them."""
    out: list[tuple[str, str, int]] = []
    for anchor, title, level in entries:
        if level == 2 and out and out[-1][2] != 2:
            out.append((anchor, "Stages", 1))
        out.append((anchor, title, level))
    return out


def _sent_feedback(config: dict) -> bool:
    """Whether the run's teacher was sent feedback in its recorded modality."""
    from currigen.teachers import split_spec, teacher_plugin

    if not config.get("feedback"):
        return False
    plugin = teacher_plugin(split_spec(str(config.get("teacher", "")))[0])
    return plugin is None or plugin.feedback_modality
