"""One entry point for arena text of either format: a 15 x 15 grid or an arena of segments."""

from __future__ import annotations

from typing import TypeAlias

from currigen.domains.navigation.arena._arena import Arena, parse_grid
from currigen.domains.navigation.arena._segment_arena import SegmentArena, parse_segments
from currigen.domains.navigation.arena._segment_text import is_segment_text

AnyArena: TypeAlias = Arena | SegmentArena
"""Either kind of arena; both have ``name``, ``text``, ``segments``, ``start``, ``target``,
``walls``, ``extent``, ``paper_geometry()`` and ``jgea_geometry(cell_size)``."""


def parse_arena(text: str, *, name: str = "") -> AnyArena:
    """An arena from its one-line text: an arena of segments when the text starts with
    ``extent``, else a grid (:func:`parse_grid`).

    Raises:
        ArenaError: Listing every problem found.
    """
    if is_segment_text(text):
        return parse_segments(text, name=name)
    return parse_grid(text, name=name)
