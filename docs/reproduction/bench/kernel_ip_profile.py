"""An instruction-level profile of the kernel's own code, which perf sees only as ``[JIT]``.

perf cannot name numba's functions, so this script keeps what it needs to do it afterwards.
It runs ``_simulate_program`` once per program (one thread, no prange, so the code that runs
is that function's own compiled library) on the workload of kernel_ab.py for SECONDS seconds,
checks that the outputs equal ``simulate_batch``'s, and writes into OUT_DIR the object file of
that library (``kernel.o``) and the address each of its functions was loaded at. numba's disk
cache is bypassed (a fresh temporary cache), because a library loaded from the cache keeps no
module to look the functions up in. Then ``report`` maps perf's samples to functions and to
instructions, and prints the shares, the hottest 24-instruction windows of
``_simulate_program`` and the call sites in hot code (which libm or NRT function each calls).

    OUT=/tmp/kprof; mkdir -p $OUT
    perf record -e cpu-clock -F 4000 -o $OUT/k.perf -- \\
        python docs/reproduction/bench/kernel_ip_profile.py run $OUT 40
    python docs/reproduction/bench/kernel_ip_profile.py report $OUT

``cpu-clock`` is a timer: its samples land on the instruction after one that stalls, so read
a window, not a single line (this VM exposes no hardware counters). What it showed on
2026-12-22 is in kernel_profile.md.
"""

import collections
import json
import os
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

WINDOW = 24
PROGRAM = "_ZN8currigen3sim9_episodes17_simulate_program"


def _short(name: str) -> str:
    """A mangled numba name without its type suffix."""
    return re.sub(r"B\d+v\d+.*", "", name)


def run(out: Path, seconds: float) -> None:
    os.environ["NUMBA_CACHE_DIR"] = tempfile.mkdtemp()  # before numba is imported
    import numba
    import numpy as np
    from kernel_ab import workload

    from currigen.domains.navigation.sim import _episodes

    numba.set_num_threads(1)

    def by_program(task_ptr, tasks_arena):
        """Runs ``_simulate_program`` per program, with the arguments of ``simulate_batch``."""

        def call(*args):
            code, code_ptr, consts, const_ptr, out_rows, n_rows, n_memo, task_ptr, tasks = args[:9]
            rest = args[9:]
            for p in range(len(code_ptr) - 1):
                _episodes._simulate_program(
                    code, code_ptr[p], code_ptr[p + 1], consts, const_ptr[p], const_ptr[p + 1],
                    n_memo[p], out_rows[p], n_rows[p], tasks, task_ptr[p], task_ptr[p + 1], *rest,
                )  # fmt: skip

        return kernel(call, task_ptr, tasks_arena)

    kernel, layouts = workload()
    task_ptr, tasks_arena = layouts["8 arenas"]
    expected = kernel(_episodes.simulate_batch, task_ptr, tasks_arena)
    got = by_program(task_ptr, tasks_arena)
    assert all(np.array_equal(a, b) for a, b in zip(got, expected, strict=True)), "outputs differ"
    start, calls = time.perf_counter(), 0
    while time.perf_counter() - start < seconds:
        by_program(task_ptr, tasks_arena)
        calls += 1
    (cres,) = _episodes._simulate_program.overloads.values()
    library = cres.library
    addresses = {}
    for fn in library._final_module.functions:  # numba internals: no public API for this
        if not fn.is_declaration:
            addresses[fn.name] = library.get_pointer_to_function(fn.name)
    (out / "kernel.o").write_bytes(library._get_compiled_object())
    (out / "addresses.json").write_text(json.dumps(addresses))
    steps = int(got[5].sum()) * calls
    print(f"{calls} calls, {steps:,} simulated robot-steps", file=sys.stderr)


def _instructions(asm: str) -> list[list]:
    """``[offset, text, relocation target]`` of every instruction of ``_simulate_program``."""
    rows, inside = [], False
    for line in asm.splitlines():
        if re.match(r"^[0-9a-f]+ <", line):
            inside = line.split("<", 1)[1].startswith(PROGRAM)
            continue
        m = re.match(r"^\s*([0-9a-f]+):\s+(.*)$", line)
        if not (inside and m):
            continue
        if m.group(2).startswith("R_X86") and rows:
            rows[-1][2] = m.group(2).split()[1]
        else:
            rows.append([int(m.group(1), 16), m.group(2), None])
    return rows


def report(out: Path) -> None:
    addresses = json.loads((out / "addresses.json").read_text())
    sizes = {}
    nm = subprocess.run(["nm", "-S", "--defined-only", str(out / "kernel.o")],
                        capture_output=True, text=True, check=True).stdout  # fmt: skip
    for line in nm.splitlines():
        parts = line.split()
        if len(parts) == 4:
            sizes[parts[3]] = (int(parts[0], 16), int(parts[1], 16))
    ranges = sorted(
        (a, a + sizes[n][1], n, sizes[n][0]) for n, a in addresses.items() if n in sizes
    )
    script = subprocess.run(["perf", "script", "-i", str(out / "k.perf"), "-F", "ip,dso"],
                            capture_output=True, text=True, check=True).stdout  # fmt: skip
    by_dso, by_function, by_offset = collections.Counter(), collections.Counter(), {}
    for line in script.splitlines():
        ip_text, _, dso = line.strip().partition(" ")
        jit = "perf-" in dso or "[JIT]" in dso
        by_dso["[JIT]" if jit else dso.strip("()").rsplit("/", 1)[-1]] += 1
        if not jit:
            continue
        ip = int(ip_text, 16)
        for lo, hi, name, base in ranges:
            if lo <= ip < hi:
                by_function[name] += 1
                if name.startswith(PROGRAM):
                    by_offset[base + ip - lo] = by_offset.get(base + ip - lo, 0) + 1
                break
        else:
            by_function["(not in the library)"] += 1
    total = sum(by_dso.values())
    print("Samples by shared object:")
    for dso, n in by_dso.most_common(6):
        print(f"  {n / total:6.1%}  {dso}")
    jit_total = sum(by_function.values())
    print("\n[JIT] samples by function:")
    for name, n in by_function.most_common(8):
        print(f"  {n / jit_total:6.1%}  {_short(name)[:70]}")
    asm = subprocess.run(["objdump", "-dr", "--no-show-raw-insn", "-M", "intel",
                          str(out / "kernel.o")], capture_output=True, text=True,
                         check=True).stdout  # fmt: skip
    rows = _instructions(asm)
    own = sum(by_offset.values())
    counts = [by_offset.get(off, 0) for off, _, _ in rows]
    sums = [sum(counts[i : i + WINDOW]) for i in range(len(rows))]
    print(f"\nHottest windows of _simulate_program ({own} samples):")
    shown: list[int] = []
    for i in sorted(range(len(rows)), key=lambda i: -sums[i]):
        if any(abs(i - j) < WINDOW for j in shown):
            continue
        shown.append(i)
        print(f"\n  window at {rows[i][0]:#x}: {sums[i] / own:.1%}")
        for (off, text, _), n in zip(rows[i : i + WINDOW], counts[i : i + WINDOW], strict=True):
            print(f"  {n / own * 100:5.1f} {off:6x}  {text[:72]}")
        if len(shown) == 6:
            break
    print("\nCall sites, by the samples of the 20 instructions around them:")
    target, sites = None, []
    for i, (off, text, reloc) in enumerate(rows):
        target = reloc or target
        if text.startswith("call"):
            sites.append((sum(counts[max(0, i - 10) : i + 10]), off, target or "?"))
    for n, off, name in sorted(sites, reverse=True)[:12]:
        print(f"  {n / own:6.2%}  {off:6x}  {_short(name)[:60]}")


if __name__ == "__main__":
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    if sys.argv[1] == "run":
        run(Path(sys.argv[2]), float(sys.argv[3]))
    else:
        report(Path(sys.argv[2]))
