"""Trees and input vectors for the formula tests.

Real trees come from ``data/real_trees.json`` (final s*, stage s* and archive elites of six
``currigen run`` runs at the default budget). Input vectors are drawn to hit every protected
case on purpose: exact zeros (``y == 0``, ``log 0``), equal inputs (ties in ``>``, ``<``,
``max``, ``min``), range bounds, tiny and huge magnitudes, and for the ``any`` domain NaN and
infinities.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np

from currigen.domains.navigation._inputs import INPUTS
from currigen.gp import Tree, TreeShape, ramped_half_and_half

_DATA = Path(__file__).parent / "gp" / "data" / "real_trees.json"

LOW = np.array([info.low for info in INPUTS])
HIGH = np.array([info.high for info in INPUTS])


def real_trees() -> list[Tree]:
    """The real trees of the fixture file, in file order."""
    entries = json.loads(_DATA.read_text())["trees"]
    return [Tree.from_dict(entry["tree"]) for entry in entries]


def random_trees(seed: int, n: int, max_height: int = 7) -> list[Tree]:
    """Ramped half-and-half trees of heights 2..max_height (every operator appears)."""
    shape = TreeShape(min_height=2, max_height=max_height)
    return ramped_half_and_half(np.random.default_rng(seed), n, shape)


def input_vectors(
    rng: np.random.Generator, domain: str, n: int, *, huge: bool = True
) -> list[np.ndarray]:
    """``n`` input vectors of ``domain`` (``any``, ``finite`` or ``in-range``).

    ``huge=False`` keeps finite inputs within 3x their ranges (no overflow on the way).
    """
    out = []
    for k in range(n):
        x = rng.uniform(LOW, HIGH)
        x[rng.random(21) < 0.15] = 0.0  # y == 0, log(0), sign(0)
        for _ in range(3):  # ties between inputs
            i, j = rng.integers(21, size=2)
            x[i] = min(max(x[j], LOW[i]), HIGH[i])
        if k % 4 == 1:
            x[rng.random(21) < 0.3] = rng.choice([-1.0, 1.0])  # range bounds
        if k % 4 == 2:
            x[rng.integers(21)] = rng.choice([5e-324, -5e-324, 1e-300, -1e-300])
        if domain in ("finite", "any") and k % 3 == 0:
            x = x * rng.choice([1.0, 3.0, 1e10, 1e300] if huge else [1.0, 3.0])
        if domain == "any" and k % 3 == 1:
            x[rng.integers(21, size=2)] = rng.choice([math.nan, math.inf, -math.inf], size=2)
        out.append(x)
    return out


def same_value(a: float, b: float) -> bool:
    """Equal as IEEE values (NaN equals NaN; -0 equals 0)."""
    return a == b or (math.isnan(a) and math.isnan(b))
