"""A thin Gymnasium environment over the same numba kernels as the batch simulator.

Observations are the 21 controller inputs (7 normalized readings, their trends, their means),
so an RL agent sees exactly what an evolved tree sees. The action is the steering
``h = tanh(a')`` in ``[-1, 1]``: 0 drives straight, -1 spins left, +1 spins right. The
per-step reward is chosen so that an episode's return is ``-f_single``:
``-(1 - w) d(k) / T`` every step, plus ``-w d(T)`` at the last step.
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from currigen.domains.navigation.sim._config import SimConfig
from currigen.domains.navigation.sim._geometry_pack import pack_arenas
from currigen.domains.navigation.sim._kernels import (
    HISTORY,
    N_READINGS,
    drive,
    observe,
    steering_speeds,
)


class NavigationEnv(gym.Env):
    """Differential-drive navigation in one arena (``currigen/Navigation-v0``).

    Args:
        arena: An object with ``segments``, ``start`` and ``target`` (e.g. ``Arena``), or a
            15x15 grid string; None gives an open arena with the target across it.
        config: Physical and episode parameters.
        render_mode: ``"rgb_array"`` renders the arena and the path so far.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 10}

    def __init__(self, arena: Any = None, config: SimConfig | None = None, render_mode=None):
        if arena is None or isinstance(arena, str):
            from currigen.domains.navigation.arena import parse_grid

            default = "|".join(["e" * 15] * 13 + ["s" + "e" * 13 + "t", "e" * 15])
            arena = parse_grid(arena or default, name="env")
        self.arena = arena
        self.config = config or SimConfig()
        self.render_mode = render_mode
        self._pack = pack_arenas([arena])
        self.observation_space = spaces.Box(-2.0, 2.0, shape=(3 * N_READINGS,), dtype=np.float64)
        self.action_space = spaces.Box(-1.0, 1.0, shape=(1,), dtype=np.float64)
        self._pose = np.zeros(3)
        self._history = np.zeros((HISTORY, N_READINGS))
        self._k = 0
        self._path: list[tuple[float, float]] = []

    def _bounds(self):
        p = self._pack
        return p.hseg, p.h_ptr[0], p.h_ptr[1], p.vseg, p.v_ptr[0], p.v_ptr[1]

    def _observation(self) -> np.ndarray:
        x, y, th = self._pose
        tx, ty = self._pack.targets[0]
        hseg, h0, h1, vseg, v0, v1 = self._bounds()
        o = observe(x, y, th, tx, ty, hseg, h0, h1, vseg, v0, v1, self.config.sensor_range)
        if self._k == 0:
            self._history[:] = o
        else:
            self._history = np.roll(self._history, -1, axis=0)
            self._history[-1] = o
        h = self._history
        mean = h[0].copy()
        for i in range(1, HISTORY):
            mean += h[i]  # oldest first, the kernels' summation order
        return np.concatenate([o, o - h[0], mean / HISTORY])

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        self._pose = np.array([*self._pack.starts[0], 0.0])
        self._k = 0
        self._path = [(self._pose[0], self._pose[1])]
        obs = self._observation()
        return obs, {"distance": self._distance()}

    def _distance(self) -> float:
        return float(np.hypot(*(self._pose[:2] - self._pack.targets[0])))

    def step(self, action):
        cfg = self.config
        h = float(np.clip(np.asarray(action, dtype=np.float64).reshape(-1)[0], -1.0, 1.0))
        if not np.isfinite(h):
            h = 0.0
        left, right = steering_speeds(h, cfg.v_max)
        hseg, h0, h1, vseg, v0, v1 = self._bounds()
        x, y, th, blocked = drive(
            self._pose[0], self._pose[1], self._pose[2], left, right,
            hseg, h0, h1, vseg, v0, v1, cfg.radius,
        )  # fmt: skip
        self._pose = np.array([x, y, th])
        self._k += 1
        self._path.append((x, y))
        d = self._distance()
        reward = -(1.0 - cfg.final_weight) * d / cfg.steps
        truncated = self._k >= cfg.steps
        if truncated:
            reward -= cfg.final_weight * d
        obs = self._observation()
        info = {"distance": d, "collided": bool(blocked), "reached": d < cfg.reach_threshold}
        return obs, float(reward), False, truncated, info

    def render(self):
        if self.render_mode != "rgb_array":
            return None
        import io

        import matplotlib.image as mpimg

        from currigen.domains.navigation.arena import render_arenas

        png = render_arenas([self.arena], trajectories=[np.array(self._path)])
        return (mpimg.imread(io.BytesIO(png), format="png")[..., :3] * 255).astype(np.uint8)


def register() -> None:
    """Registers ``currigen/Navigation-v0`` with Gymnasium (idempotent)."""
    if "currigen/Navigation-v0" not in gym.registry:
        gym.register(id="currigen/Navigation-v0", entry_point=NavigationEnv)
