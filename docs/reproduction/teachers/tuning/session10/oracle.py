"""An upper-bound probe for issue 7 (never reads builtin:test): a teacher that *trains* on every
candidate before it picks one.

At every stage it draws M fresh candidates from the domain's generator (random kinds and
difficulties), runs the real stage (10,000 evaluations, the loop's stage seed, warm-started
from the chosen state) once per candidate, and keeps the candidate whose resulting archive
does best on a validation bag of its own (the generator's validation draw with seed VSEED,
which no lab, foreign or test set comes from):
    score = f(s*; V) + archive-best(V)   (the two measures of the done-when bar; RULE "sum")
    score = archive-best(V)              (RULE "archive": only the measure v2 loses on)
It costs M full stages per stage, far beyond a teacher's 10% budget, so it is not a teacher we
could ship. What it answers: how much better can a curriculum of generator arenas make s* and
the archive, if its designer could see the outcome of each choice on held-out cases?

The chosen bag is written to oracle/TAG/bag_<teacher_seed>.txt, so that lab.py can replay it as
a real run (labt10.replay) and score it like every other lab row.

python oracle.py TAG M SEEDS(a-b) [WORKERS] [RULE]      (RULE: sum, the default, or archive)
"""

from __future__ import annotations

import json
import os
import sys
import tempfile
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

HERE = Path(__file__).resolve().parent
VSEED, NV, TOP = 5150, 48, 64


def one(args):
    try:
        return _one(args)
    except Exception:
        import traceback

        print(f"seed {args[2]} FAILED:\n{traceback.format_exc()}", flush=True)
        return args[2], float("nan")


def _one(args):
    tag, m, seed, rule = args
    os.environ["NUMBA_NUM_THREADS"] = "1"
    import numpy as np

    from currigen.domains.navigation.arena import dump_arenas
    from currigen.curriculum._seeding import stage_seed, teacher_seed
    from currigen.domains.navigation import make_plugin
    from currigen.domains.navigation.sim import Evaluator

    plugin = make_plugin(test_cases=str(HERE / "lab_one.txt"))
    opt, domain = plugin.optimizer, plugin.domain
    val = domain.validation_cases(seed=VSEED, n=NV)
    val_text = {domain.case_text(v) for v in val}
    kinds = domain.case_kinds()
    ev = Evaluator(cache_size=0)
    rng = np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(0x0EAC1E,)))
    bag, state, log = [], None, []
    t0 = time.perf_counter()
    for k in range(1, 9):
        names = [f"s{i}" for i in range(k)]
        best = None
        for c in range(m):
            while True:
                kind = kinds[int(rng.integers(len(kinds)))]
                level = float(rng.uniform(0.15, 0.85))
                cand = domain.generate_case(rng, name=f"s{k - 1}", kind=kind, difficulty=level)
                if domain.case_text(cand) not in val_text:
                    break
            outcome = opt.run_stage(
                bag + [cand],
                case_names=names,
                evaluations=10_000,
                seed=stage_seed(seed, k),
                warm_start=state,
            )
            # Through the saved state, as the loop does (it warm-starts only from load_state),
            # so that replaying the chosen bag reproduces the state that was scored.
            with tempfile.TemporaryDirectory() as tmp:
                opt.save_state(outcome, Path(tmp))
                st = opt.load_state(Path(tmp))
            elites = st.archive.best_k(TOP)
            fit = ev.evaluate([e.solution for e in elites], val).fitness.mean(axis=1)
            score = float(fit.min() if rule == "archive" else fit[0] + fit.min())
            log.append(
                dict(
                    stage=k,
                    cand=c,
                    kind=kind,
                    level=round(level, 3),
                    f_star_val=float(fit[0]),
                    arch_val=float(fit.min()),
                    score=score,
                )
            )
            if best is None or score < best[0]:
                best = (score, cand, st, kind, level)
        _, cand, state, kind, level = best
        bag.append(cand)
        print(
            f"seed {seed} stage {k}: picked {kind} {level:.2f} score {best[0]:.4f} "
            f"({time.perf_counter() - t0:.0f} s)",
            flush=True,
        )
    out = HERE / "oracle" / tag
    out.mkdir(parents=True, exist_ok=True)
    (out / f"bag_{teacher_seed(seed)}.txt").write_text(dump_arenas(bag))
    (out / f"log_{seed:02d}.json").write_text(json.dumps(log, indent=1))
    return seed, time.perf_counter() - t0


if __name__ == "__main__":
    tag, m, seeds = sys.argv[1], int(sys.argv[2]), sys.argv[3]
    workers = int(sys.argv[4]) if len(sys.argv) > 4 else 2
    rule = sys.argv[5] if len(sys.argv) > 5 else "sum"
    if rule not in ("sum", "archive"):
        sys.exit(f"RULE is sum or archive, not {rule!r}")
    lo, hi = map(int, seeds.split("-"))
    with ProcessPoolExecutor(workers) as ex:
        for seed, wall in ex.map(one, [(tag, m, s, rule) for s in range(lo, hi + 1)]):
            print(f"seed {seed} done in {wall:.0f} s", flush=True)
