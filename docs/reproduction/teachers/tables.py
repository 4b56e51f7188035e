"""Tables for docs/reproduction/teachers from finished campaign directories.

    python tables.py DIR LABEL [--focus METHOD] [--also DIR2 ...]

DIR (and every --also DIR) is a campaign output directory (results.csv, and runs/ for the node
counts and the teacher's time share). Campaigns run with the same seed and repetitions share
their per-repetition seeds, so their methods can be compared in one table; a method found in
several directories is taken from the first. --focus names the method compared against all
others (default: procedural), Holm-corrected over those comparisons; --against limits the
comparisons to the methods named.
"""
import argparse, json, pathlib
import numpy as np, pandas as pd
from scipy.stats import mannwhitneyu

def a12(a, b):
    a, b = np.asarray(a), np.asarray(b)
    gt = (a[:, None] > b[None, :]).sum(); eq = (a[:, None] == b[None, :]).sum()
    return (gt + 0.5 * eq) / (len(a) * len(b))

def holm(ps):
    order = np.argsort(ps); out = np.empty(len(ps)); run = 0.0
    for rank, i in enumerate(order):
        run = max(run, min(1.0, (len(ps) - rank) * ps[i])); out[i] = run
    return out

ap = argparse.ArgumentParser()
ap.add_argument("dir"); ap.add_argument("label")
ap.add_argument("--focus", default="procedural"); ap.add_argument("--also", nargs="*", default=[])
ap.add_argument("--against", nargs="*", help="compare only with these methods (Holm over them)")
args = ap.parse_args()
frames, where, seeds = [], {}, None
for d in map(pathlib.Path, [args.dir, *args.also]):
    df = pd.read_csv(d / "results.csv")
    df = df[(df.variant == "progressive") & (df.status == "complete")]
    df = df[~df.method.isin(list(where))]
    for m in dict.fromkeys(df.method):
        where[m] = d
    rep_seeds = json.loads((d / "campaign.json").read_text())["rep_seeds"]
    if seeds is not None and rep_seeds != seeds:
        raise SystemExit(f"{d}: its repetition seeds differ from the first directory's")
    seeds = rep_seeds
    frames.append(df[["method", "rep", "seed", "stage", "f_train", "f_test", "archive_best_test"]])
df = pd.concat(frames)
last = df[df.stage == df.groupby(["method", "rep"]).stage.transform("max")]
methods = list(dict.fromkeys(last.method))
rows = []
for m in methods:
    sub = last[last.method == m]
    nodes, share = [], []
    for rep in sub.rep:
        run = where[m] / "runs" / m / f"rep_{int(rep):02d}"
        if not (run / "best.json").exists():
            continue
        nodes.append(json.loads((run / "best.json").read_text())["size"])
        t = json.loads((run / "summary.json").read_text())["totals"]
        share.append(t.get("teacher_time_s", 0) / (t.get("teacher_time_s", 0) + t["wall_time_s"]))
    cell = lambda c: f"{sub[c].median():.3f} ({sub[c].quantile(.25):.3f}–{sub[c].quantile(.75):.3f})"
    rows.append((m, len(sub), cell("f_train"), cell("f_test"), cell("archive_best_test"),
                 int(np.median(nodes)) if nodes else "–",
                 f"{100*np.median(share):.1f}%" if share else "–"))
print(f"#### {args.label}: final stage, median (IQR) over repetitions; lower is better\n")
print("| method | n | f(s*; C_train) | f(s*; C_test) | archive-best on test | nodes of s* | teacher time |")
print("|---|---|---|---|---|---|---|")
for r in rows: print("| " + " | ".join(str(x) for x in r) + " |")
print()
focus = args.focus
for metric in ("f_test", "archive_best_test"):
    mine = last[last.method == focus][metric].to_numpy()
    others = [m for m in methods if m != focus and (not args.against or m in args.against)]
    ps, res = [], []
    for m in others:
        o = last[last.method == m][metric].to_numpy()
        p = mannwhitneyu(mine, o, alternative="two-sided").pvalue
        ps.append(p); res.append((m, np.median(o), p, a12(mine, o)))
    hp = holm(np.array(ps))
    print(f"{focus} against each method on **{metric}** ({focus} median {np.median(mine):.3f}; "
          f"two-sided Mann–Whitney U, Holm over these comparisons; A12 < 0.5: {focus} better)\n")
    print(f"| against | its median | p | p (Holm) | A12({focus}, it) |")
    print("|---|---|---|---|---|")
    for (m, med, p, a), h in zip(res, hp):
        print(f"| {m} | {med:.3f} | {p:.3f} | {h:.3f} | {a:.2f} |")
    print()
