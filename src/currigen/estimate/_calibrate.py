"""Seconds per optimizer episode on this machine, from short real stages.

The stage is the domain's own optimizer on the domain's typical cases (for navigation:
MAP-Elites over GP trees on the first expert arenas), so the figure includes the tree
interpreter, the simulator, the cache and the archive. The first, untimed stage compiles the
kernels (numba), which a real run pays once too; then three timed stages, the median kept
(one stage of a fraction of a second is too noisy on a shared machine).

A single run uses every numba thread, and is timed so, by the clock. A campaign with several
workers runs each run on one thread (``currigen.experiments``), and two runs side by side on
two cores go slower than one alone (they share caches, memory bandwidth and, on many machines,
the two hyperthreads of a core). So ``parallel=n`` times the stages in ``n`` processes at once,
each on one thread, and keeps the CPU seconds each spent: what a campaign's worker spends on a
machine that runs nothing else (another program's load lengthens the wall time, not this).
"""

from __future__ import annotations

import json
import os
import statistics
import time
from collections.abc import Mapping
from dataclasses import dataclass
from functools import cache
from typing import Any

__all__ = ["Calibration", "calibrate", "usable_cpus"]

CALIBRATION_EVALUATIONS = 500
CALIBRATION_CASES = 4
CALIBRATION_REPEATS = 5
#: How long the calibration processes may take to start and measure, seconds.
PARALLEL_TIMEOUT_S = 180.0


@dataclass(frozen=True)
class Calibration:
    """How fast this machine runs episodes.

    Attributes:
        seconds_per_episode: The median timed stage's seconds per episode.
        episodes: Episodes of one timed stage.
        seconds: The median stage's time: wall, or CPU of each of the parallel processes.
        parallel: Stages timed at once (1: this process, every thread; n: n processes on
            one thread each, as n campaign workers run).
    """

    seconds_per_episode: float
    episodes: int
    seconds: float
    parallel: int = 1


def usable_cpus() -> int:
    """The CPUs this process may run on."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not Linux
        return os.cpu_count() or 1


def calibrate(
    domain: str, options: Mapping[str, Any] | None = None, *, parallel: int = 1
) -> Calibration | None:
    """A quick measurement (seconds) of the domain's own optimizer with a run's optimizer
    ``options`` (a profile may run another simulator), or None for a domain whose view offers
    no typical cases to time it on. ``parallel`` > 1 times that many stages at once, in as many
    processes (at most the usable CPUs). Measured once per arguments."""
    parallel = max(1, min(parallel, usable_cpus()))
    return _calibrate(domain, json.dumps(dict(options or {}), sort_keys=True), parallel)


@cache
def _calibrate(domain: str, options_json: str, parallel: int) -> Calibration | None:
    if parallel == 1:
        timed = _timed_stages(domain, options_json, clock=time.perf_counter)
    else:
        timed = _in_parallel(domain, options_json, parallel)
    if timed is None:
        return None
    seconds, episodes = timed
    return Calibration(seconds / episodes, episodes, seconds, parallel)


def _timed_stages(domain: str, options_json: str, *, clock, ready=None) -> tuple[float, int] | None:
    """``(median seconds of a timed stage by clock, its episodes)``; ``ready`` (a barrier)
    makes parallel processes start their timed stages together."""
    from currigen.curriculum import case_name
    from currigen.domains import make_plugin

    options = json.loads(options_json)
    cases = make_plugin(domain, None, options).view.typical_cases(CALIBRATION_CASES)
    if not cases:
        return None
    names = [case_name(i) for i in range(len(cases))]

    def stage(evaluations: int, seed: int) -> None:
        # A plug-in of its own per stage, so that no episode of another sits in a cache.
        optimizer = make_plugin(domain, None, options).optimizer
        optimizer.run_stage(
            cases, case_names=names, evaluations=evaluations, seed=seed, warm_start=None
        )

    stage(50, 1)  # compiles the kernels (or loads them from the cache); not timed
    if ready is not None:
        ready.wait(PARALLEL_TIMEOUT_S)
    times = []
    for repeat in range(CALIBRATION_REPEATS):
        t0 = clock()
        stage(CALIBRATION_EVALUATIONS, 2 + repeat)
        times.append(clock() - t0)
    return statistics.median(times), CALIBRATION_EVALUATIONS * len(cases)


def _worker(domain: str, options_json: str, ready, results) -> None:
    """One calibration process: one numba thread, as a campaign worker runs."""
    try:
        import numba

        numba.set_num_threads(1)
        results.put(_timed_stages(domain, options_json, clock=time.process_time, ready=ready))
    except BaseException as exc:  # the parent falls back; a child must never hang it
        results.put(repr(exc))


def _in_parallel(domain: str, options_json: str, n: int) -> tuple[float, int] | None:
    """The stages timed in ``n`` processes at once (spawned: numba is not fork-safe); one
    process on one thread if they cannot start."""
    import multiprocessing
    import queue

    context = multiprocessing.get_context("spawn")
    ready, results = context.Barrier(n), context.Queue()
    workers = [
        context.Process(target=_worker, args=(domain, options_json, ready, results), daemon=True)
        for _ in range(n)
    ]
    for w in workers:
        w.start()
    found = []
    try:
        for _ in workers:
            found.append(results.get(timeout=PARALLEL_TIMEOUT_S))
    except queue.Empty:
        pass
    finally:
        for w in workers:
            w.join(5)
            if w.is_alive():
                w.terminate()
    timed = [f for f in found if isinstance(f, tuple)]
    if len(timed) < n:
        return _timed_stages(domain, options_json, clock=time.process_time)
    return statistics.median(t for t, _ in timed), timed[0][1]
