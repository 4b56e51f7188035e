"""The kernel without per-step reference counts, side by side with the kernel before it.

numba kept a reference count (an ``NRT_incref`` call, an ``NRT_decref`` at each exit) on arrays
passed into two inlined functions: the exact-repeat check (``ring`` and ``match``) and the
collision test (``hit_v``, while it returned from inside its loops). That was two to three of
those calls a robot-step, 6.9% of the kernel's own samples (kernel_ip_profile.py,
kernel_profile.md). The thirteenth session's kernel writes the exact-repeat check in the step
loop, and ``_collides`` ends its loops on their condition, which the pruning handles. This script
loads the kernel at REV (default ``f82f1a7``, the commit before that change) and as checked
out, checks identical records and times them interleaved (kernel_ab.py).

    python docs/reproduction/bench/refcount_ab.py [REPEATS] [REV]   (from the checkout, in its venv)

Measured 2026-12-22 (thirteenth session), 20 interleaved repeats, identical records: 8 arenas
232 against 245 ns per step (1.057x), one arena 270 against 281 ns (1.039x), with the first form
of the change (the collision loops copied into the kernel). After the review mend (``_collides``
with ``while`` loops, called again), 16 repeats against the same REV, which by then also
included the unsigned ray indices (unsigned_index_ab.py): 227 against 244 ns (1.074x) and 263
against 279 ns (1.058x). The generated code keeps one reference count in the step loop, down
from four, on a path taken once an episode.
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
