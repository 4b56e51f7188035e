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

RESULTS_PLACEHOLDER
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
