"""What an evaluation callback returns: per-case results of a batch of solutions on a bag.

MAP-Elites never evaluates anything itself (as in pyribs' ask/tell): the caller turns the
solutions of :meth:`MapElitesStage.ask` into a :class:`BagEvaluation` with its own domain's
simulator or formula, and the stage only aggregates it. The fitness of a solution on the bag
is the mean of its per-case fitness, and its descriptors are the means of its per-case
descriptors (design §5).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from currigen.curriculum import CaseScore


@dataclass(frozen=True)
class BagEvaluation:
    """P solutions on C cases.

    Attributes:
        fitness: ``(P, C)`` per-case fitness (lower is better); the optimizer minimizes the
            mean over the bag.
        quality: ``(P, C)`` per-case quality, what a teacher is shown (lower is better).
        solved: ``(P, C)`` bool, whether each case counts as solved.
        descriptors: ``(P, C, D)`` per-case behaviour descriptors; a solution's descriptors on
            the bag are their means over the cases.
        extras: Further ``(P, C)`` arrays by name, kept in the per-case scores (for example
            navigation's ``final_distance``).
    """

    fitness: np.ndarray
    quality: np.ndarray
    solved: np.ndarray
    descriptors: np.ndarray
    extras: Mapping[str, np.ndarray] = field(default_factory=dict)

    def __post_init__(self) -> None:
        shape = np.shape(self.fitness)
        if len(shape) != 2:
            raise ValueError(f"fitness must be a (P, C) array, got shape {shape}")
        arrays = {"quality": self.quality, "solved": self.solved, **self.extras}
        for name, array in arrays.items():
            if np.shape(array) != shape:
                raise ValueError(
                    f"{name} has shape {np.shape(array)} but fitness has {shape}; every "
                    "per-case array of a BagEvaluation is (solutions, cases)"
                )
        d_shape = np.shape(self.descriptors)
        if len(d_shape) != 3 or d_shape[:2] != shape:
            raise ValueError(
                f"descriptors must be (P, C, D) = ({shape[0]}, {shape[1]}, D), got {d_shape}"
            )

    @property
    def shape(self) -> tuple[int, int]:
        """``(P, C)``."""
        return np.shape(self.fitness)  # type: ignore[return-value]

    def case_scores(self, names: Sequence[str], row: int = 0) -> list[CaseScore]:
        """Solution ``row``'s per-case scores in the metrics contract, one per case."""
        return [
            CaseScore(
                name=name,
                fitness=float(self.fitness[row, c]),
                quality=float(self.quality[row, c]),
                solved=bool(self.solved[row, c]),
                extras={key: np.asarray(v)[row, c].item() for key, v in self.extras.items()},
            )
            for c, name in enumerate(names)
        ]


EvaluateBag = Callable[[Sequence[Any]], BagEvaluation]
"""``evaluate(solutions) -> BagEvaluation``: the caller's evaluation of one batch on its bag."""
