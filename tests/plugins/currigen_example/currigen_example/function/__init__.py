"""The ``function`` domain: GP trees that match target curves, trained by the generic MAP-Elites.

A case is a target curve ``y(x) = c0 + c1 x + c2 x^2 + c3 x^3`` on ``x`` in [-1, 1], written as
its coefficients. A policy is a GP tree of ``currigen.gp`` whose every input is ``x``. The
loop, the MAP-Elites stage, its archive, the warm start, the assessor and the teachers are
currigen's own, unchanged; this package only says what a case is and how a tree scores on one.
"""

from collections.abc import Mapping
from typing import Any

from currigen.curriculum import DomainPlugin
from currigen.qd import MapElitesAssessor, MapElitesConfig, MapElitesOptimizer
from currigen_example.function._domain import Curve, FunctionDomain
from currigen_example.function._problem import FunctionProblem


def make_plugin(test_cases: str = "builtin:test", options: Mapping[str, Any] | None = None):
    """The plug-in: ``options`` are :class:`currigen.qd.MapElitesConfig` fields."""
    domain = FunctionDomain()
    config = MapElitesConfig(**dict(options or {}))
    return DomainPlugin(
        domain=domain,
        optimizer=MapElitesOptimizer(FunctionProblem(), config),
        assessor=MapElitesAssessor(FunctionProblem(), domain.load_cases(test_cases)),
    )


__all__ = ["Curve", "FunctionDomain", "FunctionProblem", "make_plugin"]
