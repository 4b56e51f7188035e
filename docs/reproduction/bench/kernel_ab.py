"""Side-by-side A/B harness for kernel variants (error_model_ab.py, tanh_saturation_ab.py), and
the workload that they and kernel_profile.py run.

Each variant is the committed kernel modules with a text transform applied, loaded as a
separate package, so that all variants run in one process on the same inputs: 100 real
archive trees x the 8 arenas of the paper's appendix run (and x one arena), one thread. It
checks that every variant gives records identical to the first, then prints the median of
interleaved timings (every repeat runs each variant once, in turn).
"""
import importlib, pathlib, subprocess, sys, tempfile, time

import numba
import numpy as np

from currigen.domains.navigation.arena import resolve_arenas
from currigen.domains.navigation.bench import BenchConfig
from currigen.domains.navigation.bench._measure import realistic_trees
from currigen.domains.navigation.sim import SimConfig, pack_arenas
from currigen.domains.navigation.sim._compile import compile_program, pack_programs, prepare_program
from currigen.domains.navigation.sim._geometry_pack import index_segments

SIM = pathlib.Path(__file__).resolve().parents[3] / "src" / "currigen" / "sim"
MODULES = ["_work_queue", "_kernels", "_interpreter", "_episodes"]
_root = []  # the folder of the loaded variants, made on the first load()


def source(name, rev=None):
    """The text of kernel module ``name``: as checked out, or at git revision ``rev``."""
    if rev is None:
        return (SIM / f"{name}.py").read_text()
    path = f"src/currigen/domains/navigation/sim/{name}.py"
    return subprocess.run(["git", "show", f"{rev}:{path}"], cwd=SIM, check=True,
                          capture_output=True, text=True).stdout  # fmt: skip


def edit(text, old, new, where="def _simulate_program"):
    """A variant's text edit: every ``old`` replaced by ``new`` in the kernel module that
    defines ``where`` (other modules pass through), failing if ``old`` is not there."""
    if where not in text:
        return text
    assert old in text, f"the kernel no longer has: {old[:60]!r}"
    return text.replace(old, new)


def load(package, transform, rev=None):
    """The kernel modules (at git revision ``rev``, or as checked out), transformed, as package
    ``package``; prints how many changed."""
    if not _root:
        _root.append(pathlib.Path(tempfile.mkdtemp()))
        sys.path.insert(0, str(_root[0]))
    ROOT = _root[0]
    (ROOT / package).mkdir()
    (ROOT / package / "__init__.py").write_text("")
    changed = 0
    for name in MODULES:
        text = source(name, rev).replace("currigen.domains.navigation.sim._", f"{package}._")
        new = transform(text)
        changed += new != text
        (ROOT / package / f"{name}.py").write_text(new)
    print(f"{package}: {changed} module(s) changed")
    return importlib.import_module(f"{package}._episodes")


def workload():
    """The inputs every kernel script here runs: ``(run, layouts)``.

    ``run(simulate_batch, task_ptr, tasks_arena)`` calls a kernel's ``simulate_batch`` on the
    100 archive trees and returns its outputs (the last one is the steps simulated per task);
    ``layouts`` maps "8 arenas" and "1 arena" to their ``(task_ptr, tasks_arena)``.
    """
    trees = realistic_trees(BenchConfig())
    arenas = resolve_arenas(str(SIM.parents[2] / "campaigns" / "paper-appendix.txt"))
    cfg = SimConfig()
    programs = pack_programs([compile_program(*prepare_program(t.ops, t.vals)) for t in trees])
    pack = pack_arenas(arenas)
    index = index_segments(pack, ray_reach=cfg.sensor_range, disc_reach=cfg.radius)
    n_p, n_a = len(trees), len(arenas)

    def run(simulate_batch, task_ptr, tasks_arena):
        n_t = len(tasks_arena)
        outs = [np.empty(n_t), np.empty(n_t), np.empty(n_t), np.empty(n_t, np.int64),
                np.empty((n_t, 2)), np.empty(n_t, np.int64)]
        simulate_batch(*programs, task_ptr, tasks_arena, *index.kernel_arrays(), pack.starts,
                       pack.targets, cfg.steps, cfg.radius, cfg.v_max, cfg.sensor_range, *outs,
                       False, np.empty((0, cfg.steps + 1, 3)))
        return outs

    layouts = {
        "8 arenas": (np.arange(n_p + 1, dtype=np.int64) * n_a, np.tile(np.arange(n_a), n_p)),
        "1 arena": (np.arange(n_p + 1, dtype=np.int64), np.zeros(n_p, dtype=np.int64)),
    }
    return run, layouts


def compare(variants, repeats, base):
    """Checks identical records, then prints interleaved median timings against ``base``."""
    kernel, layouts = workload()

    def run(module, task_ptr, tasks_arena):
        return kernel(module.simulate_batch, task_ptr, tasks_arena)

    numba.set_num_threads(1)
    for layout, (task_ptr, tasks_arena) in layouts.items():
        records = {name: run(m, task_ptr, tasks_arena) for name, m in variants.items()}
        first = next(iter(records.values()))
        for name, rec in records.items():
            assert all(np.array_equal(a, b) for a, b in zip(rec, first)), f"{name} differs"
        times = {name: [] for name in variants}
        for _ in range(repeats):
            for name, m in variants.items():
                t = time.process_time()
                run(m, task_ptr, tasks_arena)
                times[name].append(time.process_time() - t)
        steps = int(first[5].sum())
        ref = np.median(times[base])
        print(f"{layout}: identical records; {steps:,} simulated robot-steps, median of {repeats}")
        for name, ts in times.items():
            print(f"  {name:30s} {np.median(ts):.4f} s  {np.median(ts) / steps * 1e9:.0f} ns/step"
                  f"  {ref / np.median(ts):.3f}x {base}")
