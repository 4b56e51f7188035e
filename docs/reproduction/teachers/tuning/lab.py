"""Teacher lab: run teacher variants on the tuning sets (never builtin:test)."""
from __future__ import annotations
import argparse, json, os, sys, time, importlib
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
import numpy as np

LAB = Path(__file__).resolve().parent
SETS = str(LAB / "lab_all.txt")
ONE = str(LAB / "lab_one.txt")

def make_teacher(spec: str, seed: int):
    """spec: 'registry:NAME' or 'py:module:factory:json-kwargs'."""
    from currigen.curriculum._seeding import teacher_seed
    from currigen.curriculum import TeacherOptions
    if spec.startswith("py:"):
        _, mod, fac, kw = spec.split(":", 3)
        sys.path.insert(0, str(LAB))
        m = importlib.import_module(mod)
        return getattr(m, fac)(seed=teacher_seed(seed), **json.loads(kw or "{}"))
    from currigen.teachers import make_teacher as mk
    return mk(spec, TeacherOptions(feedback="n", n_stages=8, seed=teacher_seed(seed)))

def one(args):
    spec, seed, evals, stages, tag, top_k = args
    os.environ["NUMBA_NUM_THREADS"] = "1"
    from currigen.curriculum import RunConfig, run_curriculum
    out = LAB / "runs" / tag / f"seed_{seed:02d}"
    cfg = RunConfig(teacher=spec.split(":")[0] if not spec.startswith("py:") else "procedural",
                    feedback="n", stages=stages, evaluations=evals, seed=seed, test_cases=ONE, top_k=top_k)
    t0 = time.perf_counter()
    if (out / "summary.json").exists():
        summ = json.loads((out / "summary.json").read_text())
        if summ["status"] != "complete":
            import shutil; shutil.rmtree(out)
    if not (out / "summary.json").exists():
        if out.exists():
            import shutil; shutil.rmtree(out)
        run_curriculum(cfg, out, teacher=make_teacher(spec, seed))
    wall = time.perf_counter() - t0
    summ = json.loads((out / "summary.json").read_text())
    last = summ["stages"][-1]["metrics"]
    from currigen.qd import ArchiveSnapshot
    from currigen.domains.navigation.sim import Evaluator
    from currigen.domains.navigation.arena import resolve_arenas
    arenas = resolve_arenas(SETS)
    names = [a.name for a in arenas]
    from currigen.gp import TreeGenotype
    snap = ArchiveSnapshot.load(out / "stages" / f"stage_{len(summ['stages']):02d}" / "archive.json", TreeGenotype())
    star = snap.best().solution
    ev = Evaluator(cache_size=0)
    trees = [star] + [e.solution for e in snap.elites]
    fit = ev.evaluate(trees, arenas).fitness
    sfit = fit[0]
    def mean(pred):
        return float(np.mean([f for f, n in zip(sfit, names) if pred(n)]))
    arch_best = float(np.min(fit[1:].mean(axis=1)))
    arch_best_foreign = float(np.min(fit[1:][:, [not n.startswith("lab_") for n in names]].mean(axis=1)))
    best = json.loads((out / "best.json").read_text())
    nodes = int(best["size"])
    return dict(tag=tag, spec=spec, seed=seed, evals=evals, f_train=last["f_train"],
                f_lab=float(sfit.mean()), f_motif=mean(lambda n: n.startswith("lab_")),
                f_foreign=mean(lambda n: not n.startswith("lab_")),
                arch_best=arch_best, arch_foreign=arch_best_foreign, nodes=nodes, wall=wall,
                cases=[s["case_name"] for s in summ["stages"]])

if __name__ == "__main__":
    ap = argparse.ArgumentParser()
    ap.add_argument("--spec", required=True); ap.add_argument("--tag", required=True)
    ap.add_argument("--evals", type=int, default=2000); ap.add_argument("--stages", type=int, default=8)
    ap.add_argument("--seeds", default="1-6"); ap.add_argument("--workers", type=int, default=2); ap.add_argument("--top-k", type=int, default=8)
    a = ap.parse_args()
    lo, hi = map(int, a.seeds.split("-"))
    jobs = [(a.spec, s, a.evals, a.stages, a.tag, a.top_k) for s in range(lo, hi + 1)]
    with ProcessPoolExecutor(a.workers) as ex:
        for r in ex.map(one, jobs):
            with open(LAB / "results.jsonl", "a") as f:
                f.write(json.dumps(r) + "\n")
            print(json.dumps({k: (round(v, 4) if isinstance(v, float) else v) for k, v in r.items() if k != "cases"}), flush=True)
