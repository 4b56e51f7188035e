"""Entry points: how a separately installed package adds a teacher, a provider or a domain.

A package declares, in its ``pyproject.toml``::

    [project.entry-points."currigen.teachers"]
    my-teacher = "my_package.teacher:TEACHER"        # a currigen.teachers.TeacherPlugin
    [project.entry-points."currigen.providers"]
    my-provider = "my_package.provider:MyProvider"   # a currigen.llm.BaseProvider subclass
    [project.entry-points."currigen.domains"]
    my-domain = "my_package.domain:make_plugin"      # factory(test_cases, options) -> plug-in

The entry point's name is the short name users type. Built-in names win over installed ones, so
a plug-in can add names but never change what a built-in name means. Entry points are looked
up when a name is needed (not cached), and an entry point is imported only when its name is
used or every name is listed.
"""

from __future__ import annotations

from importlib.metadata import EntryPoint, entry_points
from typing import Any

TEACHERS = "currigen.teachers"
PROVIDERS = "currigen.providers"
DOMAINS = "currigen.domains"


class PluginError(RuntimeError):
    """An installed plug-in could not be loaded; the message names the package and the fix."""


def installed(group: str) -> dict[str, EntryPoint]:
    """The entry points of ``group`` by name; the first on ``sys.path`` wins, as imports do."""
    found: dict[str, EntryPoint] = {}
    for point in entry_points(group=group):
        found.setdefault(point.name, point)
    return found


def load(point: EntryPoint, kind: str) -> Any:
    """Import what ``point`` names, or raise :class:`PluginError` saying which package failed."""
    package = point.dist.name if point.dist is not None else "an unknown package"
    try:
        return point.load()
    except Exception as exc:
        raise PluginError(
            f"the {kind} {point.name!r} installed by {package} failed to load "
            f"({type(exc).__name__}: {exc}); fix or uninstall {package}"
        ) from exc
