"""The loop knows nothing about navigation: no import of it, and a second domain plugs in."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).parent
NAVIGATION = (
    "currigen.domains.navigation.arena",
    "currigen.domains.navigation.sim",
    "currigen.qd",
    "currigen.gp",
    "currigen.domains",
)


def _loaded_after(code: str) -> list[str]:
    probe = code + (
        "\nimport json, sys\n"
        "print(json.dumps(sorted(m for m in sys.modules if m.startswith('currigen'))))\n"
    )
    env = {**os.environ, "PYTHONPATH": str(HERE)}
    out = subprocess.run(
        [sys.executable, "-c", probe], capture_output=True, text=True, env=env, check=True
    )
    return json.loads(out.stdout.strip().splitlines()[-1])


def _navigation(modules: list[str]) -> list[str]:
    return [m for m in modules if m.startswith(NAVIGATION)]


def test_importing_the_curriculum_package_loads_no_navigation_module():
    loaded = _loaded_after("import currigen.curriculum")
    assert "currigen.curriculum._loop" in loaded
    assert _navigation(loaded) == []


def test_a_whole_run_on_a_second_domain_loads_no_navigation_module(tmp_path):
    code = f"""
from pathlib import Path
from toy_number_domain import number_plugin
from currigen.curriculum import RunConfig, TeacherOptions, run_curriculum
from currigen.teachers import make_teacher
for spec in ("procedural", "random"):
    config = RunConfig(teacher=spec, domain="number", stages=4, evaluations=30, seed=1)
    options = TeacherOptions(feedback="npb", n_stages=4, seed=5)
    summary = run_curriculum(config, Path({str(tmp_path)!r}) / spec,
                             plugin=number_plugin(), teacher=make_teacher(spec, options))
    assert summary.status == "complete" and len(summary.stages) == 4, summary
"""
    loaded = _loaded_after(code)
    assert "currigen.teachers.procedural" in loaded
    assert _navigation(loaded) == []
    summary = json.loads((tmp_path / "procedural" / "summary.json").read_text())
    assert [s["case_name"] for s in summary["stages"]] == ["s0", "s1", "s2", "s3"]
