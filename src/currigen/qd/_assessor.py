"""Generalization metrics on held-out cases (design §6), for any :class:`BagProblem`.

Only this object holds the held-out cases. The loop stores what it returns in ``metrics.json``
and ``test.png`` and never passes any of it to the teacher or the optimizer.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from currigen.curriculum import Assessment, StageMetrics
from currigen.qd._optimizer import MapElitesState
from currigen.qd._problem import BagProblem


class MapElitesAssessor:
    """Scores s* on train and held-out cases, and every archive elite on the held-out cases.

    Args:
        problem: The domain's problem. Give the assessor its own instance, so that no held-out
            result ever sits in a cache the optimizer reads.
        test_cases: The held-out cases (each with a ``name``).
    """

    def __init__(self, problem: BagProblem, test_cases: Sequence[Any]) -> None:
        self.problem = problem
        self._test = list(test_cases)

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
        names = [c.name for c in self._test]
        test = self.problem.evaluate([best], self._test)
        archive = self.problem.evaluate([e.solution for e in elites], self._test)
        archive_means = archive.fitness.mean(axis=1)
        metrics = StageMetrics(
            f_test=float(test.fitness[0].mean()),
            archive_best_test=float(np.min(archive_means)),
            test=test.case_scores(names),
            f_val_test=None if chosen is None else float(archive_means[chosen]),
            **common,
        )
        png = self.problem.render_behaviour(best, self._test, names) if picture else None
        return Assessment(metrics=metrics, test_png=png, selected=selected)
