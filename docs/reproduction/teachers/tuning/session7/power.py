"""How many repetitions would the issue's bar need? A bootstrap power estimate from the final
stage of the committed 10k campaign (only its f_test and archive_best_test columns are read)."""
import csv, sys
import numpy as np
from scipy.stats import mannwhitneyu

path = sys.argv[1]
vals = {}
with open(path) as f:
    for r in csv.DictReader(f):
        if r["stage"] == "8" and r["variant"] == "progressive":
            vals.setdefault(r["method"], {"f_test": [], "archive_best_test": []})
            for k in ("f_test", "archive_best_test"):
                vals[r["method"]][k].append(float(r[k]))
rng = np.random.default_rng(7)
for key in ("f_test", "archive_best_test"):
    v2 = np.array(vals["procedural"][key])
    for n in (10, 20, 30, 50):
        hits = 0
        trials = 2000
        for _ in range(trials):
            a = rng.choice(v2, n)
            ps, better = [], True
            for m in ("expert", "random"):
                b = rng.choice(np.array(vals[m][key]), n)
                test = mannwhitneyu(a, b)
                ps.append(test.pvalue)
                better &= test.statistic < n * n / 2  # A12 < 0.5: v2 lower (better)
            ps.sort()
            hits += better and ps[0] < 0.025 and ps[1] < 0.05  # Holm over the two comparisons
        print(f"{key:18s} n={n:3d}: v2 beats expert and random (Holm p<0.05) in {hits / trials:.0%} of resamples")
