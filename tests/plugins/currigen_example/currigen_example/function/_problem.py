"""How a GP tree scores on target curves: the domain's side of the generic MAP-Elites."""

import json
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from currigen.gp import (
    ADD,
    ARITY,
    CONST,
    DIV,
    GT,
    IF,
    LOG,
    LT,
    MAX,
    MIN,
    MUL,
    SUB,
    TANH,
    VAR,
    Tree,
    TreeGenotype,
    TreeShape,
)
from currigen.qd import BagEvaluation
from currigen_example.function._domain import Curve, X, draw_curves

SOLVED_BELOW = 0.05  # largest gap, y units

# The protected semantics of currigen.gp (design §4), on numpy arrays: f(x, y, z).
_OPS = {
    ADD: lambda x, y, z: x + y, SUB: lambda x, y, z: x - y, MUL: lambda x, y, z: x * y,
    DIV: lambda x, y, z: np.where(y == 0, 1.0, x / np.where(y == 0, 1.0, y)),
    LOG: lambda x, y, z: np.where(x > 0, np.log(np.where(x > 0, x, 1.0)), 0.0),
    MAX: lambda x, y, z: np.maximum(x, y), MIN: lambda x, y, z: np.minimum(x, y),
    TANH: lambda x, y, z: np.tanh(x), GT: lambda x, y, z: np.sign(x - y),
    LT: lambda x, y, z: np.sign(y - x), IF: lambda x, y, z: np.where(x > 0, y, z),
}  # fmt: skip


def predict(tree: Tree) -> np.ndarray:
    """``(21,)`` values of ``tree`` at the comparison points; every input is ``x``."""
    stack: list[np.ndarray] = []
    with np.errstate(all="ignore"):
        for op, val in zip(tree.ops[::-1].tolist(), tree.vals[::-1].tolist(), strict=True):
            if op == CONST:
                stack.append(np.full_like(X, val))
            elif op == VAR:
                stack.append(X.copy())
            else:
                args = [stack.pop() for _ in range(ARITY[op])]  # first child on top
                stack.append(_OPS[op](*(args + [X, X])[:3]))
    out = stack.pop()
    return np.where(np.isfinite(out), out, 0.0)


class FunctionProblem:
    """GP trees on curves: fitness is the root-mean-square gap, quality the mean gap."""

    genotype = TreeGenotype(TreeShape(min_height=2, max_height=5))
    # Descriptors: the mean signed gap and the gap's slope against x, each in [-2, 2].
    descriptor_ranges = ((-2.0, 2.0), (-2.0, 2.0))

    def evaluate(self, solutions: Sequence[Tree], cases: Sequence[Curve]) -> BagEvaluation:
        predictions = np.array([predict(t) for t in solutions])  # (P, 21)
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
        return draw_curves([predict(solution) - c.values() for c in cases])

    def save_best(self, elite, path: Path, *, case_names, evaluations: int) -> None:
        data = {"fitness": elite.fitness, "case_names": list(case_names),
                "evaluations": evaluations, "tree": elite.solution.to_dict()}  # fmt: skip
        path.write_text(json.dumps(data, indent=1))
