"""A thin Gymnasium environment over the same numba kernels as the batch simulator.

Observations are the 21 controller inputs (7 normalized readings, their trends, their means),
so an RL agent sees exactly what an evolved tree sees. The action is the steering
``h = tanh(a')`` in ``[-1, 1]``: 0 drives straight, -1 spins left, +1 spins right. The
per-step reward is chosen so that an episode's return is ``-f_single``:
``-(1 - w) d(k) / T`` every step, plus ``-w d(T)`` at the last step.

``profile="jgea"`` (or ``"jgea-jan29"``: the operators are the policy's business, not the
environment's) runs the authors' simulator instead (``JgeaStepper``): the observation is
JGEA's 21 inputs in JGEA's order, the first step does not move, NaN steering stops the robot,
and the return is ``-(0.1 mean d + 0.9 d(600))`` over JGEA's 600 states. The arena is read in
JGEA's frame at ``cell_size`` metres a grid cell.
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
        config: Physical and episode parameters (of the ``paper`` profile).
        render_mode: ``"rgb_array"`` renders the arena and the path so far.
        profile: ``paper`` (default), ``jgea`` or ``jgea-jan29``.
        cell_size: A grid's cell side under the jgea profiles, metres.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 10}

    def __init__(
        self,
        arena: Any = None,
        config: SimConfig | None = None,
        render_mode=None,
        profile: str = "paper",
        cell_size: float = 0.1,
    ):
        from currigen.domains.navigation._profile import profile_named

        if arena is None or isinstance(arena, str):
            from currigen.domains.navigation.arena import parse_grid

            default = "|".join(["e" * 15] * 13 + ["s" + "e" * 13 + "t", "e" * 15])
            arena = parse_grid(arena or default, name="env")
        self.arena = arena
        self.config = config or SimConfig()
        self.render_mode = render_mode
        self.profile = profile_named(profile).name
        self._jgea = None
        if profile_named(profile).is_jgea:
            from currigen.domains.navigation._jgea_batch import JgeaEvaluator
            from currigen.domains.navigation.sim._jgea import JgeaArena
            from currigen.domains.navigation.sim._jgea_step import JgeaStepper

            if not isinstance(arena, JgeaArena):
                arena = JgeaEvaluator(cell_size=cell_size).geometry(arena)
            self._jgea = JgeaStepper(arena)
            # Readings and means lie in [-1, 1]; a trend is at most 2 over the 0.1 s of a step.
            self.observation_space = spaces.Box(-20.0, 20.0, shape=(21,), dtype=np.float64)
            self.action_space = spaces.Box(-1.0, 1.0, shape=(1,), dtype=np.float64)
            self._path: list[tuple[float, float]] = []
            return
        self._pack = pack_arenas([arena])
        self.observation_space = spaces.Box(-2.0, 2.0, shape=(3 * N_READINGS,), dtype=np.float64)
        self.action_space = spaces.Box(-1.0, 1.0, shape=(1,), dtype=np.float64)
        self._pose = np.zeros(3)
        self._history = np.zeros((HISTORY, N_READINGS))
        self._k = 0
        self._path: list[tuple[float, float]] = []

    def _observation(self) -> np.ndarray:
        x, y, th = self._pose
        tx, ty = self._pack.targets[0]
        o = observe(x, y, th, tx, ty, self._pack.walls(0), self.config.sensor_range)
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
        if self._jgea is not None:
            obs = self._jgea.reset()
            self._path = [self._jgea.pose[:2]]
            (x, y, _), (tx, ty) = self._jgea.pose, self._jgea.arena.target
            return obs, {"distance": float(np.hypot(x - tx, y - ty))}
        self._pose = np.array([*self._pack.starts[0], 0.0])
        self._k = 0
        self._path = [(self._pose[0], self._pose[1])]
        obs = self._observation()
        return obs, {"distance": self._distance()}

    def _distance(self) -> float:
        return float(np.hypot(*(self._pose[:2] - self._pack.targets[0])))

    def _jgea_step(self, action):
        stepper = self._jgea
        h = float(np.clip(np.asarray(action, dtype=np.float64).reshape(-1)[0], -1.0, 1.0))
        obs = stepper.step_steering(h)
        self._path.append(stepper.pose[:2])
        d = stepper.distances[-1]
        reward = -0.1 * d / 600  # the mean of JGEA's fitness is over its 600 states
        if stepper.done:
            reward -= 0.9 * d
        info = {
            "distance": d,
            "collided": stepper.blocked,
            "reached": d < self.config.reach_threshold,
        }
        return obs, float(reward), False, stepper.done, info

    def step(self, action):
        if self._jgea is not None:
            return self._jgea_step(action)
        cfg = self.config
        h = float(np.clip(np.asarray(action, dtype=np.float64).reshape(-1)[0], -1.0, 1.0))
        if not np.isfinite(h):
            h = 0.0
        left, right = steering_speeds(h, cfg.v_max)
        x, y, th = self._pose
        x, y, th, blocked = drive(x, y, th, left, right, self._pack.walls(0), cfg.radius)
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

        path = np.array(self._path)
        if self._jgea is not None and not hasattr(self.arena, "extent"):
            return None  # a bare JgeaArena has no drawing
        if self._jgea is not None:  # the path is in JGEA's frame: draw it in the arena's
            from currigen.domains.navigation._jgea_batch import to_arena_frame

            width, height = self.arena.extent
            extent = self._jgea.arena.extent
            scale = np.array([width / extent[0], height / extent[1], height])
            poses = np.column_stack([path, np.zeros(len(path))])
            path = to_arena_frame(poses, scale)[:, :2]
        png = render_arenas([self.arena], trajectories=[path])
        return (mpimg.imread(io.BytesIO(png), format="png")[..., :3] * 255).astype(np.uint8)


def register() -> None:
    """Registers ``currigen/Navigation-v0`` with Gymnasium (idempotent)."""
    if "currigen/Navigation-v0" not in gym.registry:
        gym.register(id="currigen/Navigation-v0", entry_point=NavigationEnv)
