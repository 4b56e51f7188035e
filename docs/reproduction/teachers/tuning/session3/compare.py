"""Per-seed lab numbers of each tag against v2 (v2nc_10k), medians, and paired wins."""
import json, sys, collections, numpy as np
from pathlib import Path
rows = [json.loads(l) for l in open(Path(__file__).parent.parent / "results.jsonl")]
rows += [json.loads(l) for l in open(Path(__file__).parent / "results.jsonl")]
by = collections.defaultdict(dict)
for r in rows:
    by[r["tag"]][r["seed"]] = r
base = by["v2nc_10k"]
tags = sys.argv[1:] or [t for t in by if t.endswith("_10k")]
for key in ("f_lab", "arch_best", "f_foreign", "arch_foreign", "f_train"):
    print(f"\n{key}")
    for t in tags:
        s = by[t]
        vals = " ".join(f"{s[k][key]:.3f}" if k in s else "  -  " for k in range(1, 7))
        common = [k for k in s if k in base]
        wins = sum(s[k][key] < base[k][key] for k in common)
        med = np.median([s[k][key] for k in s])
        bmed = np.median([base[k][key] for k in common]) if common else float("nan")
        print(f"  {t:16s} n={len(s)} med={med:.3f} (v2 on same seeds {bmed:.3f}) better on {wins}/{len(common)}  | {vals}")
