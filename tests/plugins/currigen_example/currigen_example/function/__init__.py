"""The ``function`` domain: GP trees that match target curves, trained by the generic MAP-Elites.

A case is a target curve ``y(x) = c0 + c1 x + c2 x^2 + c3 x^3`` on ``x`` in [-1, 1], written as
its coefficients. A policy is a GP tree of ``currigen.gp`` whose one input is ``x``. The
loop, the MAP-Elites stage, its archive, the warm start, the assessor and the teachers are
currigen's own, unchanged; this package only says what a case is, how a tree scores on one
(with currigen's GP evaluator) and what people read about a run (its view).
"""

from collections.abc import Mapping
from typing import Any

from currigen.curriculum import DomainPlugin
from currigen.qd import MapElitesAssessor, MapElitesConfig, MapElitesOptimizer
from currigen_example.function._domain import Curve, FunctionDomain
from currigen_example.function._problem import FunctionProblem
from currigen_example.function._view import FunctionView


def make_plugin(test_cases: str | None = "builtin:test", options: Mapping[str, Any] | None = None):
    """The plug-in: ``options`` are :class:`currigen.qd.MapElitesConfig` fields; no
    ``test_cases`` (None) for a plug-in that only describes runs (report, estimate)."""
    domain = FunctionDomain()
    config = MapElitesConfig(**dict(options or {}))
    held_out = [] if test_cases is None else domain.load_cases(test_cases)
    return DomainPlugin(
        domain=domain,
        optimizer=MapElitesOptimizer(FunctionProblem(), config),
        assessor=MapElitesAssessor(FunctionProblem(), held_out),
        view=FunctionView(),
    )


__all__ = ["Curve", "FunctionDomain", "FunctionProblem", "FunctionView", "make_plugin"]
