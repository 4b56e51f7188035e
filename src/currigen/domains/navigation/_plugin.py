"""Build the navigation plug-in: the domain, the MAP-Elites optimizer and the test assessor."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from currigen.curriculum import DomainPlugin, set_label, set_specs
from currigen.domains.navigation._domain import NavigationDomain
from currigen.domains.navigation._optimizer import NavigationOptions, NavigationProblem
from currigen.domains.navigation._view import NavigationView
from currigen.qd import MapElitesAssessor, MapElitesOptimizer


def make_plugin(
    test_cases: str | Sequence[str] | None = "builtin:test",
    options: Mapping[str, Any] | None = None,
):
    """The navigation plug-in with its test arenas loaded from ``test_cases``.

    Args:
        test_cases: ``"builtin:test"`` or the path of an arena file, or a list of such sets
            (each scored on its own, then pooled); None for no test arenas (a plug-in to
            describe, estimate or report with).
        options: :meth:`NavigationOptions.from_mapping` fields, e.g. ``{"n_pop": 50}``.
    """
    settings = NavigationOptions.from_mapping(options or {})
    domain = NavigationDomain(settings.cell_size if settings.is_jgea else None)
    optimizer = MapElitesOptimizer(NavigationProblem(settings), settings.map_elites)
    # A problem of its own, so that no test-arena episode ever sits in the optimizer's cache.
    held_out: list | dict = []
    if test_cases is not None:
        specs = set_specs(test_cases)
        held_out = (
            domain.load_cases(specs[0])
            if len(specs) == 1
            else {set_label(s): domain.load_cases(s) for s in specs}
        )
    assessor = MapElitesAssessor(NavigationProblem(settings), held_out)
    view = NavigationView(settings)
    return DomainPlugin(domain=domain, optimizer=optimizer, assessor=assessor, view=view)
