"""Seconds per optimizer episode on this machine, from a short real stage.

The stage is the domain's own optimizer on the first of the domain's typical cases (for
navigation: MAP-Elites over GP trees on the first expert arenas), so the figure includes the
tree interpreter, the simulator, the cache and the archive. Trees grow
during a long stage, so a 10,000-evaluation stage is slower per episode than this short one:
the wall-time estimate is a lower bound of the optimizer's share. The first, untimed stage
compiles the kernels (numba), which a real run pays once too.
"""

from __future__ import annotations

import json
import time
from collections.abc import Mapping
from dataclasses import dataclass
from functools import cache
from typing import Any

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


def calibrate(domain: str, options: Mapping[str, Any] | None = None) -> Calibration | None:
    """A quick measurement (a few seconds) of the domain's own optimizer with a run's
    optimizer ``options`` (a profile may run another simulator), or None for a domain whose
    view offers no typical cases to time it on. Measured once per domain and options."""
    return _calibrate(domain, json.dumps(dict(options or {}), sort_keys=True))


@cache
def _calibrate(domain: str, options_json: str) -> Calibration | None:
    from currigen.curriculum import case_name
    from currigen.domains import make_plugin

    options = json.loads(options_json)
    cases = make_plugin(domain, None, options).view.typical_cases(CALIBRATION_CASES)
    if not cases:
        return None
    names = [case_name(i) for i in range(len(cases))]

    def stage(evaluations: int, seed: int) -> None:
        # A plug-in of its own per stage, so that no episode of the first sits in a cache.
        optimizer = make_plugin(domain, None, options).optimizer
        optimizer.run_stage(
            cases, case_names=names, evaluations=evaluations, seed=seed, warm_start=None
        )

    stage(50, 1)  # compiles the kernels; not timed
    t0 = time.perf_counter()
    stage(CALIBRATION_EVALUATIONS, 2)
    seconds = time.perf_counter() - t0
    episodes = CALIBRATION_EVALUATIONS * len(cases)
    return Calibration(seconds / episodes, episodes, seconds)
