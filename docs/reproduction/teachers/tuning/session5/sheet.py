import sys
from pathlib import Path
from currigen.qd import ArchiveSnapshot
from currigen.domains.navigation.sim import Evaluator
from currigen.domains.navigation.arena import resolve_arenas
from currigen.gp import TreeGenotype
from currigen.domains.navigation._plots import behaviour_png
run, out = Path(sys.argv[1]), sys.argv[2]
pat = sys.argv[3].split(",")
arenas=[a for a in resolve_arenas(str(__import__("pathlib").Path(__file__).resolve().parent.parent / "lab_all.txt")) if any(p in a.name for p in pat)]
st=sorted(run.glob("stages/stage_*"))[-1]
snap=ArchiveSnapshot.load(st/"archive.json", TreeGenotype())
b=Evaluator(cache_size=0).evaluate([snap.best().solution], arenas, trajectories=True)
open(out,"wb").write(behaviour_png(arenas,b,[a.name for a in arenas]))
