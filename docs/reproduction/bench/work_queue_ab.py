"""Static prange blocks against the kernel's work queue, side by side in one process.

    python docs/reproduction/bench/work_queue_ab.py     (from the checkout, in its venv)

Records the kernel calls of a short full run (8 x 3,000 evaluations), picks three of them,
and times each with one and two threads: through ``prange`` over the programs (how the kernel
ran before, with ``numba.parallel_chunksize(1)`` around the call) and through the work queue
(``_simulate_batch``). It also prints which thread ran which program under ``prange``:
contiguous halves, so the costliest programs, which the evaluator puts first, all land on one
thread. Both give identical records.
"""

import time

import numba
import numpy as np

import currigen.domains.navigation.sim._evaluate as E
from currigen.domains.navigation.bench import BenchConfig
from currigen.domains.navigation.bench._measure import time_full_run
from currigen.domains.navigation.sim import _episodes as EP


@numba.njit(parallel=True)
def static_blocks(thread_of, *args):
    """The kernel's loop as it was: one prange item per program."""
    (code, code_ptr, consts, const_ptr, out_rows, n_rows, n_memo, task_ptr, tasks_arena,
     bins, box, ray_h, ray_h_ptr, ray_v, ray_v_ptr, hit_h, hit_h_ptr, hit_v, hit_v_ptr,
     starts, targets, steps, radius, v_max, cap,
     out_final, out_mean, out_min, out_coll, out_pos, out_steps, record, out_traj) = args
    for p in numba.prange(code_ptr.shape[0] - 1):
        thread_of[p] = numba.get_thread_id()
        t0, t1 = task_ptr[p], task_ptr[p + 1]
        if t1 > t0:
            EP._simulate_program(
                code, code_ptr[p], code_ptr[p + 1], consts, const_ptr[p], const_ptr[p + 1],
                n_memo[p], out_rows[p], n_rows[p], tasks_arena, t0, t1,
                bins, box, ray_h, ray_h_ptr, ray_v, ray_v_ptr, hit_h, hit_h_ptr, hit_v,
                hit_v_ptr, starts, targets, steps, radius, v_max, cap,
                out_final, out_mean, out_min, out_coll, out_pos, out_steps, record, out_traj)


def main():
    saved = []
    original = E.simulate_batch

    def record(*args):
        saved.append([a.copy() if isinstance(a, np.ndarray) else a for a in args])
        original(*args)

    E.simulate_batch = record
    time_full_run(BenchConfig(stage_evals=3000))
    E.simulate_batch = original
    picks = [saved[len(saved) // 4], saved[len(saved) // 2], saved[-1]]

    def timed(fn, threads):
        numba.set_num_threads(threads)
        with numba.parallel_chunksize(1):
            t = time.perf_counter()
            fn()
            return time.perf_counter() - t

    for i, args in enumerate(picks):
        thread_of = np.zeros(len(args[1]) - 1, dtype=np.int64)
        outs = {}
        runs = {
            "prange": lambda a=args: static_blocks(thread_of, *a),
            "queue": lambda a=args: EP._simulate_batch(numba.get_num_threads(), *a),
        }
        times = {(name, th): [] for name in runs for th in (1, 2)}
        for name, fn in runs.items():
            fn()  # compile
            outs[name] = [a.copy() for a in args[-8:-2]]
        for _ in range(7):
            for name, th in times:
                times[name, th].append(timed(runs[name], th))
        same = all(np.array_equal(a, b) for a, b in zip(outs["prange"], outs["queue"]))
        med = {k: 1e3 * float(np.median(v)) for k, v in times.items()}
        print(f"call {i}: {len(thread_of)} programs, {len(args[8])} episodes; identical: {same}")
        print(f"  prange threads by program: {''.join(map(str, thread_of))}")
        for name in runs:
            one, two = med[name, 1], med[name, 2]
            print(f"  {name:6s} 1 thread {one:6.1f} ms, 2 threads {two:6.1f} ms, {one / two:.2f}x")


if __name__ == "__main__":
    main()
