"""How the solutions of a MAP-Elites stage are made, varied and saved."""

from __future__ import annotations

from typing import Any, Protocol, runtime_checkable

import numpy as np


@runtime_checkable
class Genotype(Protocol):
    """The variation operators and the JSON codec of one kind of solution.

    The stage draws every random choice from the generator it passes in, so a stage is
    reproducible from its seed whatever the genotype. :class:`currigen.gp.TreeGenotype`
    implements this for GP trees.

    A genotype with several operators, of which MAP-Elites uses one (as JGEA's MapElites uses
    its representation's first), may also define ``mutate_any_all(rng, parents)``: a mutant
    of each parent by an operator drawn uniformly among all of them. The ``"seeded"`` warm
    start uses it (:func:`currigen.qd.seeded_population`); it is optional.
    """

    def random(self, rng: np.random.Generator, n: int) -> list[Any]:
        """``n`` fresh solutions (the initial population of a stage)."""
        ...

    def mutate(self, rng: np.random.Generator, parent: Any) -> Any:
        """One mutant of ``parent`` (``parent`` itself is left unchanged)."""
        ...

    def mutate_all(self, rng: np.random.Generator, parents: list[Any]) -> list[Any]:
        """``[self.mutate(rng, p) for p in parents]``: the same draws, in the same order.

        The stage mutates a whole batch at once, so a genotype whose operators are compiled
        can hand the generator to compiled code once per batch instead of once per parent.
        """
        ...

    def to_json(self, solution: Any) -> Any:
        """A JSON-ready form of ``solution`` that :meth:`from_json` reads back exactly."""
        ...

    def from_json(self, data: Any) -> Any:
        """The solution that :meth:`to_json` wrote."""
        ...
