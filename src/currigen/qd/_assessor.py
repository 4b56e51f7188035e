"""Generalization metrics on held-out cases (design §6), for any :class:`BagProblem`.

Only this object holds the held-out cases. The loop stores what it returns in ``metrics.json``
and ``test.png`` and never passes any of it to the teacher or the optimizer.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from currigen.curriculum import SET_SEPARATOR as SEPARATOR
from currigen.curriculum import Assessment, StageMetrics, TestSetScore
from currigen.qd._optimizer import MapElitesState
from currigen.qd._problem import BagProblem


class MapElitesAssessor:
    """Scores s* on train and held-out cases, and every archive elite on the held-out cases.

    Args:
        problem: The domain's problem. Give the assessor its own instance, so that no held-out
            result ever sits in a cache the optimizer reads.
        test_cases: The held-out cases (each with a ``name``), or several sets of them by
            label: each set is then scored on its own and pooled (cases named
            ``<label>/<name>``; see :mod:`currigen.curriculum._test_sets`).
    """

    def __init__(
        self, problem: BagProblem, test_cases: Sequence[Any] | Mapping[str, Sequence[Any]]
    ) -> None:
        self.problem = problem
        if isinstance(test_cases, Mapping):
            sets = {label: list(cases) for label, cases in test_cases.items()}
            self._test = [c for cases in sets.values() for c in cases]
            self._names = [f"{label}{SEPARATOR}{c.name}" for label, cs in sets.items() for c in cs]
            self._sets = {label: len(cases) for label, cases in sets.items()}
        else:
            self._test = list(test_cases)
            self._names = [c.name for c in self._test]
            self._sets = None

    @property
    def n_test(self) -> int:
        return len(self._test)

    def assess(
        self,
        state: MapElitesState,
        cases: Sequence[Any],
        case_names: Sequence[str],
        *,
        picture: bool = True,
        selection: Sequence[Any] | None = None,
    ) -> Assessment:
        """``f(s*; C_train)``, ``f(s*; C_test)``, ``min_s f(s; C_test)`` and per-case scores.

        ``f`` is the fitness (the mean per-case fitness); ``quality_mean`` is the mean quality
        of s* on the training bag, the number the teacher sees. With ``picture`` the result
        also holds s*'s behaviour on the held-out cases as a PNG. With a ``selection`` bag
        (never held-out cases) it also chooses s_v, the elite of lowest mean fitness on that
        bag (ties: the lowest cell), and gives ``f_val`` and ``f_val_test``.
        """
        best = state.archive.best().solution
        elites = state.archive.elites  # cell order, so ties go to the lowest cell
        train = self.problem.evaluate([best], list(cases))
        chosen, f_val = None, None
        if selection:
            on_bag = self.problem.evaluate([e.solution for e in elites], list(selection))
            means = on_bag.fitness.mean(axis=1)
            chosen = int(np.argmin(means))
            f_val = float(means[chosen])
        common = {
            "f_train": float(train.fitness[0].mean()),
            "quality_mean": float(train.quality[0].mean()),
            "train": train.case_scores(case_names),
            "f_val": f_val,
        }
        selected = None if chosen is None else elites[chosen]
        if not self._test:
            metrics = StageMetrics(f_test=None, archive_best_test=None, test=[], **common)
            return Assessment(metrics=metrics, test_png=None, selected=selected)
        names = self._names
        test = self.problem.evaluate([best], self._test)
        archive = self.problem.evaluate([e.solution for e in elites], self._test).fitness
        star, val = test.fitness[0], chosen
        metrics = StageMetrics(
            **_scores(star, archive, val),
            test=test.case_scores(names),
            test_sets=self._per_set(star, archive, val),
            **common,
        )
        png = self.problem.render_behaviour(best, self._test, names) if picture else None
        return Assessment(metrics=metrics, test_png=png, selected=selected)

    def _per_set(
        self, star: np.ndarray, archive: np.ndarray, chosen: int | None
    ) -> list[TestSetScore] | None:
        """Each set's own scores, from the columns of the pooled evaluation."""
        if self._sets is None:
            return None
        scores, start = [], 0
        for label, n in self._sets.items():
            part = slice(start, start + n)
            scores.append(
                TestSetScore(
                    name=label,
                    cases=self._names[part],
                    **_scores(star[part], archive[:, part], chosen),
                )
            )
            start += n
        return scores


def _scores(star: np.ndarray, archive: np.ndarray, chosen: int | None) -> dict[str, Any]:
    """``f_test``, ``archive_best_test`` and ``f_val_test`` of s* (``(C,)`` fitness), the
    archive (``(E, C)``) and s_v (its row, or None) on some held-out cases."""
    means = archive.mean(axis=1)
    return {
        "f_test": float(star.mean()),
        "archive_best_test": float(means.min()),
        "f_val_test": None if chosen is None else float(means[chosen]),
    }
