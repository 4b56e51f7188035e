"""The Gymnasium environment passes the checker and matches the batch simulator."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
from gymnasium.utils.env_checker import check_env

import currigen.domains.navigation.envs  # noqa: F401  (registers currigen/Navigation-v0)
from currigen.domains.navigation.arena import load_builtin
from currigen.domains.navigation.sim import NavigationEnv, evaluate_trees
from currigen.gp import Tree


def test_every_built_in_test_arena_passes_the_gymnasium_env_checker():
    for arena in load_builtin("test"):
        check_env(NavigationEnv(arena), skip_render_check=True)


def test_make_builds_the_environment_from_an_arena():
    arena = load_builtin("classic")[0]
    env = gym.make("currigen/Navigation-v0", arena=arena)
    obs, info = env.reset(seed=0)
    assert obs.shape == (21,) and "distance" in info


def test_driving_straight_in_the_env_matches_the_batch_kernel_and_returns_minus_f_single():
    arena = load_builtin("expert")[0]
    straight = Tree(np.array([11], np.int8), np.array([0.0]))  # a' = 0 drives straight
    batch = evaluate_trees([straight], [arena])
    env = NavigationEnv(arena)
    env.reset(seed=0)
    total = 0.0
    truncated = False
    while not truncated:
        _, reward, terminated, truncated, info = env.step(np.array([0.0]))
        total += reward
        assert not terminated
    assert info["distance"] == batch.final_distance[0, 0]
    assert total == np.float64(-batch.fitness[0, 0]) or abs(total + batch.fitness[0, 0]) < 1e-12
