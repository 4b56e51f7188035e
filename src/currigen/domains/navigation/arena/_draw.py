"""JGEA's draw of the start and the target from their ranges: ``java.util.Random(0)``.

For every simulation JGEA rebuilds the environment, so it gets a fresh ``Random(0)``; the
environment's constructor calls ``reset()`` (five draws) and the simulation calls it again, whose
draws u6..u10 give start x, start y, heading, target x and target y, each as
``clip(u * (max - min) + min)`` over its range (``DoubleRange.denormalize``). Every evaluation of
an arena therefore uses the same pose; ``shared/oracle/arenas.json`` records it
(``random_draws`` there quotes the code).
"""

from __future__ import annotations

_MULTIPLIER = 0x5DEECE66D
_ADDEND = 0xB
_MASK = (1 << 48) - 1


def java_random_doubles(seed: int, n: int) -> list[float]:
    """The first ``n`` values of ``new java.util.Random(seed).nextDouble()``.

    ``java.util.Random`` is a 48-bit linear congruential generator; ``nextDouble`` joins 26 and
    27 bits, ``((next(26) << 27) + next(27)) * 2**-53``.
    """
    state = (seed ^ _MULTIPLIER) & _MASK
    out = []
    for _ in range(n):
        parts = []
        for bits in (26, 27):
            state = (state * _MULTIPLIER + _ADDEND) & _MASK
            parts.append(state >> (48 - bits))
        out.append(((parts[0] << 27) + parts[1]) * 2.0**-53)
    return out


_POSE_DRAWS = java_random_doubles(0, 10)[5:]  # u6..u10: what the simulation's reset() draws


def denormalize(value: float, lo: float, hi: float) -> float:
    """JGEA's ``DoubleRange.denormalize``: ``value * (hi - lo) + lo``, clipped to the range."""
    return min(hi, max(lo, value * (hi - lo) + lo))


def draw_pose(
    start_x: tuple[float, float],
    start_y: tuple[float, float],
    heading: tuple[float, float],
    target_x: tuple[float, float],
    target_y: tuple[float, float],
) -> tuple[float, float, float, float, float]:
    """The pose JGEA simulates: ``(start x, start y, heading, target x, target y)``.

    Each argument is a ``(min, max)`` range; a point is a range with ``min == max``.
    """
    ranges = (start_x, start_y, heading, target_x, target_y)
    sx, sy, h, tx, ty = (
        denormalize(u, lo, hi) for u, (lo, hi) in zip(_POSE_DRAWS, ranges, strict=True)
    )
    return sx, sy, h, tx, ty
