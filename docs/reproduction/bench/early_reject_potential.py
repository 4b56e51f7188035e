"""Could a candidate be rejected exactly before its episodes end? Measures the most it could save.

A robot moves at most v_max per step, so after k steps its final distance is at least
d(k) - v_max (600 - k), each later distance likewise, and its final position lies within
v_max (600 - k) of where it is. That bounds the candidate's bag fitness from below and its
descriptors to a box. If every archive cell in the box is occupied by an elite better than the
bound (the archive as it was before the batch: elites only improve within a batch), the
candidate can never enter, and the rest of its steps need not be simulated.

This script runs the expert curriculum for 8 stages, like ``currigen bench --full-run``,
simulates every batch with its trajectories, and counts for each candidate the steps after the
first k at which the bound rejects it (on all its arenas at once, as the kernel runs them).

    python docs/reproduction/bench/early_reject_potential.py [EVALS_PER_STAGE]
"""
import sys, time, numpy as np
from expert_stages import expert_stages
from currigen.domains.navigation._optimizer import NavigationProblem, bag_evaluation
from currigen.domains.navigation.sim import SimConfig

EVALS = int(sys.argv[1]) if len(sys.argv) > 1 else 2000
cfg = SimConfig()
problem = NavigationProblem(None)
T = cfg.steps; v = cfg.v_max * (1 + 1e-9) + 1e-12
j_idx = np.arange(1, T + 1)
tot_steps = 0; saved_steps = 0; n_cand = 0; n_rej = 0; n_ent = 0
for stage_i, bag, st, batches in expert_stages(problem, EVALS):
    targets = np.array([a.target for a in bag])
    arch = st._archive
    lo = np.array([r[0] for r in arch.ranges]); hi = np.array([r[1] for r in arch.ranges]); nb = np.array(arch.bins)
    s_saved = 0; s_tot = 0
    for _sols, batch in batches:
        be = bag_evaluation(batch, bag)
        occ = arch._occupied.reshape(nb); fit = np.where(arch._occupied, arch._fitness, np.inf).reshape(nb)
        traj = batch.trajectories  # (P, C, T+1, 3)
        P, C = batch.shape
        pos = traj[:, :, 1:, :2]                       # positions after steps 1..T
        d = np.hypot(pos[..., 0] - targets[None, :, None, 0], pos[..., 1] - targets[None, :, None, 1])  # (P,C,T)
        csum = np.cumsum(d, axis=2)
        for p in range(P):
            n_cand += 1
            f_true = be.fitness[p].mean()
            if len(arch) == 0:
                s_tot += C * T; continue
            # for each k (steps done, 1..T-1): lower bound of each arena's f_single
            dk = d[p]                               # (C,T)
            rem = T - j_idx                          # steps left after k=j
            lb_final = np.maximum(0.0, dk - v * rem)
            # sum over j>k of max(0, d_k - v (j-k)) = sum_{m=1}^{rem} max(0, dk - v m)
            m_pos = np.minimum(rem, np.floor(dk / v))
            tail = dk * m_pos - v * m_pos * (m_pos + 1) / 2
            lb = 0.9 * lb_final + 0.1 * (csum[p] + tail) / T     # (C,T)
            lbf = lb.mean(axis=0)                                 # (T,)
            # descriptor box at each k
            off = pos[p] - targets[:, None, :]                   # (C,T,2)
            dlo = (off - (v * rem)[None, :, None]).mean(axis=0)  # (T,2)
            dhi = (off + (v * rem)[None, :, None]).mean(axis=0)
            blo = np.clip(np.floor((dlo - lo) / (hi - lo) * nb), 0, nb - 1).astype(int)
            bhi = np.clip(np.floor((dhi - lo) / (hi - lo) * nb), 0, nb - 1).astype(int)
            kreject = T
            cand = np.flatnonzero(lbf > 0)
            for k in cand:
                if lbf[k] <= fit.min():
                    continue
                sub = fit[blo[k, 0]:bhi[k, 0] + 1, blo[k, 1]:bhi[k, 1] + 1]
                if lbf[k] > sub.max():
                    kreject = k + 1; break
            if kreject < T:
                n_rej += 1
                assert f_true > fit.min()
            s_saved += C * (T - kreject); s_tot += C * T
    saved_steps += s_saved; tot_steps += s_tot
    print(f"stage {stage_i}: archive {len(arch)} cells, skippable {s_saved / s_tot:.1%} of steps", flush=True)
print(f"all: {n_rej}/{n_cand} candidates provably rejected early; skippable {saved_steps / tot_steps:.1%} of nominal steps")
