"""Seconds per optimizer episode on this machine, from a short real stage.

The stage is the domain's own optimizer on the first of the domain's typical cases (for
navigation: MAP-Elites over GP trees on the first expert arenas), so the figure includes the
tree interpreter, the simulator, the cache and the archive. Trees grow
during a long stage, so a 10,000-evaluation stage is slower per episode than this short one:
the wall-time estimate is a lower bound of the optimizer's share. The first, untimed stage
compiles the kernels (numba), which a real run pays once too.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from functools import cache

__all__ = ["Calibration", "calibrate"]

CALIBRATION_EVALUATIONS = 400
CALIBRATION_CASES = 2


@dataclass(frozen=True)
class Calibration:
    """How fast this machine runs episodes.

    Attributes:
        seconds_per_episode: Median-free single measurement (a quick check, not a benchmark).
        episodes: Episodes of the timed stage.
        seconds: Its wall time.
    """

    seconds_per_episode: float
    episodes: int
    seconds: float


@cache
def calibrate(domain: str) -> Calibration | None:
    """A quick measurement (a few seconds) of the domain's own optimizer, or None for a domain
    whose view offers no typical cases to time it on."""
    from currigen.curriculum import case_name
    from currigen.domains import make_plugin

    cases = make_plugin(domain, None, {}).view.typical_cases(CALIBRATION_CASES)
    if not cases:
        return None
    names = [case_name(i) for i in range(len(cases))]

    def stage(evaluations: int, seed: int) -> None:
        # A plug-in of its own per stage, so that no episode of the first sits in a cache.
        optimizer = make_plugin(domain, None, {}).optimizer
        optimizer.run_stage(
            cases, case_names=names, evaluations=evaluations, seed=seed, warm_start=None
        )

    stage(50, 1)  # compiles the kernels; not timed
    t0 = time.perf_counter()
    stage(CALIBRATION_EVALUATIONS, 2)
    seconds = time.perf_counter() - t0
    episodes = CALIBRATION_EVALUATIONS * len(cases)
    return Calibration(seconds / episodes, episodes, seconds)
