"""Seconds per optimizer episode on this machine, from a short real stage.

The stage is the optimizer's own (MAP-Elites over GP trees on the first expert arenas), so the
figure includes the tree interpreter, the simulator, the cache and the archive. Trees grow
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
CALIBRATION_ARENAS = 2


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
def calibrate(domain: str = "navigation") -> Calibration | None:
    """A quick measurement (a few seconds), or None for a domain the estimate cannot time."""
    if domain != "navigation":
        return None
    from currigen.domains.navigation import train_stage
    from currigen.domains.navigation.arena import load_builtin
    from currigen.domains.navigation.sim import Evaluator

    arenas = load_builtin("expert")[:CALIBRATION_ARENAS]
    train_stage(arenas, evaluations=50, seed=1)  # compiles the kernels; not timed
    evaluator = Evaluator()
    t0 = time.perf_counter()
    train_stage(arenas, evaluations=CALIBRATION_EVALUATIONS, seed=2, evaluator=evaluator)
    seconds = time.perf_counter() - t0
    episodes = CALIBRATION_EVALUATIONS * len(arenas)
    return Calibration(seconds / episodes, episodes, seconds)
