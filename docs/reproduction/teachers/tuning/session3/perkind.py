"""Lab f of s* and of the archive's best member, per kind of lab arena: RUN_DIR ... (never builtin:test)."""
import sys, numpy as np, collections
from pathlib import Path
from currigen.qd import ArchiveSnapshot
from currigen.domains.navigation.sim import Evaluator
from currigen.domains.navigation.arena import resolve_arenas
from currigen.gp import TreeGenotype
arenas = resolve_arenas(str(Path(__file__).resolve().parent.parent / "lab_all.txt"))
names=[a.name for a in arenas]
def kind(n):
    if n.startswith("lab_"): return n[4:].rsplit("_",1)[0]
    return "foreign" if n.startswith("foreign") else "classic"
ev = Evaluator(cache_size=0)
for d in sys.argv[1:]:
    d=Path(d); st=sorted(d.glob("stages/stage_*"))[-1]
    snap=ArchiveSnapshot.load(st/"archive.json", TreeGenotype())
    el=sorted(snap.elites, key=lambda e: e.objective if hasattr(e,'objective') else 0)
    trees=[snap.best().solution]+[e.solution for e in snap.elites]
    fit=ev.evaluate(trees, arenas).fitness
    kinds=collections.OrderedDict()
    for i,n in enumerate(names): kinds.setdefault(kind(n),[]).append(i)
    best=int(np.argmin(fit[1:].mean(axis=1)))+1
    print(d, "star", round(fit[0].mean(),3), "archbest", round(fit[best].mean(),3))
    print("  ".join(f"{k}:{fit[0][ix].mean():.2f}/{fit[best][ix].mean():.2f}/{fit[1:][:,ix].mean(axis=1).min():.2f}" for k,ix in kinds.items()))
