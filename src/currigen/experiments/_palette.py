"""Colour-blind-safe method colours, the same in every figure of a campaign."""

from __future__ import annotations

from collections.abc import Sequence

# Okabe & Ito (2008), reordered so that the first colours are the most distinct on white;
# yellow comes last because it is faint on a white background.
OKABE_ITO = ("#0072B2", "#E69F00", "#009E73", "#D55E00", "#CC79A7", "#56B4E9", "#000000", "#F0E442")


def method_colors(methods: Sequence[str]) -> dict[str, str]:
    """One colour per method, by position in the campaign's method list (cycles past eight)."""
    return {m: OKABE_ITO[i % len(OKABE_ITO)] for i, m in enumerate(methods)}
