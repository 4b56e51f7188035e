"""The run directory on disk: layout, crash-safe writes and content-addressed images.

Every file is replaced atomically (a temporary file in the same folder, fsync, ``os.replace``),
and every JSONL line is flushed and fsynced, so a run killed at any instant leaves either the old
or the new version of each file, never half of one. ``summary.json`` is the commit point of a
stage: a stage counts as done only once the summary lists it.

``config.json`` holds the resolved :class:`RunConfig` and, ahead of it, who wrote the run: the
run-directory ``format``, the ``currigen_version`` and the ``backend`` (``"currigen"``, the real
optimizer loop). Those provenance keys are never compared when a run is continued, except that a
directory written by another backend (a test fake, say) is refused.
"""

from __future__ import annotations

import hashlib
import importlib
import json
import os
from pathlib import Path
from typing import Any, TypeVar

from pydantic import BaseModel, ValidationError

from currigen import __version__
from currigen import _safe_json as safe_json
from currigen._atomic import atomic_write_bytes, atomic_write_json
from currigen._legacy import upgrade_run_config
from currigen.curriculum._config import RESULT_NEUTRAL_FIELDS, RunConfig
from currigen.curriculum._records import RUN_FORMAT, RunSummary

#: The run formats this version reads: its own, and format 1 (no ``format`` key at all).
READABLE_FORMATS = (RUN_FORMAT,)

RecordT = TypeVar("RecordT", bound=BaseModel)

#: The backend name this loop records; a run directory written by any other is refused.
BACKEND = "currigen"

# Where a teacher's options are resolved; looked up by name, as the runner does.
_TEACHERS_MODULE = "currigen.teachers"

#: Keys of ``config.json`` that record who wrote the run rather than how it runs.
PROVENANCE_KEYS = ("format", "currigen_version", "backend")


class RunDirectoryError(RuntimeError):
    """The directory cannot be used for this run; the message says what to do instead."""


def append_jsonl(path: Path, obj: Any) -> None:
    """Append one JSON line, flushed and fsynced before returning."""
    line = json.dumps(obj, separators=(",", ":"), allow_nan=True) + "\n"
    with open(path, "ab") as handle:
        handle.write(line.encode())
        handle.flush()
        os.fsync(handle.fileno())


def read_json(path: Path) -> Any:
    """A run file's JSON; a damaged file raises :class:`RunDirectoryError` naming it."""
    try:
        return safe_json.loads(path.read_bytes().decode("utf-8"), source=str(path))
    except (UnicodeDecodeError, ValueError) as exc:
        detail = str(exc).removeprefix(f"{path}: ")
        raise RunDirectoryError(
            f"{path} is damaged ({detail}); it was edited or cut off. Restore it from a "
            "backup, or start the run again in a new directory"
        ) from None


def read_record(path: Path, model: type[RecordT]) -> RecordT:
    """A run file read into its typed record (``case.json``, ``validation.json``, ...); a file
    that parses but does not hold the record raises :class:`RunDirectoryError` naming it."""
    data = read_json(path)
    try:
        return model.model_validate(data)
    except ValidationError as exc:
        raise RunDirectoryError(_not_a_record(path, exc)) from None


def read_records(path: Path, model: type[RecordT]) -> list[RecordT]:
    """A run file that holds a JSON list of ``model`` records (a batch ``curriculum.json``)."""
    data = read_json(path)
    if not isinstance(data, list):
        raise RunDirectoryError(
            f"{path} is damaged (a list of records was expected); it was edited or written by "
            "another version: restore it, or start the run again in a new directory"
        )
    try:
        return [model.model_validate(item) for item in data]
    except ValidationError as exc:
        raise RunDirectoryError(_not_a_record(path, exc)) from None


def _not_a_record(path: Path, exc: ValidationError) -> str:
    first = exc.errors()[0]
    where = ".".join(map(str, first["loc"])) or "(top level)"
    more = f" and {exc.error_count() - 1} more" if exc.error_count() > 1 else ""
    return (
        f"{path} is not a record this version reads ({where}: {first['msg']}{more}); it was "
        "edited or written by another version: restore it, or start the run again in a new "
        "directory"
    )


def check_format(path: Path, data: Any) -> None:
    """Refuse a run file of a format this version does not read (a newer version's, say):
    continuing it would mix two layouts in one directory."""
    if not isinstance(data, dict) or "format" not in data:
        return  # format 1 had no marker; a document that is no mapping fails its own check
    found = data["format"]
    if found not in READABLE_FORMATS:
        shown = repr(found)[:60]
        raise RunDirectoryError(
            f"{path} is of run format {shown}, which this version of currigen does not read "
            f"(it reads {', '.join(READABLE_FORMATS)}); it was written by another version. Use "
            "that version, or start the run again in a new directory"
        )


def config_document(config: RunConfig) -> dict[str, Any]:
    """What ``config.json`` holds: the provenance keys, then the resolved configuration."""
    provenance = {"format": RUN_FORMAT, "currigen_version": __version__, "backend": BACKEND}
    return {**provenance, **config.to_json_dict()}


def split_config_document(data: dict[str, Any]) -> tuple[dict[str, Any], dict[str, Any]]:
    """``(provenance, configuration)`` of a ``config.json``; format 1 has no provenance."""
    provenance = {k: data[k] for k in PROVENANCE_KEYS if k in data}
    return provenance, {k: v for k, v in data.items() if k not in PROVENANCE_KEYS}


def _comparable(config: dict[str, Any]) -> dict[str, Any]:
    """A configuration as two runs are compared: as ``resume`` reads it (fields an older
    version did not write take their defaults; the teacher fields it kept at the top level are
    teacher options, see :mod:`currigen._legacy`), without the fields that change no result,
    and with the teacher's options in full (the given ones and the teacher's defaults), so that
    ``--prompt paper`` and no ``--prompt`` are the same run."""
    try:
        config = RunConfig.model_validate(config).to_json_dict()
    except ValidationError:
        config = upgrade_run_config(config)  # compared as it is; it matches no valid config
    teachers = importlib.import_module(_TEACHERS_MODULE)
    options = teachers.resolved_options(
        config.get("teacher", ""), config.get("teacher_options", {})
    )
    out = {k: v for k, v in config.items() if k not in RESULT_NEUTRAL_FIELDS}
    return {**out, "teacher_options": options}


def _same_run(recorded: dict[str, Any], config: dict[str, Any]) -> bool:
    """Whether two configurations are the same run (see :func:`_comparable`).

    A missing feedback modality (``None``) matches any: only teachers that read no feedback
    record none, and their runs do not depend on it. So a run directory written before such
    teachers stopped recording ``npb`` still continues.
    """
    recorded, config = _comparable(recorded), _comparable(config)
    if recorded == config:
        return True
    if None not in (recorded.get("feedback"), config.get("feedback")):
        return False
    return {**recorded, "feedback": None} == {**config, "feedback": None}


class RunDirectory:
    """Paths and reads/writes of one run directory (``RUN/`` in docs/architecture.md)."""

    def __init__(self, root: Path):
        self.root = Path(root)

    # layout -------------------------------------------------------------------------------
    @property
    def config_path(self) -> Path:
        return self.root / "config.json"

    @property
    def summary_path(self) -> Path:
        return self.root / "summary.json"

    @property
    def transcript_path(self) -> Path:
        return self.root / "transcript.jsonl"

    @property
    def best_path(self) -> Path:
        return self.root / "best.json"

    def stage_dir(self, stage: int) -> Path:
        """``stages/stage_01`` for stage 1."""
        return self.root / "stages" / f"stage_{stage:02d}"

    def relative(self, path: Path) -> str:
        """``path`` relative to the run root, with forward slashes."""
        return path.relative_to(self.root).as_posix()

    # creation -----------------------------------------------------------------------------
    def check(self, config: RunConfig) -> bool:
        """Whether ``config`` can run here, without changing anything.

        Returns:
            True if the directory already holds this same run (the caller continues it),
            False if it is missing or empty.

        Raises:
            RunDirectoryError: the directory holds something else.
        """
        if self.root.exists() and not self.root.is_dir():
            raise RunDirectoryError(f"{self.root} is a file; choose a directory for --out")
        if self.root.is_dir() and not self._unstarted():
            if not self.config_path.exists():
                raise RunDirectoryError(
                    f"{self.root} is not empty and holds no currigen run; choose a new directory"
                )
            existing = self._recorded_config()
            if not _same_run(existing, config.to_json_dict()):
                raise RunDirectoryError(
                    f"{self.root} holds a different run (its config.json differs); continue it "
                    f"with `currigen resume {self.root}` or choose a new directory"
                )
            return True
        return False

    def _unstarted(self) -> bool:
        """Whether the directory is recognisably empty: nothing, or only what a start killed
        before ``config.json`` existed leaves (empty ``images``/``stages`` folders of an older
        version, a temporary ``config.json``)."""
        for entry in self.root.iterdir():
            if entry.name in ("images", "stages") and entry.is_dir():
                if any(entry.iterdir()):
                    return False
            elif not (entry.name.startswith(".config.json.") and entry.name.endswith(".tmp")):
                return False
        return True

    def prepare(self, config: RunConfig) -> bool:
        """Make the directory ready for ``config``; returns :meth:`check`'s answer.

        ``config.json`` is written first and atomically, so at every instant the directory is
        either recognisably empty (:meth:`_unstarted`) or a run that ``resume`` continues.
        """
        if self.check(config):
            return True
        self.root.mkdir(parents=True, exist_ok=True)
        self.remove_stale_temporaries()
        atomic_write_json(self.config_path, config_document(config))
        (self.root / "stages").mkdir(exist_ok=True)
        return False

    def remove_stale_temporaries(self) -> None:
        """Delete the temporary files of writes a killed run never finished (``.NAME.*.tmp``
        next to the file they were to replace); only the run's one writer calls this, before
        it writes anything."""
        if self.root.is_dir():
            for leftover in self.root.rglob(".*.tmp"):
                leftover.unlink(missing_ok=True)

    def load_config(self) -> RunConfig:
        """Read ``config.json``; explain what is wrong if this is not a run directory."""
        if not self.config_path.exists():
            if self.root.is_dir() and any(self.root.iterdir()) and self._unstarted():
                raise RunDirectoryError(
                    f"{self.root} holds a run stopped before it started (no config.json yet); "
                    f"start it again with `currigen run --out {self.root}` and its options"
                )
            raise RunDirectoryError(
                f"{self.root} holds no config.json, so it is not a currigen run directory; "
                "start a run with `currigen run --out DIR`"
            )
        try:
            return RunConfig.model_validate(self._recorded_config())
        except ValidationError as exc:
            fields = "; ".join(
                f"{'.'.join(map(str, e['loc'])) or 'config'}: {e['msg']}" for e in exc.errors()[:5]
            )
            raise RunDirectoryError(
                f"{self.config_path} is not a valid run config ({fields}); it was edited or "
                "written by another version: restore it, or start the run in a new directory"
            ) from None

    def provenance(self) -> dict[str, Any]:
        """The provenance keys of ``config.json`` (empty for a format-1 run)."""
        return split_config_document(read_json(self.config_path))[0]

    def _recorded_config(self) -> dict[str, Any]:
        """The configuration part of ``config.json``, after checking who wrote the run."""
        provenance, recorded = split_config_document(read_json(self.config_path))
        check_format(self.config_path, provenance)
        backend = provenance.get("backend", BACKEND)  # format 1 was only ever the real loop
        if backend != BACKEND:
            raise RunDirectoryError(
                f"{self.root} holds a run written by the {backend!r} backend, not by currigen's "
                "optimizer, so its results must not be continued or mixed with real ones; "
                "choose a new directory"
            )
        return recorded

    # images -------------------------------------------------------------------------------
    def store_image(self, png: bytes) -> str:
        """Store a PNG once by content; return its run-relative path ``images/<sha256>.png``."""
        digest = hashlib.sha256(png).hexdigest()
        path = self.root / "images" / f"{digest}.png"
        if not path.exists():  # the folder appears with the first image a teacher is sent
            path.parent.mkdir(exist_ok=True)
            atomic_write_bytes(path, png)
        return self.relative(path)

    # summary ------------------------------------------------------------------------------
    def read_summary(self) -> RunSummary | None:
        if not self.summary_path.exists():
            return None
        data = read_json(self.summary_path)
        check_format(self.summary_path, data)
        try:
            return RunSummary.model_validate(data)
        except ValidationError as exc:
            first = exc.errors()[0]
            where = ".".join(map(str, first["loc"])) or "(top level)"
            raise RunDirectoryError(
                f"{self.summary_path} is not a run summary this version reads ({where}: "
                f"{first['msg']}); it was edited or written by another version: restore it, "
                "or start the run again in a new directory"
            ) from None

    def write_summary(self, summary: RunSummary) -> None:
        data = summary.with_totals().model_dump(mode="json")
        for stage in data["stages"]:
            # Only batch runs list their curriculum; progressive entries keep the documented keys.
            if stage.get("curriculum") is None:
                stage.pop("curriculum", None)
        atomic_write_json(self.summary_path, data)
