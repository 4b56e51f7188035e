"""Physical and episode parameters of the navigation task (design §3), and the fitness (design §5).

The fitness formula, its weight and the "reached" threshold are defined here once. The batch
evaluator, the single-episode kernel wrapper, the NumPy reference oracle, the Gymnasium
environment, the MAP-Elites stage and the assessor all read them from this module, so a change
of definition is one edit and every implementation keeps agreeing to the last bit.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TypeVar

import numpy as np

#: Weight of the final distance ``d(T)`` in ``f_single``; the mean distance gets ``1 - w``.
FINAL_WEIGHT = 0.9

#: An episode "reached" the target if its final distance is below this, metres.
REACH_THRESHOLD = 0.05

_Value = TypeVar("_Value", float, np.ndarray)


def episode_fitness(
    final_distance: _Value, mean_distance: _Value, final_weight: float = FINAL_WEIGHT
) -> _Value:
    """``f_single = w d(T) + (1 - w) mean_k d(k)`` (lower is better), for floats or arrays.

    These exact floating-point operations (the mean's weight computed as ``1 - w``) are the
    definition: every implementation calls this function, so none can drift by an ulp.

    Args:
        final_distance: ``d(T)``, metres (a float or an array of any shape).
        mean_distance: ``mean d(1..T)``, metres (same shape).
        final_weight: ``w``, in [0, 1].
    """
    return final_weight * final_distance + (1.0 - final_weight) * mean_distance


def episode_reached(final_distance, threshold: float = REACH_THRESHOLD):
    """Whether the target was reached: ``d(T) < threshold`` (a bool or a bool array)."""
    return final_distance < threshold


@dataclass(frozen=True)
class SimConfig:
    """Robot, sensor and episode parameters.

    Attributes:
        steps: Time steps per episode (0.1 s each).
        radius: Robot radius in metres.
        v_max: Top wheel speed in metres per step.
        sensor_range: Cap of the rays and of the target distance, metres.
        reach_threshold: An episode "reached" the target if ``d(steps)`` is below this, metres.
        final_weight: Weight of the final distance in ``f_single`` (the mean gets the rest).
    """

    steps: int = 600
    radius: float = 0.02
    v_max: float = 0.01
    sensor_range: float = 0.5
    reach_threshold: float = REACH_THRESHOLD
    final_weight: float = FINAL_WEIGHT

    def __post_init__(self) -> None:
        if self.steps < 1:
            raise ValueError(f"steps must be >= 1, got {self.steps}")
        if not 0.0 <= self.final_weight <= 1.0:
            raise ValueError(f"final_weight must lie in [0, 1], got {self.final_weight}")
        # The kernels divide by 2 * radius (the turn) and by sensor_range / 2 (the readings),
        # and are compiled without zero-division checks, so these are checked here instead.
        for name, unit, zero_ok in (
            ("radius", "metres", False),
            ("sensor_range", "metres", False),
            ("v_max", "metres per step", True),
        ):
            value = getattr(self, name)
            try:
                number = float(value)
            except (TypeError, ValueError):
                number = math.nan
            if not (math.isfinite(number) and (number >= 0 if zero_ok else number > 0)):
                bound = ">= 0" if zero_ok else "> 0"
                raise ValueError(
                    f"sim option {name} must be a finite number {bound} ({unit}), got "
                    f"{value!r}; the default is {getattr(SimConfig, name)!r}"
                )

    def fitness(self, final_distance: _Value, mean_distance: _Value) -> _Value:
        """:func:`episode_fitness` with this configuration's weight."""
        return episode_fitness(final_distance, mean_distance, self.final_weight)

    def reached(self, final_distance):
        """:func:`episode_reached` with this configuration's threshold."""
        return episode_reached(final_distance, self.reach_threshold)
