"""The eighth session's lab table: its rows beside v2, expert and random of the seventh session,
medians over seeds, Mann-Whitney p against v2 (v2chk_10k).

python table.py [LO-HI]: only seeds LO..HI (default 1-8). Later sessions call ``print_table``
with their own tags and folders."""

import collections
import json
import sys
from pathlib import Path

import numpy as np
from scipy.stats import mannwhitneyu

HERE = Path(__file__).resolve().parent
BASE = "v2chk_10k"
TAGS = [BASE, "expert7_10k", "random7_10k", "val48_10k", "ep4_10k", "ep2_10k", "es4_10k"]
FOLDERS = (HERE.parent / "session7", HERE)


def rows(name: str, folders=FOLDERS) -> dict:
    out = collections.defaultdict(dict)
    for folder in folders:
        with (folder / name).open() as f:
            for r in map(json.loads, f):
                out[r["tag"]][r["seed"]] = r
    return out


def print_table(tags, folders, seeds_text: str = "1-8") -> None:
    lo, hi = map(int, seeds_text.split("-"))
    lab, f2 = rows("results.jsonl", folders), rows("rescore_lab_foreign2.jsonl", folders)
    cols = [("f(s*) lab", lab, "f_lab"), ("archive-best lab", lab, "arch_best"),
            ("f(s*) foreign2", f2, "f_star"), ("archive-best foreign2", f2, "arch_best")]  # fmt: skip
    print("| tag | seeds | f_train | " + " | ".join(c[0] for c in cols) + " |")
    print("|---|---|---|" + "---|" * len(cols))
    for tag in tags:
        seeds = [s for s in sorted(lab[tag]) if lo <= s <= hi]
        if not seeds:
            continue
        cells = []
        for _, src, key in cols:
            v = [src[tag][s][key] for s in seeds]
            cell = f"{np.median(v):.3f}"
            if tag != BASE:
                b = [src[BASE][s][key] for s in sorted(src[BASE]) if lo <= s <= hi]
                cell += f" (p {mannwhitneyu(v, b).pvalue:.2f})"
            cells.append(cell)
        f_train = np.median([lab[tag][s]["f_train"] for s in seeds])
        print(f"| {tag} | {seeds[0]}-{seeds[-1]} | {f_train:.3f} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    print_table(TAGS, FOLDERS, sys.argv[1] if len(sys.argv) > 1 else "1-8")
