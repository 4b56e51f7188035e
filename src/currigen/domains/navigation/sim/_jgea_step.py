"""One JGEA-semantics episode, step by step: the thin shell a Gymnasium environment needs.

:class:`JgeaStepper` runs the same episode as :func:`~currigen.domains.navigation.sim._jgea.
simulate_jgea`, bit for bit, but lets the caller choose each action: it calls the same
compiled functions in the same order (``tests/domains/navigation/sim/test_jgea_step.py``
checks it against the batch kernel). The agent side (the enhanced inputs and the wheel law) is
included, so an agent sees exactly the 21 inputs an evolved tree sees and acts by the tree's
output, or by the steering ``tanh`` of it.
"""

from __future__ import annotations

import math

import numpy as np

from currigen.domains.navigation.sim._jgea import JgeaArena
from currigen.domains.navigation.sim._jgea_episodes import (
    _RAY_ANGLES,
    DT,
    N_OBS,
    N_RAYS,
    STEPS,
    T_MAX,
    WINDOW,
    _enhanced_inputs,
    _move,
    _observe,
)
from currigen.domains.navigation.sim._jgea_geometry import magnitude, segment_table
from currigen.domains.navigation.sim._jgea_math import java_clip, java_max, java_min, java_tanh
from currigen.gp._opcodes import N_INPUTS


class JgeaStepper:
    """An episode in one arena under the authors' semantics, one step at a time.

    Call :meth:`reset`, then :meth:`step` (or :meth:`step_steering`) until :attr:`done`;
    every call returns the 21 inputs the agent sees next.

    Attributes:
        arena: the :class:`JgeaArena`.
        k: steps taken (0 .. STEPS).
        pose: ``(x, y, heading)`` after the last step (metres, radians; y downward).
        distances: the distance to the target after each step taken (m).
        n_collision_steps: steps in which the robot was blocked.
    """

    def __init__(self, arena: JgeaArena):
        self.arena = arena
        self._seg = segment_table(arena.frame_and_walls())
        self._row = arena.row()
        self._need = np.ones(N_OBS, dtype=np.bool_)
        self._used = np.ones(N_INPUTS, dtype=np.bool_)
        self._far = np.empty(self._seg.shape[0], dtype=np.bool_)
        self._ray_cs = np.empty((N_RAYS, 2))
        self.reset()

    def reset(self) -> np.ndarray:
        """Starts over; returns the first inputs (all zeros: the environment's initial
        observation)."""
        self.k = 0
        self.pose = (float(self.arena.start[0]), float(self.arena.start[1]), self.arena.heading)
        self.distances: list[float] = []
        self.n_collision_steps = 0
        self.blocked = False
        self._t = 0.0
        self._prev_t = 0.0
        self._first = 0
        self._hist = np.empty((STEPS, N_OBS))
        self._times = np.empty(STEPS)
        self._obs = np.zeros(N_OBS)
        self._inputs = np.empty(N_INPUTS)
        return self._agent_inputs()

    @property
    def done(self) -> bool:
        """True after the last of the STEPS steps."""
        return self.k >= STEPS

    def step(self, output: float) -> np.ndarray:
        """Acts by a tree output (any float: NaN stops the robot, ±inf spins it) and returns
        the next inputs (the last ones once :attr:`done`)."""
        squashed = java_tanh(float(output))
        return self._drive(1.0 + 2.0 * java_min(0.0, squashed), 1.0 - 2.0 * java_max(0.0, squashed))

    def step_steering(self, steering: float) -> np.ndarray:
        """Acts by the steering ``h`` in [-1, 1] that takes the place of ``tanh(output)``:
        0 drives straight, ±1 spins in place, NaN stops the robot (as a NaN output does)."""
        h = float(steering)
        return self._drive(1.0 + 2.0 * java_min(0.0, h), 1.0 - 2.0 * java_max(0.0, h))

    def summary(self) -> dict[str, float]:
        """The episode's statistics, as :func:`simulate_jgea` computes them: ``fitness``,
        ``final_d``, ``mean_d``, ``dx``, ``dy`` and ``n_collision_steps``.

        Raises:
            RuntimeError: the episode is not over.
        """
        if not self.done:
            raise RuntimeError(f"the episode has run {self.k} of {STEPS} steps")
        total = comp = simple = 0.0
        for d in self.distances:  # Java's compensated average, as the kernel sums it
            tmp = d - comp
            velvel = total + tmp
            comp = (velvel - total) - tmp
            total = velvel
            simple += d
        s = total - comp
        if math.isnan(s) and math.isinf(simple):
            s = simple
        mean_d = s / len(self.distances)
        final_d = self.distances[-1]
        (x, y, _), (tx, ty), (w, h) = self.pose, self.arena.target, self.arena.extent
        return {
            "fitness": 0.1 * mean_d + 0.9 * final_d,
            "final_d": final_d,
            "mean_d": mean_d,
            "dx": java_clip(x, 0.0, w) / w - java_clip(tx, 0.0, w) / w,
            "dy": java_clip(y, 0.0, h) / h - java_clip(ty, 0.0, h) / h,
            "n_collision_steps": self.n_collision_steps,
        }

    def _drive(self, left: float, right: float) -> np.ndarray:
        if self.done:
            raise RuntimeError("the episode is over: call reset() to start another")
        x, y, th = self.pose
        nx, ny, nth, blocked = _move(
            x, y, th, left, right, self._t - self._prev_t, self._seg, 0, self._seg.shape[0]
        )
        self._prev_t = self._t
        for r in range(N_RAYS):
            angle = _RAY_ANGLES[r] + nth
            self._ray_cs[r, 0] = math.cos(angle)
            self._ray_cs[r, 1] = math.sin(angle)
        tx, ty = self.arena.target
        _observe(
            nx,
            ny,
            nth,
            tx,
            ty,
            self._seg,
            0,
            self._seg.shape[0],
            self._need,
            self._ray_cs,
            self._far,
            self._obs,
        )
        self.pose = (float(nx), float(ny), float(nth))
        self.blocked = bool(blocked)
        self.n_collision_steps += int(blocked)
        self.distances.append(float(magnitude(nx - tx, ny - ty)))
        self.k += 1
        self._t = self._t + DT
        if self.done:
            return self._inputs.copy()
        return self._agent_inputs()

    def _agent_inputs(self) -> np.ndarray:
        k, t = self.k, self._t
        assert t <= T_MAX
        self._times[k] = t
        self._hist[k] = self._obs
        while self._times[self._first] < t - WINDOW:
            self._first += 1
        _enhanced_inputs(self._hist, self._times, self._first, k, self._used, self._inputs)
        return self._inputs.copy()
