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

from currigen.domains.navigation.sim._episodes import simulate_batch
from kernel_ab import workload

seconds = float(sys.argv[1]) if len(sys.argv) > 1 else 60.0
run, layouts = workload()
task_ptr, tasks_arena = layouts["8 arenas"]
numba.set_num_threads(1)
start, calls = time.perf_counter(), 0
while time.perf_counter() - start < seconds:
    outs = run(simulate_batch, task_ptr, tasks_arena)
    calls += 1
steps = int(outs[5].sum()) * calls
print(f"{calls} kernel calls, {steps:,} simulated robot-steps, "
      f"{(time.perf_counter() - start) / steps * 1e9:.0f} ns/step")
