"""One episode of the ``jgea`` profile, step by step, for the Gymnasium environment.

The same compiled steps as the jgea kernel (:mod:`currigen.domains.navigation.sim._jgea_episodes`):
the agent sees the 21 enhanced inputs of the observations so far (the first observation is all
zeros), then the robot moves with ``dT = t - t_previous`` (0 at the first step), and the
environment observes again. Driving it with ``tanh`` of a tree's output gives the kernel's
episode of that tree, pose for pose.
"""

from __future__ import annotations

import math

import numpy as np

from currigen.domains.navigation.sim._jgea import JgeaArena
from currigen.domains.navigation.sim._jgea_episodes import (
    DT,
    N_OBS,
    N_RAYS,
    SENSOR_ANGLES,
    STEPS,
    WINDOW,
    _enhanced_inputs,
    _move,
    _observe,
)
from currigen.domains.navigation.sim._jgea_geometry import magnitude, segment_table
from currigen.domains.navigation.sim._jgea_math import java_max, java_min
from currigen.gp._opcodes import N_INPUTS


class JgeaEpisode:
    """The state of one episode in an arena of JGEA's frame (metres, y downward).

    Args:
        arena: The arena as the kernel takes it.
    """

    def __init__(self, arena: JgeaArena) -> None:
        self.arena = arena
        self._seg = np.ascontiguousarray(segment_table(arena.frame_and_walls()))
        self._need = np.ones(N_OBS, dtype=np.bool_)
        self._used = np.ones(N_INPUTS, dtype=np.bool_)  # an agent may read any input
        self._far = np.empty(self._seg.shape[0], dtype=np.bool_)
        self.reset()

    def reset(self) -> np.ndarray:
        """Back to the start; returns the inputs the agent sees at step 0."""
        a = self.arena
        self.x, self.y = float(a.start[0]), float(a.start[1])
        self.heading = float(a.heading)
        self.k, self.t, self._prev_t, self._first = 0, 0.0, 0.0, 0
        self._hist = np.zeros((STEPS, N_OBS))
        self._times = np.zeros(STEPS)
        self._obs = np.zeros(N_OBS)
        return self._inputs()

    @property
    def done(self) -> bool:
        return self.k >= STEPS

    def distance(self) -> float:
        tx, ty = self.arena.target
        return float(magnitude(self.x - tx, self.y - ty))

    def _inputs(self) -> np.ndarray:
        k = self.k
        self._times[k] = self.t
        self._hist[k] = self._obs
        while self._times[self._first] < self.t - WINDOW:
            self._first += 1
        inputs = np.empty(N_INPUTS)
        _enhanced_inputs(self._hist, self._times, self._first, k, self._used, inputs)
        return inputs

    def step(self, steering: float) -> tuple[np.ndarray | None, bool]:
        """Moves with ``steering`` (``tanh`` of the policy's output; NaN stops the robot, as
        the authors' wheels do); returns the next inputs (None after the last step) and
        whether the robot was blocked."""
        left = 1.0 + 2.0 * java_min(0.0, steering)
        right = 1.0 - 2.0 * java_max(0.0, steering)
        x, y, th, blocked = _move(
            self.x,
            self.y,
            self.heading,
            left,
            right,
            self.t - self._prev_t,
            self._seg,
            0,
            self._seg.shape[0],
        )
        self.x, self.y, self.heading = float(x), float(y), float(th)
        self._prev_t = self.t
        rays = np.empty((N_RAYS, 2))
        for r in range(N_RAYS):
            rays[r] = math.cos(SENSOR_ANGLES[r] + th), math.sin(SENSOR_ANGLES[r] + th)
        tx, ty = self.arena.target
        n = self._seg.shape[0]
        _observe(x, y, th, tx, ty, self._seg, 0, n, self._need, rays, self._far, self._obs)
        self.t = self.t + DT
        self.k += 1
        return (None if self.done else self._inputs()), bool(blocked)


__all__ = ["JgeaEpisode"]
