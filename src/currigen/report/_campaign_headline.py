"""The first panel of a campaign report: the main comparison table and the paper figure.

The table is read from ``stats/`` (so it shows exactly what the analysis wrote): for every
method, the final-stage median and quartiles of each metric over its complete progressive
runs. In each column the best median is bold; a method marked ``*`` differs from the best one
(two-sided Mann-Whitney U, Holm-corrected over the pairs of that metric, p < 0.05), and the
cell gives that p and A12 against the best. A campaign whose methods ran under different
semantics profiles says so, shows each method's profile, and compares a method only with the
best of its own profile: results of two profiles are never pooled.
"""

from __future__ import annotations

import math
from pathlib import Path

from currigen.report._html import esc, img_file

#: Column order and headers of the comparison table (the headline metric first).
COLUMNS = {
    "f_test": "f(s*; C_test): final policy on the unseen test cases",
    "f_train": "f(s*; C_train): on its training cases",
    "archive_best_test": "min over the archive of f(s; C_test)",
    "f_val_test": "f(s_v; C_test): chosen on validation",
}


def _number(value: float) -> str:
    return "NaN" if math.isnan(value) else f"{value:.3f}"


def _versus_best(pairs, method: str, best: str) -> dict | None:
    """The comparison of ``method`` against ``best`` from the pairwise table (turned around
    when the table has it the other way), or None."""
    if pairs is None:
        return None
    for a, b, flip in ((method, best, False), (best, method, True)):
        row = pairs[(pairs["method_a"] == a) & (pairs["method_b"] == b)]
        if len(row):
            r = row.iloc[0]
            a12 = float(r["A12"])
            sign = -1.0 if flip else 1.0
            low, high = (float(r.get(k, math.nan)) for k in ("ci_low", "ci_high"))
            verdict = str(r.get("verdict", ""))
            if flip:
                low, high = -high, -low
                verdict = {"better": "worse", "worse": "better"}.get(verdict, verdict)
            return {
                "significant": bool(r["significant"]),
                "p": float(r["p_holm"]),
                "a12": (1.0 - a12) if flip else a12,
                "diff": sign * float(r.get("diff", math.nan)),
                "low": low,
                "high": high,
                "verdict": verdict,
                "margin": float(r.get("margin", math.nan)),
            }
    return None


def method_profiles(root: Path) -> dict[str, str]:
    """Each method's profile, from ``results.csv`` (``""`` where the runs name none)."""
    import pandas as pd

    path = root / "results.csv"
    if not path.exists():
        return {}
    results = pd.read_csv(path, keep_default_na=False)
    if "profile" not in results:
        return {}
    return {str(m): str(g["profile"].iloc[0]) for m, g in results.groupby("method", sort=False)}


def _profile_note(profiles: dict[str, str], labels: dict[str, str]) -> str:
    names: dict[str, list[str]] = {}
    for method, profile in profiles.items():
        names.setdefault(profile or "the default", []).append(labels.get(method, method))
    if len(names) < 2:
        return ""
    listed = "; ".join(f"{p}: {', '.join(ms)}" for p, ms in names.items())
    return (
        f'<p class="note"><b>This campaign mixes semantics profiles</b> ({esc(listed)}). '
        "Results of two profiles are never pooled: each method is compared with the best of "
        "its own profile, and the statistics test pairs within a profile only.</p>"
    )


def _signed(value: float) -> str:
    return "NaN" if math.isnan(value) else f"{value:+.3f}"


def _versus_text(v: dict) -> str:
    """``worse, +0.050 [+0.010, +0.090]; p 0.010, A12 0.80`` (the verdict first)."""
    word = v["verdict"]
    if word == "equivalent":
        word = f"equivalent within ±{v['margin']:g}"
    interval = f"{_signed(v['diff'])} [{_signed(v['low'])}, {_signed(v['high'])}]"
    head = f"{word}, {interval}; " if word else ""
    return f"vs best: {head}p {_number(v['p'])}, A12 {v['a12']:.2f}"


def comparison_table(root: Path, labels: dict[str, str]) -> str:
    """The main comparison table (progressive runs, final stage)."""
    import pandas as pd

    path = root / "stats" / "summary.csv"
    if not path.exists():
        return '<p class="note">no statistics yet: no run has finished</p>'
    summary = pd.read_csv(path)
    summary = summary[summary["variant"] == "progressive"]
    methods = list(dict.fromkeys(summary["method"]))
    metrics = [m for m in COLUMNS if (summary["metric"] == m).any()]
    profiles = method_profiles(root)
    mixed = len(set(profiles.get(m, "") for m in methods)) > 1
    # With several test sets the plain columns are pooled; each set's f(s*) follows.
    per_set = [m for m in dict.fromkeys(summary["metric"]) if m.startswith("f_test@")]
    titles = {**COLUMNS, **{m: f"f(s*) on {m.split('@', 1)[1]} only" for m in per_set}}
    if per_set:
        titles["f_test"] = COLUMNS["f_test"] + ", all sets pooled"
    metrics += per_set
    head = "".join(f"<th>{esc(titles[m])}</th>" for m in metrics)
    cells: dict[tuple[str, str], str] = {}
    counts: dict[str, int] = {}
    for metric in metrics:
        rows = summary[summary["metric"] == metric].set_index("method")
        medians = rows["median"].astype(float)
        best_of = {}  # per profile: the best median among that profile's methods
        for profile in dict.fromkeys(profiles.get(m, "") for m in methods):
            own = medians[[profiles.get(m, "") == profile for m in medians.index]]
            best_of[profile] = own.idxmin() if own.notna().any() else None
        pair_path = root / "stats" / f"pairwise_{metric}.csv"
        pairs = pd.read_csv(pair_path, keep_default_na=False) if pair_path.exists() else None
        if pairs is not None:
            for col in ("p_holm", "A12", "diff", "ci_low", "ci_high", "margin"):
                if col in pairs:  # tables of older campaigns lack the effect sizes
                    pairs[col] = pd.to_numeric(pairs[col], errors="coerce")
            pairs["significant"] = pairs["significant"].astype(str) == "True"
        for method in methods:
            best = best_of[profiles.get(method, "")]
            r = rows.loc[method]
            counts[method] = int(r["n"])
            median = float(r["median"])
            text = f"{_number(median)} [{_number(float(r['q1']))}, {_number(float(r['q3']))}]"
            attrs = f'data-method="{esc(method)}" data-metric="{esc(metric)}" '
            attrs += f'data-value="{esc(repr(median))}"'
            if method == best:
                body = f'<b>{esc(text)}</b> <span class="mark">best</span>'
            else:
                versus = _versus_best(pairs, method, best) if best else None
                body = esc(text)
                if versus is not None:
                    star = "*" if versus["significant"] else ""
                    body += (
                        f'<span class="mark">{star}</span><br><span class="note">'
                        f"{esc(_versus_text(versus))}</span>"
                    )
            cells[(method, metric)] = f'<td class="num" {attrs}>{body}</td>'
    profile_head = "<th>profile</th>" if mixed else ""
    body = "".join(
        f'<tr><th scope="row">{esc(labels.get(m, m))}</th>'
        + (f"<td>{esc(profiles.get(m) or 'default')}</td>" if mixed else "")
        + f'<td class="num">{counts[m]}</td>'
        + "".join(cells[(m, metric)] for metric in metrics)
        + "</tr>"
        for m in methods
    )
    return (
        _profile_note(profiles, labels)
        + '<div class="scroll"><table class="comparison"><thead><tr><th>method</th>'
        f"{profile_head}<th>runs</th>{head}</tr></thead><tbody>{body}</tbody></table></div>"
        '<p class="note">Final stage of the complete progressive runs: median [first quartile, '
        "third quartile] over repetitions; every metric is a cost (lower is better). Bold: the "
        "best median of the column. * : differs from the best (two-sided Mann-Whitney U, "
        "Holm-corrected over the pairs of that metric, p &lt; 0.05). Under each cell: the "
        "verdict against the best, the median difference with its 95 % bootstrap interval, "
        "then p and A12(method, best) (&gt; 0.5: the method tends to be worse). The "
        "Verdicts section explains the words.</p>"
    )


def campaign_headline(root: Path, labels: dict[str, str], description: str) -> str:
    """The headline panel (``<section id="headline">``) of a campaign report."""
    figure = root / "figures" / "headline_f_test.png"
    parts = [
        '<section class="headline" id="headline">',
        "<h2>Which method's final policy does best on the unseen test cases?</h2>",
        f'<p class="lead">{esc(description)}</p>' if description else "",
        comparison_table(root, labels),
    ]
    if figure.exists():
        parts.append(
            img_file(
                figure,
                "f(s*; C_test) against stage and at the final stage, per method",
                caption="f(s*; C_test) per method: median and interquartile range against "
                "stage (left), final distribution with Holm-significant pairs (right); also in "
                "figures/headline_f_test.pdf",
            )
        )
    return "".join(parts) + "</section>"
