"""How a GP tree scores on target curves: the domain's side of the generic MAP-Elites."""

import json
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from currigen.gp import Tree, TreeGenotype, TreeShape, tree_values
from currigen.qd import BagEvaluation
from currigen_example.function._domain import Curve, X, draw_curves

SOLVED_BELOW = 0.05  # largest gap, y units


def predict(trees: Sequence[Tree]) -> np.ndarray:
    """``(P, 21)`` values of the trees at the comparison points, by currigen's GP evaluator;
    their one input is ``x``, and a value that is not finite counts as 0."""
    values = tree_values(trees, X[None, :])
    return np.where(np.isfinite(values), values, 0.0)


class FunctionProblem:
    """GP trees on curves: fitness is the root-mean-square gap, quality the mean gap."""

    genotype = TreeGenotype(TreeShape(min_height=2, max_height=5, n_inputs=1))
    # Descriptors: the mean signed gap and the gap's slope against x, each in [-2, 2].
    descriptor_ranges = ((-2.0, 2.0), (-2.0, 2.0))

    def evaluate(self, solutions: Sequence[Tree], cases: Sequence[Curve]) -> BagEvaluation:
        predictions = predict(solutions)  # (P, 21)
        targets = np.array([c.values() for c in cases])  # (C, 21)
        gap = predictions[:, None, :] - targets[None, :, :]  # (P, C, 21)
        error = np.abs(gap)
        slope = (gap * X).sum(axis=2) / (X * X).sum()
        return BagEvaluation(
            fitness=np.sqrt((gap**2).mean(axis=2)),
            quality=error.mean(axis=2),
            solved=error.max(axis=2) < SOLVED_BELOW,
            descriptors=np.stack([gap.mean(axis=2), slope], axis=2),
            extras={"max_gap": error.max(axis=2)},
        )

    def render_progression(self, progression, case_names) -> bytes:
        return draw_curves(list(np.asarray(progression.quality).T))

    def render_behaviour(self, solution: Tree, cases: Sequence[Curve], case_names) -> bytes:
        return draw_curves([predict([solution])[0] - c.values() for c in cases])

    def save_best(self, elite, path: Path, *, case_names, evaluations: int) -> None:
        data = {"fitness": elite.fitness, "case_names": list(case_names),
                "evaluations": evaluations, "tree": elite.solution.to_dict()}  # fmt: skip
        path.write_text(json.dumps(data, indent=1))
