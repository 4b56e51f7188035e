"""Gymnasium registration: importing this module registers ``currigen/Navigation-v0``.

Example::

    import gymnasium as gym
    env = gym.make("currigen.domains.navigation.envs:currigen/Navigation-v0", arena=my_arena)
"""

from currigen.domains.navigation.sim._env import NavigationEnv, register

register()

__all__ = ["NavigationEnv"]
