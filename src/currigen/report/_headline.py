"""The first panel of a run report: how good the final policy s* is on the held-out cases.

The numbers come straight from ``summary.json`` (the last stage's test scores): mean f (the
recorded ``f_test``), median f, and how many test cases were solved, with the definition of
"solved" the code uses. Then a sheet of s*'s test trajectories, the training curve of
f(s*; C_test) over the stages, and s* as the domain shows a policy (navigation: its formula
with its glossary).
"""

from __future__ import annotations

import statistics
from pathlib import Path

from currigen.curriculum import DomainView
from currigen.report._config_table import duration
from currigen.report._formula import formula_block
from currigen.report._html import esc, img, img_file


def _kpi(key: str, value: float | int, shown: str, label: str) -> str:
    # data-* carry the exact numbers so that tests can compare them with summary.json.
    return (
        f'<div class="kpi" data-headline="{esc(key)}" data-value="{esc(repr(value))}">'
        f'<div class="kpi-value">{esc(shown)}</div><div class="kpi-label">{esc(label)}</div></div>'
    )


def run_headline(
    run_dir: Path,
    summary: dict,
    config: dict,
    view: DomainView,
    *,
    test_picture: Path | None = None,
) -> str:
    """The headline panel (``<section id="headline">``) of a run report.

    ``view`` is the run's domain view (its "solved" rule and how its policy reads);
    ``test_picture`` is the last stage's test sheet, if it has one.
    """
    stages = summary.get("stages", [])
    rule = view.solved_rule()
    parts = ['<section class="headline" id="headline">']
    if not stages:
        parts.append('<p class="note">No stage has finished yet, so there is no policy.</p>')
        return "".join(parts) + "</section>"
    last = stages[-1]
    metrics = last.get("metrics", {})
    test = metrics.get("test", [])
    planned = 1 if config.get("administration") == "batch" else config.get("stages", len(stages))
    status = str(summary.get("status", "running"))
    totals = summary.get("totals", {})
    if status != "complete":
        where = f"{status}: after stage {last['stage']} of {planned}"
    elif config.get("administration") == "batch":
        where = "after the one batch stage on the whole curriculum"
    else:
        where = f"after all {len(stages)} stages" if len(stages) > 1 else "after its one stage"
    seconds = [totals.get(k) for k in ("wall_time_s", "teacher_time_s")]
    spent = sum(s for s in seconds if isinstance(s, int | float))
    parts.append(
        f"<h2>Final policy s* on the {len(test)} held-out test cases</h2>"
        f'<p class="lead">s* of stage {last["stage"]} ({esc(where)}; '
        f"{totals.get('evaluations', 0):,} evaluations, {esc(duration(spent))}). None of "
        "these cases was shown to the teacher or the optimizer.</p>"
    )
    if test and metrics.get("f_test") is not None:
        fitness = [float(t["fitness"]) for t in test]
        solved = sum(bool(t.get("solved")) for t in test)
        parts.append(
            '<div class="kpis">'
            + _kpi("mean_f", metrics["f_test"], f"{metrics['f_test']:.3f}", "mean f (f_test)")
            + _kpi(
                "median_f",
                statistics.median(fitness),
                f"{statistics.median(fitness):.3f}",
                "median f",
            )
            + _kpi("solved", solved, f"{solved} of {len(test)}", f"test cases {rule.word}")
            + "</div>"
            + f'<p class="note definition">{esc(rule.sentence)}</p>'
        )
    else:
        parts.append('<p class="note">This run has no test scores.</p>')
    figures = []
    if test_picture is not None:
        figures.append(
            img_file(
                test_picture,
                f"s* on the test {view.case_noun}s",
                caption=f"s* on every test case (stage {last['stage']})",
            )
        )
    figures.append(_curve(run_dir))
    parts.append('<div class="headline-figures">' + "".join(figures) + "</div>")
    parts.append("<h3>The policy s*</h3>" + formula_block(run_dir / "best.json", view))
    return "".join(parts) + "</section>"


def _curve(run_dir: Path) -> str:
    from currigen.experiments.figures import headline_curve_figure, png_bytes

    return img(
        png_bytes(headline_curve_figure(run_dir)),
        "f of s* on the test cases against stage",
        caption="mean f of each stage's s* on the test cases (the training curve)",
    )
