"""The pixel sizes of the feedback images a run will send, as the domain lays them out."""

from __future__ import annotations

from currigen.curriculum import DomainView, RunConfig

__all__ = ["UNKNOWN_DOMAIN_IMAGE", "feedback_image_sizes"]

UNKNOWN_DOMAIN_IMAGE = (1200, 800)
"""Assumed size of each image of a domain whose view gives no sizes."""


def feedback_image_sizes(
    config: RunConfig, stage: int, view: DomainView | None = None
) -> list[tuple[int, int]]:
    """``(width, height)`` of each image of the feedback after ``stage``, in sending order:
    the progression plot (``p``), then the behaviour sheet of the ``stage`` cases (``b``), and
    with ``v`` too the sheet of the ``validation_size`` validation cases.

    ``view`` is the run's domain view (built from ``config`` when not given)."""
    if view is None:
        from currigen.domains import domain_view

        view = domain_view(config.domain, config.optimizer)
    limit = config.image_size

    def size(picture, n: int) -> tuple[int, int]:
        return view.picture_size(picture, n, max_side_px=limit) or UNKNOWN_DOMAIN_IMAGE

    sizes = []
    if "p" in config.feedback:
        sizes.append(size("progression", stage))
    if "b" in config.feedback:
        sizes.append(size("behaviour", stage))
        if "v" in config.feedback:
            sizes.append(size("behaviour", config.validation_size))
    return sizes
