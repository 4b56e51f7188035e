"""The real campaign backend: ``currigen.curriculum.run_curriculum`` and ``resume_run``.

Imported in the worker only, so the campaign driver itself never loads numba or the optimizer.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any


def start(config: dict[str, Any], out_dir: Path) -> None:
    """Run a new curriculum into ``out_dir`` from ``RunConfig`` fields."""
    from currigen.curriculum import RunConfig, run_curriculum

    run_curriculum(RunConfig.model_validate(config), out_dir)


def resume(out_dir: Path) -> None:
    """Continue the interrupted run in ``out_dir``."""
    from currigen.curriculum import resume_run

    resume_run(out_dir)
