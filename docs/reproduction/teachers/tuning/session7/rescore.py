"""Score the final s* and archive of every lab run on another arena file (never builtin:test).

python rescore.py lab_foreign2.txt  ->  rescore_<file stem>.jsonl, one line per run, and a table
of medians per tag with Mann-Whitney p against v2chk_10k.
"""
import json, sys, collections
from pathlib import Path
import numpy as np
from scipy.stats import mannwhitneyu
from currigen.arena import resolve_arenas
from currigen.gp import TreeGenotype
from currigen.qd import ArchiveSnapshot
from currigen.sim import Evaluator

HERE = Path(__file__).resolve().parent
spec = sys.argv[1]
base = sys.argv[2] if len(sys.argv) > 2 else "v2chk_10k"
out = HERE / f"rescore_{Path(spec).stem}.jsonl"
done = {(r["tag"], r["seed"]) for r in map(json.loads, out.open())} if out.exists() else set()
arenas = resolve_arenas(spec)
ev = Evaluator(cache_size=0)
for run in sorted(HERE.glob("runs/*/seed_*")):
    tag, seed = run.parent.name, int(run.name.split("_")[1])
    summ = run / "summary.json"
    if (tag, seed) in done or not summ.exists() or json.loads(summ.read_text())["status"] != "complete":
        continue
    last = sorted((run / "stages").glob("stage_*"))[-1]
    snap = ArchiveSnapshot.load(last / "archive.json", TreeGenotype())
    trees = [snap.best().solution] + [e.solution for e in snap.elites]
    fit = ev.evaluate(trees, arenas).fitness
    row = dict(tag=tag, seed=seed, f_star=float(fit[0].mean()), arch_best=float(fit[1:].mean(axis=1).min()))
    with out.open("a") as f:
        f.write(json.dumps(row) + "\n")
rows = [json.loads(l) for l in out.open()]
by = collections.defaultdict(dict)
for r in rows:
    by[r["tag"]][r["seed"]] = r
print(f"{spec}: median over seeds (p: Mann-Whitney against {base})")
for tag, rs in sorted(by.items()):
    v = list(rs.values())
    line = f"{tag:16s} n={len(v):2d} f*={np.median([r['f_star'] for r in v]):.3f} arch={np.median([r['arch_best'] for r in v]):.3f}"
    if tag != base and base in by:
        b = list(by[base].values())
        p1 = mannwhitneyu([r['f_star'] for r in v], [r['f_star'] for r in b]).pvalue
        p2 = mannwhitneyu([r['arch_best'] for r in v], [r['arch_best'] for r in b]).pvalue
        line += f"  p(f*)={p1:.3f} p(arch)={p2:.3f}"
    print(line)
