"""Where a `currigen run` on the paper's appendix curriculum spends time outside the optimizer.

    python docs/reproduction/bench/run_parts.py     (from the checkout, in its venv)

Times the stage pictures and the per-stage test assessment by wrapping them, in one run of
seed 1 (8 x 10,000, feedback npb), and prints the sums in seconds.
"""
import time, json, collections
from pathlib import Path
import shutil
acc = collections.defaultdict(float)
def wrap(obj, name, key):
    f = getattr(obj, name)
    def g(*a, **k):
        t = time.perf_counter(); r = f(*a, **k); acc[key] += time.perf_counter() - t; return r
    setattr(obj, name, g)
from currigen.domains.navigation import _optimizer as O, _plots as P
from currigen.domains.navigation.arena import _render as R
import currigen.qd._assessor as A
cls = [v for v in vars(O).values() if isinstance(v, type) and hasattr(v, "render_behaviour")][0]
wrap(cls, "render_progression", "render_progression")
wrap(cls, "render_behaviour", "render_behaviour(sim+png)")
wrap(P, "behaviour_png", "behaviour_png(png only)")
wrap(A.MapElitesAssessor, "assess", "assess(all)")
from currigen.curriculum import RunConfig, run_curriculum
out = Path("runs/appendix-parts"); shutil.rmtree(out, ignore_errors=True)
t = time.perf_counter()
run_curriculum(RunConfig(teacher="file:/work/main/campaigns/paper-appendix.txt", feedback="npb", stages=8, evaluations=10000, seed=1), out)
print(json.dumps({"wall": time.perf_counter() - t, **acc}, indent=0))
