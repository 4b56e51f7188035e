"""Whether numba's on-disk cache already holds the simulator's kernels.

The first run after installing (or after the kernels' source changed) compiles them, about a
minute on the project's 2-core machine, inside its first stage; later runs load them
from ``__pycache__`` in a few seconds. Progress lines say so instead of letting that stage look
like the pace of the run (issue 28).
"""

from __future__ import annotations

#: Seconds the first stage of a first run spends compiling, on the project's 2-core machine:
#: the first stage of `currigen run` took 32 s (expert teacher, load 3), 80 s (issue 28) and
#: 100 s (procedural, load 7), against 1-10 s with the cache.
FIRST_COMPILE_S = 60.0


def kernels_cached(profile: str = "paper") -> bool | None:
    """Whether the cache holds the profile's episode kernel for the current source; None when
    it cannot tell (numba disabled, or a numba that keeps its cache differently)."""
    try:
        if profile == "jgea":
            from currigen.domains.navigation.sim._jgea_episodes import simulate_tasks as kernel
        else:
            from currigen.domains.navigation.sim._episodes import _simulate_batch as kernel
        # numba's own check: an index for another version of the source reads as empty.
        return bool(kernel._cache._cache_file._load_index())
    except Exception:  # private numba API; any change means "unknown", never a failed run
        return None


def pending_compilation_s(profile: str = "paper") -> float | None:
    """About how long the first stage will spend compiling, or None when nothing is pending."""
    return FIRST_COMPILE_S if kernels_cached(profile) is False else None
