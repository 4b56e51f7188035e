"""Same-seed records of ``run`` and ``train`` are the bytes that main wrote on 2026-12-23.

``tests/data/records_2026-12-23`` holds the JSON records of two commands run on main at
b2578a9 (before the plug-in layout, the ``jgea`` profile and validation-chosen policies):

    currigen run --teacher procedural --stages 2 --evals 120 --seed 3 -q --no-report
    currigen train --arenas builtin:expert --evals 200 --seed 5

Every later change must leave them identical, except for the timing fields that
docs/architecture.md lists and the record fields added since, which ``ADDED`` names one by one
(a field that changes value, rather than appears, fails the test), and the fields that moved,
which ``MOVED`` maps from their old key to their new place (their value must be the same
there). PNG files are left out: their bytes depend on the installed matplotlib, not on our code.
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
    # Issue 25 (options): the teacher's own options, one mapping that the teacher validates.
    # It holds the moved fields below (checked in _moved_out) and nothing else in these records.
    "config.json": ["select", "selection_size", "teacher_options"],
    "metrics.json": ["f_val", "f_val_test"],
    "summary.json": [
        "config.select",
        "config.selection_size",
        "config.teacher_options",
        "stages[].metrics.f_val",
        "stages[].metrics.f_val_test",
    ],
}

# Issue 25 (options): the teacher fields of the run configuration moved into
# ``teacher_options``. Old key -> new dotted path, for config.json and for summary.json's
# ``config``. A teacher option is recorded only when it is given, so an old value that meant
# "the teacher's default" (``DEFAULT_MEANT``: None, or the ``paper`` preset, which the offline
# teacher of these records never read) has no new place; any other value must be found at its
# new path, unchanged. ``currigen._legacy.upgrade_run_config`` reads old directories this way.
_TEACHER_FIELDS = {
    "provider": "teacher_options.provider",
    "prompt": "teacher_options.prompt",
    "candidates": "teacher_options.candidates",
    "manual_timeout_s": "teacher_options.timeout_s",
}
MOVED: dict[str, dict[str, str]] = {
    "config.json": _TEACHER_FIELDS,
    "summary.json": {f"config.{old}": f"config.{new}" for old, new in _TEACHER_FIELDS.items()},
}
DEFAULT_MEANT = {"provider": None, "prompt": "paper", "candidates": None, "manual_timeout_s": None}

_ABSENT = object()


def _take(item: dict, dotted: str):
    """Remove the field at ``dotted`` from ``item`` and return its value (``_ABSENT`` if none)."""
    *parents, last = dotted.split(".")
    target = item
    for key in parents:
        target = target.get(key, {}) if isinstance(target, dict) else {}
    return target.pop(last, _ABSENT) if isinstance(target, dict) else _ABSENT


def _moved_out(expected: list, actual: list, name: str) -> None:
    """Check every moved field's value at its new place, then take it out of both records;
    what is left of the new ``teacher_options`` must be empty."""
    for old_item, new_item in zip(expected, actual, strict=True):
        for old, new in MOVED.get(name, {}).items():
            before, after = _take(old_item, old), _take(new_item, new)
            if after is _ABSENT:
                meant = DEFAULT_MEANT[old.rsplit(".", 1)[-1]]
                assert before is _ABSENT or before == meant, f"{name}: {old} = {before!r} is lost"
            else:
                assert after == before, f"{name}: {old} = {before!r} but {new} = {after!r}"
        for dotted in ADDED.get(name, []):
            if dotted.endswith("teacher_options"):
                left = _take(new_item, dotted)
                assert left in (_ABSENT, {}), f"{name}: {dotted} holds {left!r} besides the moved"


def _without_added(data: list, name: str) -> list:
    for item in data:
        for added in ADDED.get(name, []):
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
        old, new = _without_timing(expected / rel, fields), _without_timing(actual / rel, fields)
        _moved_out(old, new, Path(rel).name)
        assert _without_added(new, Path(rel).name) == _without_added(old, Path(rel).name), rel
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
