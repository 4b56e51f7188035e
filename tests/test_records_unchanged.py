"""Same-seed records of ``run`` and ``train`` are the bytes that main wrote on 2026-12-23.

``tests/data/records_2026-12-23`` holds the JSON records of two commands run on main at
b2578a9 (before the plug-in layout, the ``jgea`` profile and validation-chosen policies):

    currigen run --teacher procedural --stages 2 --evals 120 --seed 3 -q --no-report
    currigen train --arenas builtin:expert --evals 200 --seed 5

Every later change must leave them identical, except for the timing fields that
docs/architecture.md lists and the record fields added since, which ``ADDED`` names one by one
(a field that changes value, rather than appears, fails the test). PNG files are left out:
their bytes depend on the installed matplotlib, not on our code.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from click.testing import CliRunner
from tests.test_reproducible_artifacts import _drop, _without_timing, timing_fields

from currigen.cli.main import cli

RECORDS = Path(__file__).parent / "data" / "records_2026-12-23"

# file name -> fields that did not exist on 2026-12-23, as paths of the timing table
# (``a.b``, ``a[].b``); "<files>" lists whole files that did not exist.
ADDED: dict[str, list[str]] = {
    # issue 27: s_v, the policy chosen on a selection bag, and which policy best.json holds.
    "<files>": ["best_validated.json"],
    "config.json": ["select", "selection_size"],
    "metrics.json": ["f_val", "f_val_test"],
    "summary.json": [
        "config.select",
        "config.selection_size",
        "stages[].metrics.f_val",
        "stages[].metrics.f_val_test",
    ],
}


def _load(path: Path, fields: list[str]) -> list:
    data = _without_timing(path, fields)
    for item in data:
        for added in ADDED.get(path.name, []):
            _drop(item, added.split("."))
    return data


def _compare(expected: Path, actual: Path) -> list[str]:
    timing = timing_fields()
    names = sorted(p.relative_to(expected).as_posix() for p in expected.rglob("*.json*"))
    written = sorted(
        p.relative_to(actual).as_posix()
        for p in actual.rglob("*.json*")
        if p.relative_to(actual).as_posix() not in ADDED.get("<files>", [])
    )
    assert written == names
    for rel in names:
        fields = timing.get(Path(rel).name, [])
        assert _load(actual / rel, fields) == _load(expected / rel, fields), rel
    return names


def test_train_writes_the_records_of_2026_12_23(tmp_path):
    args = ["train", "--arenas", "builtin:expert", "--evals", "200", "--seed", "5"]
    result = CliRunner().invoke(cli, [*args, "--out", str(tmp_path / "train")])
    assert result.exit_code == 0, result.output
    names = _compare(RECORDS / "train", tmp_path / "train")
    assert {"best.json", "archive.json", "progression.json", "result.json"} <= set(names)


@pytest.mark.slow
def test_run_writes_the_records_of_2026_12_23(tmp_path):
    args = ["run", "--teacher", "procedural", "--stages", "2", "--evals", "120", "--seed", "3"]
    result = CliRunner().invoke(cli, [*args, "--out", str(tmp_path / "run"), "-q", "--no-report"])
    assert result.exit_code == 0, result.output
    names = _compare(RECORDS / "run", tmp_path / "run")
    assert "stages/stage_02/archive.json" in names and "transcript.jsonl" in names
