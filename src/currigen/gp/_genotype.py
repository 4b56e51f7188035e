"""GP trees as a MAP-Elites genotype (:class:`currigen.qd.Genotype`)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from currigen.gp._builders import TreeShape, ramped_half_and_half
from currigen.gp._mutation import MutationConfig, mutate, mutate_all
from currigen.gp._tree import Tree


@dataclass(frozen=True)
class TreeGenotype:
    """Ramped half-and-half initialization, the design §4 mutation and the tree JSON codec.

    Attributes:
        shape: Tree language and builder parameters.
        mutation: Mutation operator parameters.
    """

    shape: TreeShape = field(default_factory=TreeShape)
    mutation: MutationConfig = field(default_factory=MutationConfig)

    def random(self, rng: np.random.Generator, n: int) -> list[Tree]:
        return ramped_half_and_half(rng, n, self.shape)

    def mutate(self, rng: np.random.Generator, parent: Tree) -> Tree:
        return mutate(rng, parent, self.shape, self.mutation)

    def mutate_all(self, rng: np.random.Generator, parents: list[Tree]) -> list[Tree]:
        return mutate_all(rng, parents, self.shape, self.mutation)

    def to_json(self, solution: Tree) -> dict[str, Any]:
        return solution.to_dict()

    def from_json(self, data: Any) -> Tree:
        return Tree.from_dict(data, n_inputs=self.shape.n_inputs)
