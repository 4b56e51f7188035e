"""The tables of docs/reproduction/teachers/*/tables.md, from finished campaign directories.

    python tables.py DIR LABEL [--focus METHOD] [--name NAME] [--also DIR2 ...]
                     [--against M1 M2 ...]

DIR (and every ``--also`` DIR) is a campaign output directory: its ``results.csv`` and
``campaign.json``, and, when present, ``runs/`` for the node count of s* and the teacher's share
of the wall time (printed as "–" without it). Campaigns run with the same seed and repetitions
share their repetition seeds, so their methods can be compared in one table; a method found in
several directories is taken from the first. ``--focus`` names the method compared with all the
others (default: procedural), Holm-corrected over those comparisons; ``--against`` limits the
comparisons to the methods named; ``--name`` is how the tables call the focus method.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np
import pandas as pd
from scipy.stats import mannwhitneyu

from currigen.experiments import holm, vargha_delaney_a12

COLUMNS = ["method", "rep", "seed", "stage", "f_train", "f_test", "archive_best_test"]


def final_stage(dirs: list[Path]) -> tuple[pd.DataFrame, dict[str, Path]]:
    """The final stage of every complete progressive run, and the folder each method came from."""
    frames, where, seeds = [], {}, None
    for folder in dirs:
        df = pd.read_csv(folder / "results.csv")
        df = df[(df.variant == "progressive") & (df.status == "complete")]
        df = df[~df.method.isin(list(where))]
        where.update(dict.fromkeys(df.method, folder))
        rep_seeds = json.loads((folder / "campaign.json").read_text())["rep_seeds"]
        if seeds is not None and rep_seeds != seeds:
            raise SystemExit(f"{folder}: its repetition seeds differ from the first directory's")
        seeds = rep_seeds
        frames.append(df[COLUMNS])
    df = pd.concat(frames)
    return df[df.stage == df.groupby(["method", "rep"]).stage.transform("max")], where


def run_facts(folder: Path, method: str, reps) -> tuple[str, str]:
    """Median node count of s* and median teacher share of the wall time, or "–" each."""
    nodes, share = [], []
    for rep in reps:
        run = folder / "runs" / method / f"rep_{int(rep):02d}"
        if not (run / "best.json").exists():
            continue
        nodes.append(json.loads((run / "best.json").read_text())["size"])
        totals = json.loads((run / "summary.json").read_text())["totals"]
        teacher = totals.get("teacher_time_s", 0)
        share.append(teacher / (teacher + totals["wall_time_s"]))
    return (
        str(int(np.median(nodes))) if nodes else "–",
        f"{100 * np.median(share):.1f}%" if share else "–",
    )


def median_iqr(values: pd.Series) -> str:
    return f"{values.median():.3f} ({values.quantile(0.25):.3f}–{values.quantile(0.75):.3f})"


def summary_lines(last: pd.DataFrame, where: dict[str, Path], label: str) -> list[str]:
    lines = [
        f"#### {label}: final stage, median (IQR) over repetitions; lower is better",
        "",
        "| method | n | f(s*; C_train) | f(s*; C_test) | archive-best on test | nodes of s* "
        "| teacher time |",
        "|---|---|---|---|---|---|---|",
    ]
    for method in dict.fromkeys(last.method):
        sub = last[last.method == method]
        nodes, share = run_facts(where[method], method, sub.rep)
        cells = [method, str(len(sub))]
        cells += [median_iqr(sub[c]) for c in ("f_train", "f_test", "archive_best_test")]
        lines.append("| " + " | ".join([*cells, nodes, share]) + " |")
    return [*lines, ""]


def comparison_lines(last: pd.DataFrame, metric: str, focus: str, name: str, against) -> list:
    mine = last[last.method == focus][metric].to_numpy()
    others = [m for m in dict.fromkeys(last.method) if m != focus and (not against or m in against)]
    rows = []
    for method in others:
        theirs = last[last.method == method][metric].to_numpy()
        p = mannwhitneyu(mine, theirs, alternative="two-sided").pvalue
        rows.append((method, np.median(theirs), p, vargha_delaney_a12(mine, theirs)))
    adjusted = holm([row[2] for row in rows])
    lines = [
        f"{name} against each method on **{metric}** ({name} median {np.median(mine):.3f}; "
        f"two-sided Mann–Whitney U, Holm over these comparisons; A12 < 0.5: {name} better)",
        "",
        f"| against | its median | p | p (Holm) | A12({name}, it) |",
        "|---|---|---|---|---|",
    ]
    for (method, median, p, a12), p_holm in zip(rows, adjusted, strict=True):
        lines.append(f"| {method} | {median:.3f} | {p:.3f} | {p_holm:.3f} | {a12:.2f} |")
    return [*lines, ""]


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n", 1)[0])
    parser.add_argument("dir", type=Path)
    parser.add_argument("label")
    parser.add_argument("--focus", default="procedural")
    parser.add_argument("--name", help="how the tables call the focus method (default: its name)")
    parser.add_argument("--also", nargs="*", type=Path, default=[])
    parser.add_argument("--against", nargs="*", help="compare only with these methods")
    args = parser.parse_args(argv)
    last, where = final_stage([args.dir, *args.also])
    lines = summary_lines(last, where, args.label)
    for metric in ("f_test", "archive_best_test"):
        lines += comparison_lines(last, metric, args.focus, args.name or args.focus, args.against)
    print("\n".join(lines))


if __name__ == "__main__":
    main()
