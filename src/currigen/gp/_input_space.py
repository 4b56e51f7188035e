"""What a tree's inputs are called and where they range (design §4).

The GP core knows no domain: a domain plug-in describes its inputs with an :class:`InputSpace`
(navigation's is ``currigen.domains.navigation._inputs.NAVIGATION_INPUTS``) and passes it
wherever a tree is printed or simplified. Without one, :func:`neutral_inputs` names the inputs
``x0, x1, ...`` and lets each range over every double.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from currigen.gp._opcodes import VAR


@dataclass(frozen=True)
class InputSpace:
    """The inputs of a tree, in input order.

    Attributes:
        names: Names in text formulas and in exported Python (identifiers).
        latex: Symbols in LaTeX formulas.
        low, high: Bounds every input stays within (the ``in-range`` input domain).
        summary: What the inputs are, for the docstring of an exported function.
        order: Where their order is written down, for the same docstring.
    """

    names: tuple[str, ...]
    latex: tuple[str, ...]
    low: tuple[float, ...]
    high: tuple[float, ...]
    summary: str = ""
    order: str = ""

    def __post_init__(self) -> None:
        n = len(self.names)
        if n < 1 or not len(self.latex) == len(self.low) == len(self.high) == n:
            raise ValueError(
                f"an input space needs one name, LaTeX symbol, low and high per input, got "
                f"{n} names, {len(self.latex)} symbols, {len(self.low)} lows, "
                f"{len(self.high)} highs"
            )
        bad = [name for name in self.names if not name.isidentifier()]
        if bad or len(set(self.names)) != n:
            raise ValueError(f"input names must be distinct identifiers, got {self.names}")

    @property
    def n(self) -> int:
        return len(self.names)


def neutral_inputs(n: int) -> InputSpace:
    """``n`` inputs named ``x0 .. x{n-1}``, each ranging over every double."""
    return InputSpace(
        names=tuple(f"x{i}" for i in range(n)),
        latex=tuple(f"x_{{{i}}}" for i in range(n)),
        low=(-math.inf,) * n,
        high=(math.inf,) * n,
        summary=f"the {n} inputs",
        order=f"x0..x{n - 1}",
    )


def space_for(ops: np.ndarray, vals: np.ndarray, space: InputSpace | None) -> InputSpace:
    """``space`` if it covers every input the program reads, else a clear error; without
    ``space``, the neutral space of the inputs the program reads."""
    read = [int(v) for o, v in zip(ops, vals, strict=True) if o == VAR]
    needed = max(read, default=0) + 1
    if space is None:
        return neutral_inputs(needed)
    if needed > space.n:
        raise ValueError(
            f"the tree reads input {needed - 1}, but its input space names only {space.n} "
            f"inputs ({', '.join(space.names)})"
        )
    return space
