"""Colour-blind-safe method colours, the same in every figure of a campaign."""

from __future__ import annotations

from collections.abc import Sequence

# Okabe & Ito (2008), reordered so that the first colours are the most distinct on white;
# yellow comes last because it is faint on a white background.
OKABE_ITO = ("#0072B2", "#E69F00", "#009E73", "#D55E00", "#CC79A7", "#56B4E9", "#000000", "#F0E442")
# Past eight methods (campaigns/jgea.toml has ten), four darker colours of Paul Tol's "muted"
# scheme, also colour-blind-safe and distinct from the eight above.
TOL_MUTED = ("#332288", "#882255", "#999933", "#44AA99")
PALETTE = OKABE_ITO + TOL_MUTED


def method_colors(methods: Sequence[str]) -> dict[str, str]:
    """One colour per method, by position in the campaign's method list (cycles past twelve;
    the first eight are the same as in campaigns of up to eight methods)."""
    return {m: PALETTE[i % len(PALETTE)] for i, m in enumerate(methods)}
