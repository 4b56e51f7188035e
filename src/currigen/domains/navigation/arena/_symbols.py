"""The marks of an arena sheet: how each is drawn, how the legend and the prompts name it."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Symbol:
    """One kind of mark on a sheet: how it is drawn and how the prompt names it.

    Attributes:
        label: Legend label.
        words: The mark in words, as the prompts describe it (``"green disc"``).
        color: Face or line colour.
        marker: matplotlib marker, or ``""`` for a line.
        size: Marker size in points (0 for a line).
        linewidth: Line width in points (0 for a marker).
        zorder: Drawing order; higher is drawn on top.
    """

    label: str
    words: str
    color: str
    marker: str = ""
    size: float = 0.0
    linewidth: float = 0.0
    zorder: float = 2.0


#: The marks of a sheet, in legend order. Start and target sit above the trajectory (zorder 5,
#: 6 > 3, 4) so a path that runs over them never hides them.
SYMBOLS: dict[str, Symbol] = {
    "start": Symbol("start", "green disc", "#1a9641", "o", 8.0, zorder=5),
    "target": Symbol("target", "red star", "#d7191c", "*", 13.0, zorder=6),
    "wall": Symbol("wall", "black line", "black", linewidth=2.0, zorder=2),
    "trajectory": Symbol("trajectory", "blue line", "#2c7bb6", linewidth=1.2, zorder=3),
    "end": Symbol("end of trajectory", "blue cross", "#2c7bb6", "X", 8.0, zorder=4),
}


def edge(key: str) -> str:
    # Start and target get a black outline so they stand out on the blue path; the end cross
    # gets a dark blue one so it reads as a cross even where the line runs under it.
    return "#08306b" if key == "end" else "black"


#: Marks drawn only for arenas of segments whose start or target is a range (the pose simulated
#: is drawn from it): a light box in the marker's colour. Kept apart from :data:`SYMBOLS`, which
#: lists what every sheet shows and the prompts describe.
RANGE_SYMBOLS: dict[str, Symbol] = {
    "start_range": Symbol("start range", "light green box", "#1a9641", zorder=1),
    "target_range": Symbol("target range", "light red box", "#d7191c", zorder=1),
}

GRID_COLOR = "#d9d9d9"
"""Colour of the thin lines between cells (or every 0.1 m on an arena of segments)."""
