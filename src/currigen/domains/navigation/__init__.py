"""The navigation plug-in: arenas as cases, GP policies optimized by the generic MAP-Elites.

:class:`NavigationDomain` reads, checks, repairs, generates and draws arenas;
:class:`NavigationProblem` is navigation's evaluation (trees through the simulator) in the form
the generic :class:`currigen.qd.MapElitesOptimizer` and :class:`currigen.qd.MapElitesAssessor`
take. The assessor alone holds the held-out test arenas, with its own evaluator (and cache).

The plug-in is one package. Its subpackages are the domain's parts: ``arena`` (arenas, their
text and file formats, built-in sets, generators, pictures), ``sim`` (the robot, its sensors and
the numba episode kernel), ``bench`` (``currigen bench``) and ``teachers`` (the offline
teachers). The core reaches it only through :func:`make_plugin` and the objects it returns.

Names load lazily, so that importing one subpackage (``arena`` for ``currigen arena``) does not
pull in the optimizer and pyribs.
"""

from __future__ import annotations

import importlib
from typing import Any

_LAZY = {
    "DEFAULT_PROFILE": "_profile",
    "EXTRAS": "_optimizer",
    "PROFILES": "_profile",
    "make_evaluator": "_optimizer",
    "policy_record": "_profile",
    "profile_named": "_profile",
    "profile_record": "_profile",
    "QUALITY_SCALE": "_domain",
    "NavigationDomain": "_domain",
    "NavigationOptions": "_optimizer",
    "NavigationProblem": "_optimizer",
    "bag_evaluation": "_optimizer",
    "make_plugin": "_plugin",
    "train_stage": "_optimizer",
}


def __getattr__(name: str) -> Any:
    module = _LAZY.get(name)
    if module is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return getattr(importlib.import_module(f"{__name__}.{module}"), name)


__all__ = sorted(_LAZY)
