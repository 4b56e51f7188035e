"""Generalization metrics on the held-out test arenas (SPEC §6).

Only this object holds the test arenas. The loop stores what it returns in ``metrics.json``
and ``test.png`` and never passes any of it to the teacher or the optimizer.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from currigen.arena import Arena
from currigen.curriculum import Assessment
from currigen.domains.navigation._optimizer import NavigationState
from currigen.sim import Evaluator, SimConfig


class NavigationAssessor:
    """Scores s* on train and test arenas, and every archive elite on the test arenas.

    Args:
        test_arenas: The held-out arenas.
        sim: Simulation parameters (the same as the optimizer's).
    """

    def __init__(self, test_arenas: Sequence[Arena], sim: SimConfig | None = None):
        self._test = list(test_arenas)
        # A separate cache, so no test-arena episode ever sits in the optimizer's evaluator.
        self._evaluator = Evaluator(config=sim or SimConfig())

    @property
    def n_test(self) -> int:
        return len(self._test)

    def assess(
        self, state: NavigationState, cases: Sequence[Arena], case_names: Sequence[str]
    ) -> Assessment:
        """Returns ``f(s*; C_train)``, ``f(s*; C_test)``, ``min_s f(s; C_test)`` and per-case rows.

        ``f`` is the fitness (mean ``f_single``); ``quality_mean`` is the mean final distance of
        s* on the training bag, the number the teacher sees.
        """
        best = state.archive.best().tree
        train = self._evaluator.evaluate([best], list(cases))
        metrics = {
            "f_train": float(train.fitness[0].mean()),
            "f_test": None,
            "archive_best_test": None,
            "quality_mean": float(train.final_distance[0].mean()),
            "train": train.case_records(case_names),
            "test": [],
        }
        if not self._test:
            return Assessment(metrics=metrics, test_png=None)
        from currigen.domains.navigation._plots import behaviour_png

        test = self._evaluator.evaluate([best], self._test, trajectories=True)
        elites = [e.tree for e in state.archive.elites]
        archive = self._evaluator.evaluate(elites, self._test)
        names = [a.name for a in self._test]
        metrics["f_test"] = float(test.fitness[0].mean())
        metrics["archive_best_test"] = float(np.min(archive.fitness.mean(axis=1)))
        metrics["test"] = test.case_records(names)
        return Assessment(metrics=metrics, test_png=behaviour_png(self._test, test, names))
