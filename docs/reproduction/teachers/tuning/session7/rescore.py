"""Score the final s* and archive of every lab run on another arena file (never builtin:test).

python rescore.py lab_foreign2.txt  ->  rescore_<file stem>.jsonl, one line per run not yet
scored (table.py makes the table from it).
"""
import json, sys
from pathlib import Path
from currigen.domains.navigation.arena import resolve_arenas
from currigen.gp import TreeGenotype
from currigen.qd import ArchiveSnapshot
from currigen.domains.navigation.sim import Evaluator

HERE = Path(__file__).resolve().parent
spec = sys.argv[1]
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
