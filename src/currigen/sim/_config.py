"""Physical and episode parameters of the navigation task (SPEC §3)."""

from __future__ import annotations

from dataclasses import dataclass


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
    reach_threshold: float = 0.05
    final_weight: float = 0.9

    def __post_init__(self) -> None:
        if self.steps < 1:
            raise ValueError(f"steps must be >= 1, got {self.steps}")
        if not 0.0 <= self.final_weight <= 1.0:
            raise ValueError(f"final_weight must lie in [0, 1], got {self.final_weight}")
