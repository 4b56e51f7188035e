"""The kernel without per-step reference counts, side by side with the kernel before it.

numba keeps a reference count (an ``NRT_incref`` call now, an ``NRT_decref`` at each exit) on
every array passed into an inlined function whose loops exit early: the exact-repeat check
(``ring`` and ``match``) and the collision test (``hit_v``) paid two to three of those calls a
robot-step, 6.9% of the kernel's own samples (kernel_ip_profile.py, kernel_profile.md). The
thirteenth session's kernel writes both in the batch kernel's own loop, over its own arrays,
and shares only the scalar per-row test (``_near_segment``) with ``_collides``. This script
loads the kernel at REV (default ``f82f1a7``, the commit before that change) and as checked
out, checks identical records and times them interleaved (kernel_ab.py).

    python docs/reproduction/bench/refcount_ab.py [REPEATS] [REV]   (from the checkout, in its venv)

Measured 2026-12-22 (thirteenth session), 20 interleaved repeats, identical records: 8 arenas
232 against 245 ns per step (1.057x), one arena 270 against 281 ns (1.039x). The generated code
keeps one reference count in the step loop, down from four, and that one sits on a path taken
once an episode.
"""

import sys

from kernel_ab import compare, load

repeats = int(sys.argv[1]) if len(sys.argv) > 1 else 20
rev = sys.argv[2] if len(sys.argv) > 2 else "f82f1a7"
variants = {
    f"before ({rev})": load("rc_before", lambda t: t, rev),
    "checked out": load("rc_now", lambda t: t),
}
compare(variants, repeats, f"before ({rev})")
