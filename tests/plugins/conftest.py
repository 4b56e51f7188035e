"""``example_plugin``: the package in ``currigen_example/`` installed for a test module.

Installing a wheel unpacks its package next to a ``*.dist-info`` folder whose
``entry_points.txt`` lists what ``[project.entry-points]`` declares; that is what
``importlib.metadata`` reads. The fixture does exactly that into a temporary site folder, from
the package's own ``pyproject.toml``, and puts the folder on ``sys.path`` and ``PYTHONPATH``
(for subprocesses). It needs no network, no build backend and leaves the venv untouched.
"""

from __future__ import annotations

import importlib
import os
import shutil
import sys
import tomllib
from pathlib import Path

import pytest

EXAMPLE = Path(__file__).parent / "currigen_example"


def install_into(site: Path, source: Path = EXAMPLE) -> Path:
    """Install the package at ``source`` (a pyproject.toml + package folder) into ``site``."""
    project = tomllib.loads((source / "pyproject.toml").read_text())["project"]
    package = project["name"].replace("-", "_")
    shutil.copytree(source / package, site / package)
    info = site / f"{package}-{project['version']}.dist-info"
    info.mkdir(parents=True)
    (info / "METADATA").write_text(
        f"Metadata-Version: 2.1\nName: {project['name']}\nVersion: {project['version']}\n"
    )
    lines = []
    for group, points in project["entry-points"].items():
        lines.append(f"[{group}]")
        lines += [f"{name} = {target}" for name, target in points.items()]
        lines.append("")
    (info / "entry_points.txt").write_text("\n".join(lines))
    (info / "top_level.txt").write_text(package + "\n")
    return site


@pytest.fixture(scope="module")
def example_plugin(tmp_path_factory):
    """The example package installed for one test module; yields its site folder."""
    site = install_into(tmp_path_factory.mktemp("site"))
    old_path, old_env = list(sys.path), os.environ.get("PYTHONPATH")
    sys.path.insert(0, str(site))
    os.environ["PYTHONPATH"] = os.pathsep.join(p for p in (str(site), old_env) if p)
    importlib.invalidate_caches()
    yield site
    sys.path[:] = old_path
    if old_env is None:
        os.environ.pop("PYTHONPATH", None)
    else:
        os.environ["PYTHONPATH"] = old_env
    for name in [m for m in sys.modules if m.split(".")[0] == "currigen_example"]:
        del sys.modules[name]
