"""The navigation domain's words for prompt templates (``DomainDescription.texts``).

They describe the feedback pictures exactly as :mod:`currigen.domains.navigation.arena._render` and
:mod:`currigen.domains.navigation._plots` draw them, from the same tables, so a prompt can never
name a colour or a line the picture does not have.
"""

from __future__ import annotations

from types import MappingProxyType

from currigen.domains.navigation._plots import PROGRESSION_KEY
from currigen.domains.navigation.arena._render import picture_key

PROMPT_TEXTS = MappingProxyType(
    {
        "progression_key": PROGRESSION_KEY,
        "behaviour_key": picture_key(with_trajectories=True),
    }
)
"""``progression_key``: what the lines of the progression plot are; ``behaviour_key``: the
symbols of the behaviour sheet."""
