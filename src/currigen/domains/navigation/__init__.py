"""The navigation plug-in: arenas, MAP-Elites over GP trees and the simulator, for the loop.

:class:`NavigationDomain` reads, checks, repairs, generates and draws arenas;
:class:`NavigationOptimizer` runs :func:`currigen.qd.run_stage` on the bag and keeps its state in
the stage folder; :class:`NavigationAssessor` alone holds the held-out test arenas and computes
``f(s*; C_train)``, ``f(s*; C_test)`` and ``min over the archive of f(s; C_test)``.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from currigen.curriculum import DomainPlugin
from currigen.domains.navigation._assess import NavigationAssessor
from currigen.domains.navigation._domain import QUALITY_SCALE, NavigationDomain
from currigen.domains.navigation._optimizer import (
    NavigationOptimizer,
    NavigationState,
    map_elites_config,
)


def make_plugin(test_cases: str = "builtin:test", options: Mapping[str, Any] | None = None):
    """The navigation plug-in with its test arenas loaded from ``test_cases``.

    Args:
        test_cases: ``"builtin:test"`` or the path of an arena file.
        options: Top-level :class:`currigen.qd.MapElitesConfig` fields, e.g. ``{"n_pop": 50}``.
    """
    domain = NavigationDomain()
    config = map_elites_config(options or {})
    optimizer = NavigationOptimizer(config)
    assessor = NavigationAssessor(domain.load_cases(test_cases), sim=config.sim)
    return DomainPlugin(domain=domain, optimizer=optimizer, assessor=assessor)


__all__ = [
    "QUALITY_SCALE",
    "NavigationAssessor",
    "NavigationDomain",
    "NavigationOptimizer",
    "NavigationState",
    "make_plugin",
]
