"""Domain plug-ins for the curriculum loop, by name, in one place.

A plug-in is a :class:`currigen.curriculum.DomainPlugin` (domain, optimizer, assessor) built by
a factory ``factory(test_cases, options)``. The built-in ones are listed here by
``"module:attribute"`` path and imported on first use; a separately installed package adds one
through the ``currigen.domains`` entry point (see :mod:`currigen._plugins` and
docs/extending.md), and :func:`register_domain` adds one in-process. No change to the loop.

This module is the one place outside a plug-in that names its modules, as ``"module:attr"``
strings resolved by ``importlib`` when they are first needed: the plug-in factory, and the
prompt presets a built-in plug-in ships (:func:`domain_presets`) and the commands it adds to
``currigen`` (:func:`domain_commands`).
"""

from __future__ import annotations

import importlib
from collections.abc import Mapping
from importlib import resources
from importlib.resources.abc import Traversable
from typing import TYPE_CHECKING, Any

from currigen._plugins import DOMAINS, PluginError, installed, load

if TYPE_CHECKING:  # the loop's contracts are imported when a plug-in is built, not before:
    # ``currigen --help`` reads the command table below without loading them.
    from currigen.curriculum import DomainPlugin, DomainView, PluginFactory

_REGISTRY: dict[str, str | PluginFactory] = {
    "navigation": "currigen.domains.navigation._plugin:make_plugin",
}

# Prompt presets the built-in plug-ins ship, by name: "package:folder", a folder of templates
# inside the package (read as package data, so naming it imports only the package itself).
_PRESETS: dict[str, str] = {
    "paper": "currigen.domains.navigation:prompts/paper",
}

# The commands a built-in plug-in adds to ``currigen``: "module:attr" of a table
# {command: ("module:attr" of the click command, one-line help)} in a module that imports
# nothing (the commands themselves load when they run).
_COMMANDS: tuple[str, ...] = ("currigen.domains.navigation.cli:COMMANDS",)


def domain_presets() -> dict[str, Traversable]:
    """The prompt presets that the built-in plug-ins ship (their wording is the domain's), by
    name, as folders of templates."""
    found = {}
    for name, where in _PRESETS.items():
        package, _, folder = where.partition(":")
        found[name] = resources.files(package).joinpath(folder)
    return found


def domain_commands() -> dict[str, tuple[str, str]]:
    """The commands the built-in plug-ins add, by name: ("module:attr", one-line help)."""
    found: dict[str, tuple[str, str]] = {}
    for where in _COMMANDS:
        module_name, _, attr = where.partition(":")
        found.update(getattr(importlib.import_module(module_name), attr))
    return found


def register_domain(name: str, factory: str | PluginFactory, *, replace: bool = False) -> None:
    """Make a domain selectable by ``name`` (``RunConfig.domain``) in this process."""
    if name in _REGISTRY and not replace:
        raise ValueError(f"domain {name!r} is already registered; pass replace=True to override")
    _REGISTRY[name] = factory


def available_domains() -> list[str]:
    """Every domain name: built-ins, then installed ones."""
    return [*_REGISTRY, *(n for n in installed(DOMAINS) if n not in _REGISTRY)]


def _factory(name: str) -> PluginFactory:
    factory = _REGISTRY.get(name)
    if factory is None:
        point = installed(DOMAINS).get(name)
        if point is None:
            raise ValueError(
                f"unknown domain {name!r}; choose one of: {', '.join(available_domains())}"
            )
        return load(point, "domain")
    if isinstance(factory, str):
        module_name, _, attr = factory.partition(":")
        factory = getattr(importlib.import_module(module_name), attr)
    return factory


def make_plugin(
    name: str, test_cases: str | None = "builtin:test", options: Mapping[str, Any] | None = None
) -> DomainPlugin:
    """Build the plug-in ``name`` with held-out cases ``test_cases`` and optimizer ``options``.

    ``test_cases`` None builds it without held-out cases: to describe, estimate or report,
    never to assess (nothing is read from the test set).

    Raises:
        ValueError: unknown domain name (the message lists the known ones).
    """
    return _factory(name)(test_cases, dict(options or {}))


def domain_view(name: str, options: Mapping[str, Any] | None = None) -> DomainView:
    """The view of the domain ``name`` as a run with optimizer ``options`` builds it.

    A run recorded with a domain this installation cannot build (a plug-in not installed
    here, or options it no longer takes) gets :class:`~currigen.curriculum.GenericView`, so
    that its records can still be read.
    """
    from currigen.curriculum import GenericView

    try:
        return make_plugin(name, None, options).view
    except (ValueError, TypeError, PluginError):
        return GenericView(name)


__all__ = [
    "available_domains",
    "domain_commands",
    "domain_presets",
    "domain_view",
    "make_plugin",
    "register_domain",
]
