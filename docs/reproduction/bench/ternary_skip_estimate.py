"""How many tree instructions skipping the untaken side of a ternary could save (an estimate).

    python docs/reproduction/bench/ternary_skip_estimate.py RUN_DIR [RUN_DIR ...]

For every third elite of each run's final archive, records its inputs on the run's training
arenas (through the kernel), evaluates every ternary's condition on them with NumPy, and
counts the instructions of a then- or else-side that no arena needs at a step: with all
arenas of the bag simulated together (how the kernel runs them) and with the first arena
alone. The sixth session ran it on two lab runs (8 x 10,000): 5.8% and 33%.
"""
import sys, glob, json, numpy as np
from currigen.qd import ArchiveSnapshot
from currigen.gp import TreeGenotype
from currigen.gp._opcodes import ARITY, IF, CONST, VAR, ADD, SUB, MUL, DIV, LOG, MAX, MIN, TANH, GT, LT
from currigen.domains.navigation.sim._compile import prepare_program
from currigen.domains.navigation.sim._single import kernel_episode
from currigen.domains.navigation.arena import parse_grid

def ev(ops, vals, X):
    n = len(ops); end = np.zeros(n, int); out = [None]*n
    for i in range(n-1, -1, -1):
        o = ops[i]
        if o == CONST: out[i] = np.full(X.shape[:-1], vals[i]); end[i] = i+1; continue
        if o == VAR: out[i] = X[..., int(vals[i])]; end[i] = i+1; continue
        ch = []; j = i+1
        for _ in range(ARITY[o]): ch.append(j); j = end[j]
        end[i] = j; a = [out[c] for c in ch]
        with np.errstate(all="ignore"):
            if o == ADD: r = a[0]+a[1]
            elif o == SUB: r = a[0]-a[1]
            elif o == MUL: r = a[0]*a[1]
            elif o == DIV: r = np.where(a[1] == 0, 1.0, a[0]/np.where(a[1]==0, 1, a[1]))
            elif o == LOG: r = np.where(a[0] > 0, np.log(np.where(a[0] > 0, a[0], 1)), 0.0)
            elif o == MAX: r = np.maximum(a[0], a[1])
            elif o == MIN: r = np.minimum(a[0], a[1])
            elif o == TANH: r = np.tanh(a[0])
            elif o == GT: r = np.sign(a[0]-a[1])
            elif o == LT: r = np.sign(a[1]-a[0])
            else: r = np.where(a[0] > 0, a[1], a[2])
        out[i] = r
    return out, end

tot_inst = tot_skip8 = tot_skip1 = 0.0
for d in sys.argv[1:]:
    summ = json.load(open(d + "/summary.json"))
    arenas = [parse_grid(s["case"]) for s in summ["stages"]]
    snap = ArchiveSnapshot.load(sorted(glob.glob(d + "/stages/stage_*"))[-1] + "/archive.json", TreeGenotype())
    for e in snap.elites[::3]:
        ops, vals = prepare_program(e.solution.ops, e.solution.vals)
        X = np.stack([kernel_episode(ops, vals, a.segments, a.start, a.target, record_inputs=True).inputs for a in arenas], axis=1)  # (600, 8, 21)
        out, end = ev(ops, vals, X)
        n = len(ops); internal = np.array([o < CONST for o in ops])
        for mode in (8, 1):
            skipped = np.zeros((n,) + X.shape[:1], bool)  # per node per step (all columns agree)
            for i in range(n):
                if ops[i] != IF: continue
                c1 = i+1; c2 = end[c1]; c3 = end[c2]
                cond = out[c1] > 0  # (600, 8)
                if mode == 1: cond = cond[:, :1]
                all_t = cond.all(axis=1); none_t = (~cond).all(axis=1)
                live = ~skipped[i]
                skipped[c3:end[i]] |= (all_t & live)[None, :]
                skipped[c2:c3] |= (none_t & live)[None, :]
            s = (skipped & internal[:, None]).sum()
            if mode == 8: tot_skip8 += s
            else: tot_skip1 += s
        tot_inst += internal.sum() * X.shape[0]
print(f"instructions skippable: all arenas together {tot_skip8/tot_inst:.3f}, one arena {tot_skip1/tot_inst:.3f}")
