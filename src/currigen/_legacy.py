"""Readers of the on-disk formats that earlier versions of currigen wrote.

Run-directory format 1 (currigen 0.1.0, before the domain-neutral metrics contract) was written
when navigation was the only domain, and it named the per-case numbers after it:

* a per-case score was ``{"name", "fitness", "final_distance", "reached"}``; format 2 writes
  ``{"name", "fitness", "quality", "solved", "extras"}``, and navigation's quality *is* the
  final distance, so ``final_distance`` becomes both ``quality`` and ``extras.final_distance``
  and ``reached`` becomes ``solved``;
* ``progression.json`` held the per-case quality under ``final_distance``;
* ``archive.json`` (``currigen-archive/1``) held ``case_final_distance`` and ``tree`` per elite
  and one ``bins`` / ``descriptor_range`` for both descriptors.

Each function takes the parsed JSON of one record and returns it in the current format; a
record that is already current comes back unchanged. They live here, outside the loop, so that
``currigen.curriculum`` names no domain's quantities while old run directories stay readable
(resume, report, campaign analysis).
"""

from __future__ import annotations

from typing import Any

_V1_QUALITY = "final_distance"
_V1_SOLVED = "reached"


def is_v1_case_score(row: Any) -> bool:
    """Whether ``row`` is a format-1 per-case score."""
    return isinstance(row, dict) and "quality" not in row and _V1_QUALITY in row


def upgrade_case_score(row: Any) -> Any:
    """A per-case score in the current ``{name, fitness, quality, solved, extras}`` form."""
    if not is_v1_case_score(row):
        return row
    rest = {k: v for k, v in row.items() if k not in ("name", "fitness", _V1_QUALITY, _V1_SOLVED)}
    return {
        "name": row["name"],
        "fitness": row["fitness"],
        "quality": row[_V1_QUALITY],
        "solved": row.get(_V1_SOLVED, False),
        "extras": {_V1_QUALITY: row[_V1_QUALITY], **rest},
    }


def upgrade_progression(data: dict[str, Any]) -> dict[str, Any]:
    """A ``progression.json`` mapping with the per-case quality under ``quality``."""
    if "quality" in data or _V1_QUALITY not in data:
        return data
    return {("quality" if k == _V1_QUALITY else k): v for k, v in data.items()}


ARCHIVE_V1 = "currigen-archive/1"


def upgrade_archive(data: dict[str, Any]) -> dict[str, Any]:
    """An ``archive.json`` mapping in format ``currigen-archive/2``."""
    if data.get("format") != ARCHIVE_V1:
        return data
    n_descriptors = 2  # format 1 had exactly two descriptors sharing one grid and range
    renamed = {"case_final_distance": "case_quality", "tree": "solution"}
    elites = [{renamed.get(k, k): v for k, v in e.items()} for e in data.get("elites", [])]
    return {
        "format": "currigen-archive/2",
        "bins": [int(data["bins"])] * n_descriptors,
        "descriptor_ranges": [list(data["descriptor_range"])] * n_descriptors,
        "case_names": list(data.get("case_names", ())),
        "elites": elites,
    }


#: Run-configuration fields that currigen 0.1.0 kept at the top level of ``config.json`` (run
#: format 2 as main wrote it until the teachers got their own options) and that are now options
#: of the teacher, in ``teacher_options``: old key -> option name.
MOVED_TEACHER_FIELDS: dict[str, str] = {
    "provider": "provider",
    "prompt": "prompt",
    "candidates": "candidates",
    "manual_timeout_s": "timeout_s",
}

#: The value each moved field held when it meant "the teacher's default" (or, for a teacher
#: without that option, nothing at all): such a value is dropped, not moved.
MOVED_FIELD_DEFAULTS: dict[str, Any] = {
    "provider": None,
    "prompt": "paper",
    "candidates": None,
    "manual_timeout_s": None,
}


def upgrade_run_config(data: Any) -> Any:
    """A run configuration with the moved teacher fields inside ``teacher_options``.

    ``{"teacher": "hybrid", "candidates": 6, "prompt": "paper", ...}`` becomes
    ``{"teacher": "hybrid", "teacher_options": {"candidates": 6}, ...}``: a field that held its
    default is dropped (the teacher's own default is the same), any other value moves under
    its option name. A ``teacher_options`` entry that is already there wins.
    """
    if not isinstance(data, dict) or not any(k in data for k in MOVED_TEACHER_FIELDS):
        return data
    out = {k: v for k, v in data.items() if k not in MOVED_TEACHER_FIELDS}
    options = dict(out.get("teacher_options") or {})
    for old, option in MOVED_TEACHER_FIELDS.items():
        if old in data and data[old] != MOVED_FIELD_DEFAULTS[old]:
            options.setdefault(option, data[old])
    out["teacher_options"] = options
    return out
