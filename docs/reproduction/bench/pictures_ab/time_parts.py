"""Wall time of the picture and assessment calls inside one real run.

    NUMBA_NUM_THREADS=1 python time_parts.py run --teacher expert --out /tmp/r --seed 1

passes its arguments to the `currigen` command and prints the seconds spent in each wrapped call
(run on e6af62a, before campaign runs stopped drawing pictures: optimizer 59.7 s, progression
1.8 s, behaviour sheets 2.0 s, assess 3.6 s with its test sheet, all render_behaviour calls
5.0 s, of 69.5 s in all; see README.md)."""
import sys, time, collections, functools
from currigen.qd import _optimizer as qo, _assessor as qa
from currigen.domains.navigation import _optimizer as no
T = collections.defaultdict(float)
def wrap(cls, name, tag):
    f = getattr(cls, name)
    @functools.wraps(f)
    def g(*a, **k):
        t = time.perf_counter()
        try:
            return f(*a, **k)
        finally:
            T[tag] += time.perf_counter() - t
    setattr(cls, name, g)
wrap(qo.MapElitesOptimizer, "render_progression", "progression")
wrap(qo.MapElitesOptimizer, "render_behaviour", "behaviour")
wrap(qa.MapElitesAssessor, "assess", "assess (incl. test sheet)")
wrap(no.NavigationProblem, "render_behaviour", "all render_behaviour (behaviour+test sheet)")
wrap(qo.MapElitesOptimizer, "run_stage", "optimizer run_stage")
from currigen.cli.main import cli as main
t0 = time.perf_counter()
try:
    main(sys.argv[1:], standalone_mode=False)
finally:
    print({k: round(v, 2) for k, v in T.items()}, "total", round(time.perf_counter() - t0, 1), file=sys.stderr)
