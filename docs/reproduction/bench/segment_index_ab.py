"""The segment index, side by side in one process: the batch kernel on 100 real archive trees x
the 8 arenas of the paper's appendix run, one thread, with lists of every segment (the old
behaviour, plus the bin lookup) and with 4, 8 and 16 bins per side. Checks that all give
identical records, then prints the median of 15 interleaved timings of each.

    python docs/reproduction/bench/segment_index_ab.py     (from the checkout, in its venv)
"""
import time, numpy as np, numba
from currigen.domains.navigation.bench import BenchConfig
from currigen.domains.navigation.bench._measure import realistic_trees
from currigen.domains.navigation.sim import SimConfig, pack_arenas
from currigen.domains.navigation.sim._geometry_pack import index_segments
from currigen.domains.navigation.sim._compile import compile_program, pack_programs, prepare_program
from currigen.domains.navigation.sim._episodes import simulate_batch
from currigen.domains.navigation.arena import resolve_arenas
trees = realistic_trees(BenchConfig())
arenas = resolve_arenas("campaigns/paper-appendix.txt")
cfg = SimConfig()
programs = pack_programs([compile_program(*prepare_program(t.ops, t.vals)) for t in trees])
pack = pack_arenas(arenas)
n_p, n_a = len(trees), len(arenas)
task_ptr = np.arange(n_p + 1, dtype=np.int64) * n_a
tasks_arena = np.tile(np.arange(n_a, dtype=np.int64), n_p)
n_t = n_p * n_a
variants = {
  "all (old)": index_segments(pack, ray_reach=1e9, disc_reach=1e9, bins=1),
  "bins4": index_segments(pack, ray_reach=cfg.sensor_range, disc_reach=cfg.radius, bins=4),
  "bins8": index_segments(pack, ray_reach=cfg.sensor_range, disc_reach=cfg.radius, bins=8),
  "bins16": index_segments(pack, ray_reach=cfg.sensor_range, disc_reach=cfg.radius, bins=16),
}
def run(ix):
    outs = [np.empty(n_t), np.empty(n_t), np.empty(n_t), np.empty(n_t, np.int64), np.empty((n_t, 2)), np.empty(n_t, np.int64)]
    traj = np.empty((0, cfg.steps + 1, 3))
    simulate_batch(*programs, task_ptr, tasks_arena, *ix.kernel_arrays(), pack.starts, pack.targets, cfg.steps, cfg.radius, cfg.v_max, cfg.sensor_range, *outs, False, traj)
    return outs
numba.set_num_threads(1)
ref = run(variants["all (old)"])
for name, ix in variants.items():
    o = run(ix)
    assert all(np.array_equal(a, b) for a, b in zip(o, ref)), name
times = {k: [] for k in variants}
for rep in range(15):
    for name, ix in variants.items():
        t = time.process_time(); run(ix); times[name].append(time.process_time() - t)
steps = int(ref[5].sum())
for name, ts in times.items():
    print(f"{name:10s} median {np.median(ts):.3f} s  ns/step {np.median(ts)/steps*1e9:.0f}")
# mean list lengths
for name, ix in variants.items():
    print(name, "mean ray list", round(np.mean(np.diff(ix.ray_h_ptr)) + np.mean(np.diff(ix.ray_v_ptr)), 2), "hit list", round(np.mean(np.diff(ix.hit_h_ptr)) + np.mean(np.diff(ix.hit_v_ptr)), 2))
