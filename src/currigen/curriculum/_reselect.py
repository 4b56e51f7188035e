"""Change which policy a run's ``best.json`` holds (``resume --select``), without rerunning it.

``select`` changes no result (see :mod:`currigen.curriculum._selection`), so a run may switch:
the choice is recorded in ``config.json`` and ``summary.json``, and a complete run gets its
``best.json`` rewritten at once from what its last stage saved (s_v is ``best_validated.json``;
s* is the best member of the last stage's archive). A run that is not complete writes
``best.json`` with the new choice after its next stage.
"""

from __future__ import annotations

from pathlib import Path
from typing import Literal

from currigen._atomic import atomic_write_bytes, atomic_write_json
from currigen.curriculum._config import RunConfig
from currigen.curriculum._rundir import RunDirectory, RunDirectoryError, read_json
from currigen.curriculum._selection import BEST_VALIDATED

Select = Literal["train", "validation"]


def change_selection(run_dir: RunDirectory, select: Select) -> RunConfig:
    """Record ``select`` for the run in ``run_dir`` and, when it is complete, rewrite
    ``best.json``; returns the updated configuration.

    Raises:
        RunDirectoryError: the run recorded no s_v (``select = "validation"`` in a run of an
            older version, or of a domain that draws no cases).
    """
    config = run_dir.load_config()
    summary = run_dir.read_summary()
    validated = run_dir.root / BEST_VALIDATED
    recorded_stages = summary is not None and bool(summary.stages)
    if select == "validation" and recorded_stages and not validated.exists():
        raise RunDirectoryError(
            f"{run_dir.root} holds no {BEST_VALIDATED} (its run chose no s_v: an older "
            "version, or a domain that draws no cases), so best.json cannot hold s_v; "
            "keep --select train"
        )
    if config.select != select:
        config = config.model_copy(update={"select": select})
        _record(run_dir.config_path, select)
        if summary is not None:
            _record(run_dir.summary_path, select, key="config")
    if summary is None or summary.status != "complete":
        return config
    if select == "validation":
        atomic_write_bytes(run_dir.best_path, validated.read_bytes())
    else:
        from currigen.curriculum._runner import resolve_plugin

        optimizer = resolve_plugin(config).optimizer
        last = run_dir.stage_dir(summary.stages[-1].stage)
        optimizer.save_best(optimizer.load_state(last), run_dir.best_path)
    return config


def _record(path: Path, select: Select, *, key: str | None = None) -> None:
    """Set ``select`` in a JSON record (under ``key``), keeping everything else as written."""
    data = read_json(path)
    target = data if key is None else data.setdefault(key, {})
    target["select"] = select
    atomic_write_json(path, data)
