"""Markdown table of the seventh session's lab rows: lab set (results.jsonl) and the second
foreign set (rescore_lab_foreign2.jsonl), medians over seeds, Mann-Whitney p against v2.

python table.py [LO-HI]: only seeds LO..HI (default 1-8, the table in ../README.md; 1-16 gives
the second table, for the tags that have those seeds)."""
import collections, json, sys
from pathlib import Path
import numpy as np
from scipy.stats import mannwhitneyu

HERE = Path(__file__).resolve().parent
BASE = "v2chk_10k"
LO, HI = map(int, (sys.argv[1] if len(sys.argv) > 1 else "1-8").split("-"))
lab = collections.defaultdict(dict)
for r in map(json.loads, (HERE / "results.jsonl").open()):
    if LO <= r["seed"] <= HI:
        lab[r["tag"]][r["seed"]] = r
f2 = collections.defaultdict(dict)
for r in map(json.loads, (HERE / "rescore_lab_foreign2.jsonl").open()):
    if LO <= r["seed"] <= HI:
        f2[r["tag"]][r["seed"]] = r
cols = [("f(s*) lab", lab, "f_lab"), ("archive-best lab", lab, "arch_best"),
        ("f(s*) foreign2", f2, "f_star"), ("archive-best foreign2", f2, "arch_best")]
print("| tag | seeds | f_train | " + " | ".join(c[0] for c in cols) + " | spec |")
print("|---|---|---|" + "---|" * len(cols) + "---|")
for tag in lab:
    seeds = sorted(lab[tag])
    if len(seeds) < HI - LO + 1:
        continue
    cells = []
    for _, src, key in cols:
        v = [src[tag][s][key] for s in seeds if s in src[tag]]
        cell = f"{np.median(v):.3f}"
        if tag != BASE:
            b = [src[BASE][s][key] for s in src[BASE]]
            cell += f" (p {mannwhitneyu(v, b).pvalue:.2f})"
        cells.append(cell)
    ftrain = np.median([lab[tag][s]["f_train"] for s in seeds])
    spec = lab[tag][seeds[0]]["spec"]
    print(f"| {tag} | {seeds[0]}-{seeds[-1]} | {ftrain:.3f} | " + " | ".join(cells) + f" | `{spec}` |")
