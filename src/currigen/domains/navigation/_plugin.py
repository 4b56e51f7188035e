"""Build the navigation plug-in: the domain, the MAP-Elites optimizer and the test assessor."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from currigen.curriculum import DomainPlugin
from currigen.domains.navigation._domain import NavigationDomain
from currigen.domains.navigation._optimizer import NavigationOptions, NavigationProblem
from currigen.domains.navigation._view import NavigationView
from currigen.qd import MapElitesAssessor, MapElitesOptimizer


def make_plugin(test_cases: str | None = "builtin:test", options: Mapping[str, Any] | None = None):
    """The navigation plug-in with its test arenas loaded from ``test_cases``.

    Args:
        test_cases: ``"builtin:test"`` or the path of an arena file; None for no test arenas
            (a plug-in to describe, estimate or report with).
        options: :meth:`NavigationOptions.from_mapping` fields, e.g. ``{"n_pop": 50}``.
    """
    settings = NavigationOptions.from_mapping(options or {})
    domain = NavigationDomain(settings.cell_size if settings.is_jgea else None)
    optimizer = MapElitesOptimizer(NavigationProblem(settings), settings.map_elites)
    # A problem of its own, so that no test-arena episode ever sits in the optimizer's cache.
    held_out = [] if test_cases is None else domain.load_cases(test_cases)
    assessor = MapElitesAssessor(NavigationProblem(settings), held_out)
    view = NavigationView(settings)
    return DomainPlugin(domain=domain, optimizer=optimizer, assessor=assessor, view=view)
