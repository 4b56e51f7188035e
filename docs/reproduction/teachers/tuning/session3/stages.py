"""Lab f of s* after every stage, and the teacher's validation-bag f (never builtin:test)."""
import sys, json, numpy as np
from pathlib import Path
from currigen.qd import ArchiveSnapshot
from currigen.domains.navigation.sim import Evaluator
from currigen.domains.navigation.arena import resolve_arenas
from currigen.gp import TreeGenotype
from currigen.domains.navigation import NavigationDomain
from currigen.curriculum._seeding import teacher_seed
arenas = resolve_arenas(str(Path(__file__).resolve().parent.parent / "lab_all.txt"))
ev = Evaluator(cache_size=0)
for d in map(Path, sys.argv[1:]):
    cfg = json.loads((d / "config.json").read_text())
    seed = cfg.get("seed") if "seed" in cfg else cfg["config"]["seed"]
    ts = teacher_seed(seed)
    ss = np.random.SeedSequence(ts, spawn_key=(0x5A1,))
    val = NavigationDomain().validation_cases(seed=int(ss.generate_state(1)[0]), n=24)
    row_l, row_v = [], []
    for st in sorted(d.glob("stages/stage_*")):
        snap = ArchiveSnapshot.load(st / "archive.json", TreeGenotype())
        star = snap.best().solution
        fl = ev.evaluate([star], arenas).fitness[0].mean()
        fv = ev.evaluate([star], val).fitness[0].mean()
        row_l.append(fl); row_v.append(fv)
    print(d, "lab:", " ".join(f"{x:.3f}" for x in row_l), "| val:", " ".join(f"{x:.3f}" for x in row_v))
