"""A steady kernel workload for a sampling profiler: where does a robot-step's time go?

Runs the batch kernel (one thread) on 100 real archive trees x the 8 arenas of the paper's
appendix run over and over for SECONDS seconds, after the setup. Profile it with perf, which
needs no symbols for the math library's functions (numba's own code shows up as ``[JIT]``):

    perf record -e cycles:u -F 2000 -o kernel.perf python docs/reproduction/bench/kernel_profile.py 60
    perf report -i kernel.perf --sort dso --stdio
    perf report -i kernel.perf --dso libm.so.6 --sort sym --stdio

The setup (building the trees runs MAP-Elites, with the kernel) lands in the same profile;
``kernel_profile.md`` therefore compares the math library's samples with ``[JIT]``'s only.
"""
import sys, time

import numba
import numpy as np

from currigen.arena import resolve_arenas
from currigen.bench import BenchConfig
from currigen.bench._measure import realistic_trees
from currigen.sim import SimConfig, pack_arenas
from currigen.sim._compile import compile_program, pack_programs, prepare_program
from currigen.sim._episodes import simulate_batch
from currigen.sim._geometry_pack import index_segments

seconds = float(sys.argv[1]) if len(sys.argv) > 1 else 60.0
trees = realistic_trees(BenchConfig())
arenas = resolve_arenas("campaigns/paper-appendix.txt")
cfg = SimConfig()
programs = pack_programs([compile_program(*prepare_program(t.ops, t.vals)) for t in trees])
pack = pack_arenas(arenas)
index = index_segments(pack, ray_reach=cfg.sensor_range, disc_reach=cfg.radius)
n_p, n_a = len(trees), len(arenas)
task_ptr = np.arange(n_p + 1, dtype=np.int64) * n_a
tasks_arena = np.tile(np.arange(n_a, dtype=np.int64), n_p)
n_t = n_p * n_a
outs = [np.empty(n_t), np.empty(n_t), np.empty(n_t), np.empty(n_t, np.int64),
        np.empty((n_t, 2)), np.empty(n_t, np.int64)]
numba.set_num_threads(1)
start, calls = time.perf_counter(), 0
while time.perf_counter() - start < seconds:
    simulate_batch(*programs, task_ptr, tasks_arena, *index.kernel_arrays(), pack.starts,
                   pack.targets, cfg.steps, cfg.radius, cfg.v_max, cfg.sensor_range, *outs,
                   False, np.empty((0, cfg.steps + 1, 3)))
    calls += 1
steps = int(outs[5].sum()) * calls
print(f"{calls} kernel calls, {steps:,} simulated robot-steps, "
      f"{(time.perf_counter() - start) / steps * 1e9:.0f} ns/step")
