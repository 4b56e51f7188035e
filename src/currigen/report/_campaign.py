"""The report of a campaign: the headline (main comparison table and the paper figure), a
table of contents, then design, methods, run status, figures and statistics tables."""

from __future__ import annotations

import json
from pathlib import Path

from currigen.report._campaign_headline import campaign_headline
from currigen.report._campaign_verdicts import claims_section, verdicts_section
from currigen.report._html import esc, frame_table, img_file, status, table, toc

_METRIC_TITLES = {
    "f_train": "f(s*; C_train): best policy on its training cases",
    "f_test": "f(s*; C_test): best policy on the unseen test arenas",
    "archive_best_test": "min over the archive of f(s; C_test)",
    "f_val_test": "f(s_v; C_test): the archive member chosen on validation, on the test arenas",
}


def _methods(campaign: dict) -> str:
    rows = []
    for m in campaign.get("methods", []):
        llm = " ".join(str(m[k]) for k in ("provider", "model", "base_url") if m.get(k))
        extra = {**m.get("provider_options", {}), **m.get("overrides", {})}
        rows.append(
            [
                m["name"],
                m.get("label") or m["name"],
                m["teacher"],
                m.get("feedback") or "-",
                llm or "-",
                json.dumps(extra) if extra else "-",
            ]
        )
    return table(rows, ["name", "label", "teacher", "feedback", "LLM", "other options"])


def _sets(test_arenas) -> str:
    if not test_arenas:
        return "run default"
    return test_arenas if isinstance(test_arenas, str) else ", ".join(test_arenas)


def _design(campaign: dict) -> str:
    s = campaign["campaign"]
    batch = campaign.get("batch", {})
    seeds = campaign.get("rep_seeds", [])
    budget = campaign.get("batch_budget")
    batch_text = f"{budget} evaluations ({batch.get('evaluations')})" if budget else "off"
    return table(
        [
            [
                s.get("repetitions"),
                s.get("stages"),
                s.get("evaluations"),
                _sets(s.get("test_arenas")),
                batch_text,
                s.get("equivalence_margin", 0.03),
                ", ".join(map(str, seeds)),
            ]
        ],
        [
            "repetitions",
            "stages",
            "evaluations per stage",
            "test arenas",
            "batch variant",
            "equivalence margin",
            "seeds per repetition",
        ],
    )


def _run_links(root: Path, runs: dict) -> str:
    """Every run with its status and time, linked to its own report (or, before that report
    is written, to its folder): the drill-down from the campaign to one run."""
    from currigen._clock import clock

    rows = []
    for key, r in runs.items():
        folder = str(r.get("path") or "")
        target = f"{folder}/report.html" if (root / folder / "report.html").is_file() else folder
        seconds = r.get("wall_time_s")
        took = clock(seconds) if isinstance(seconds, int | float) else "-"
        link = f'<a href="{esc(target)}">{esc(key)}</a>' if folder else esc(key)
        rows.append(f"<tr><td>{link}</td><td>{status(r['status'])}</td><td>{took}</td></tr>")
    return (
        f"<details><summary>Every run ({len(rows)}), linked to its own report</summary>"
        '<p class="note">A run links to its folder until its report is written: '
        "<code>currigen report DIR --runs</code> writes every run's report (and this one), "
        "<code>currigen report DIR/runs/METHOD/rep_01</code> one.</p>"
        '<div class="scroll"><table><thead><tr><th>run</th><th>status</th><th>wall time</th>'
        f"</tr></thead><tbody>{''.join(rows)}</tbody></table></div></details>"
    )


def _runs(state: dict, root: Path | None = None) -> str:
    runs = state.get("runs", {})
    counts: dict[str, int] = {}
    for r in runs.values():
        counts[r["status"]] = counts.get(r["status"], 0) + 1
    parts = [
        "<p>"
        + ", ".join(f"{n} {status(s)}" for s, n in sorted(counts.items()))
        + f" of {len(runs)} runs.</p>"
    ]
    for name, reason in state.get("skipped_methods", {}).items():
        parts.append(f"<p>Method <b>{esc(name)}</b> {status('skipped')}: {esc(reason)}</p>")
    failed = [(k, r) for k, r in runs.items() if r["status"] == "failed"]
    for key, r in failed:
        parts.append(
            f'<details><summary class="error">{esc(key)} failed</summary>'
            f'<pre class="error">{esc(r.get("error"))}</pre></details>'
        )
    if root is not None and runs:
        parts.append(_run_links(root, runs))
    return "".join(parts)


def _stats_tables(root: Path) -> str:
    import pandas as pd

    stats = root / "stats"
    parts = []
    path = stats / "summary.csv"
    if path.exists():
        parts.append("<h3>Final-stage medians and quartiles</h3>" + frame_table(pd.read_csv(path)))
    for metric, title in _METRIC_TITLES.items():
        matrix = stats / f"matrix_{metric}.csv"
        if matrix.exists():
            parts.append(
                f"<h3>Significance matrix: {esc(title)}</h3>"
                '<p class="note">Cell (row a, column b): Holm-corrected p of a two-sided '
                "Mann-Whitney U test, and A12(a, b) = P(a &gt; b) + P(a = b)/2; lower is "
                "better, so A12 &lt; 0.5 means a is better. * marks p &lt; 0.05.</p>"
                + frame_table(pd.read_csv(matrix, keep_default_na=False))
            )
        pairs = stats / f"pairwise_{metric}.csv"
        if pairs.exists():
            parts.append(
                f"<details><summary>All pairwise tests of {esc(metric)}</summary>"
                + frame_table(pd.read_csv(pairs, keep_default_na=False))
                + "</details>"
            )
    batch = stats / "batch_vs_progressive.csv"
    if batch.exists():
        parts.append(
            "<h3>Progressive versus batch</h3>"
            '<p class="note">A12(progressive, batch) &lt; 0.5: progressive is better. '
            "Holm correction over the methods of each metric.</p>"
            + frame_table(pd.read_csv(batch, keep_default_na=False))
        )
    return "".join(parts) or '<p class="note">no statistics yet</p>'


def _figures(root: Path) -> str:
    figs = root / "figures"
    parts = []
    for metric, title in _METRIC_TITLES.items():
        pair = [
            img_file(
                figs / f"progression_{metric}.png",
                f"progression of {metric}",
                caption="median and interquartile range over repetitions",
            ),
            img_file(
                figs / f"final_{metric}.png",
                f"final distribution of {metric}",
                caption="final stage; brackets, or stars coloured like the other method, mark "
                "Holm-significant differences (p < 0.05)",
            ),
        ]
        parts.append(f'<h3>{esc(title)}</h3><div class="figures">{"".join(pair)}</div>')
    batch = figs / "batch_vs_progressive.png"
    if batch.exists():
        parts.append(
            "<h3>Progressive versus batch administration</h3>"
            + img_file(
                batch,
                "progressive versus batch",
                caption="filled: progressive; hatched: batch "
                "(same cases, one stage); stars: Holm-significant difference",
            )
        )
    return "".join(parts)


def campaign_report(root: Path) -> tuple[str, str, str]:
    """``(title, subtitle, body)`` of a campaign's report (after ``analyse_campaign``)."""
    campaign = json.loads((root / "campaign.json").read_text(encoding="utf-8"))
    state_path = root / "campaign_state.json"
    state = json.loads(state_path.read_text(encoding="utf-8")) if state_path.exists() else {}
    s = campaign["campaign"]
    from currigen.experiments._tidy import method_labels

    claims = claims_section(root)
    sections = [
        *([("claims", "The paper's claims", claims)] if claims else []),
        ("design", "Design", _design(campaign)),
        ("methods", "Methods", _methods(campaign)),
        ("runs", "Runs", _runs(state, root)),
        ("verdicts", "Verdicts", verdicts_section(root)),
        ("figures", "Figures", _figures(root)),
        ("statistics", "Statistics", _stats_tables(root)),
    ]
    entries = [("headline", "Main comparison", 1), *((a, t, 1) for a, t, _ in sections)]
    body = [
        campaign_headline(root, method_labels(root), str(s.get("description", ""))),
        toc(entries),
        *(f'<h2 id="{a}">{esc(t)}</h2>{html}' for a, t, html in sections),
    ]
    return f"Campaign {s['name']}", root.name, "\n".join(body)
