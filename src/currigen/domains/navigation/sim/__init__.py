"""Simulation of the differential-drive robot in an arena.

The fast path is :func:`evaluate_trees` / :class:`Evaluator`: numba kernels that simulate P
trees x C arenas in one call, in parallel over trees, interpreting each tree once per step for
all of its arenas. :mod:`currigen.domains.navigation.sim._reference` is a plain NumPy
implementation of one
episode, kept as the test oracle. :class:`NavigationEnv` exposes the same physics through the
Gymnasium API (``gymnasium.make("currigen/Navigation-v0", arena=...)``).

The ``jgea`` profile's simulator is :func:`simulate_jgea`: the authors' Java semantics, in
JGEA's coordinates (:class:`JgeaArena`, results in :class:`JgeaEpisodes`), and
:class:`JgeaStepper` for the same episode one step at a time.
"""

from currigen.domains.navigation.sim._config import (
    FINAL_WEIGHT,
    REACH_THRESHOLD,
    SimConfig,
    episode_fitness,
    episode_reached,
)
from currigen.domains.navigation.sim._evaluate import (
    EpisodeBatch,
    Evaluator,
    EvaluatorStats,
    evaluate_trees,
)
from currigen.domains.navigation.sim._geometry_pack import ArenaPack, pack_arenas, split_segments
from currigen.domains.navigation.sim._jgea import JgeaArena, JgeaEpisodes, simulate_jgea
from currigen.domains.navigation.sim._jgea_step import JgeaStepper


def __getattr__(name: str):
    # The environment imports gymnasium, so it loads only when asked for.
    if name in ("NavigationEnv", "register_env"):
        from currigen.domains.navigation.sim import _env

        return _env.NavigationEnv if name == "NavigationEnv" else _env.register
    raise AttributeError(f"module 'currigen.domains.navigation.sim' has no attribute {name!r}")


__all__ = [
    "NavigationEnv",
    "register_env",
    "FINAL_WEIGHT",
    "REACH_THRESHOLD",
    "ArenaPack",
    "EpisodeBatch",
    "Evaluator",
    "EvaluatorStats",
    "JgeaArena",
    "JgeaEpisodes",
    "JgeaStepper",
    "SimConfig",
    "episode_fitness",
    "episode_reached",
    "evaluate_trees",
    "pack_arenas",
    "simulate_jgea",
    "split_segments",
]
