"""Domain plug-ins for the curriculum loop, by name.

A plug-in is a :class:`currigen.curriculum.DomainPlugin` (domain, optimizer, assessor) built by
a factory ``factory(test_cases, options)``. Factories are registered by ``"module:attribute"``
path and imported on first use, so adding a domain needs one :func:`register_domain` call and
no change to the loop.
"""

from __future__ import annotations

import importlib
from collections.abc import Mapping
from typing import Any

from currigen.curriculum import DomainPlugin, PluginFactory

_REGISTRY: dict[str, str | PluginFactory] = {
    "navigation": "currigen.domains.navigation:make_plugin",
}


def register_domain(name: str, factory: str | PluginFactory, *, replace: bool = False) -> None:
    """Make a domain selectable by ``name`` (``RunConfig.domain``)."""
    if name in _REGISTRY and not replace:
        raise ValueError(f"domain {name!r} is already registered; pass replace=True to override")
    _REGISTRY[name] = factory


def available_domains() -> list[str]:
    """Registered domain names."""
    return list(_REGISTRY)


def make_plugin(
    name: str, test_cases: str = "builtin:test", options: Mapping[str, Any] | None = None
) -> DomainPlugin:
    """Build the plug-in ``name`` with held-out cases ``test_cases`` and optimizer ``options``.

    Raises:
        ValueError: unknown domain name (the message lists the known ones).
    """
    factory = _REGISTRY.get(name)
    if factory is None:
        raise ValueError(f"unknown domain {name!r}; choose one of: {', '.join(_REGISTRY)}")
    if isinstance(factory, str):
        module_name, _, attr = factory.partition(":")
        factory = getattr(importlib.import_module(module_name), attr)
    return factory(test_cases, dict(options or {}))


__all__ = ["available_domains", "make_plugin", "register_domain"]
