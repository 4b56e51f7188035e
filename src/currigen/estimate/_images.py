"""The pixel sizes of the feedback images a run will send, from the renderers' own layout."""

from __future__ import annotations

from currigen.curriculum import RunConfig

__all__ = ["UNKNOWN_DOMAIN_IMAGE", "feedback_image_sizes"]

UNKNOWN_DOMAIN_IMAGE = (1200, 800)
"""Assumed size of each image of a domain whose renderers the estimate does not know."""


def feedback_image_sizes(config: RunConfig, stage: int) -> list[tuple[int, int]]:
    """``(width, height)`` of each image of the feedback after ``stage``, in sending order:
    the progression plot (``p``), then the behaviour sheet of the ``stage`` cases (``b``), and
    with ``v`` too the sheet of the ``validation_size`` validation cases."""
    sizes = []
    if "p" in config.feedback:
        sizes.append(_progression(config))
    if "b" in config.feedback:
        sizes.append(_behaviour(config, stage))
        if "v" in config.feedback:
            sizes.append(_behaviour(config, config.validation_size))
    return sizes


def _progression(config: RunConfig) -> tuple[int, int]:
    if config.domain != "navigation":
        return UNKNOWN_DOMAIN_IMAGE
    from currigen.domains.navigation import _plots

    width = _plots._WIDTH_IN
    if config.image_size is not None:
        width = min(width, config.image_size / 100)
    return int(width * 100), int(width * _plots._HEIGHT_IN / _plots._WIDTH_IN * 100)


def _behaviour(config: RunConfig, stage: int) -> tuple[int, int]:
    if config.domain != "navigation":
        return UNKNOWN_DOMAIN_IMAGE
    from currigen.domains.navigation.arena import sheet_size_px

    return sheet_size_px(stage, max_side_px=config.image_size)
