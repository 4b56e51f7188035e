"""One campaign job (a single run directory) and the function that executes it in a worker.

``execute_job`` is a plain module-level function of picklable arguments, so a process pool and
ray run exactly the same code. It never raises: a failure comes back as a ``JobResult`` with the
error, so one broken run does not stop a campaign.
"""

from __future__ import annotations

import importlib
import json
import os
import sys
import time
import traceback
from dataclasses import dataclass, field
from pathlib import Path
from types import ModuleType
from typing import Any, Literal

from currigen._atomic import atomic_write_text

#: The backend that really runs curricula (see ``currigen.experiments._backend`` for what a
#: backend module holds); a module path, so that it pickles by name into any worker. Only tests
#: pass another one, to ``run_campaign(backend=...)``; the command line has no way to.
DEFAULT_BACKEND = "currigen.experiments._backend"

#: What a run directory without a recorded backend (run-directory format 1) was written by.
_FORMAT_1_BACKEND = "currigen"

Variant = Literal["progressive", "batch"]


@dataclass(frozen=True)
class RunJob:
    """Everything a worker needs to produce one run directory.

    Attributes:
        key: Campaign-unique id, ``<method>/rep_<k>`` or ``<method>/rep_<k>_batch``.
        method: Method name.
        variant: ``progressive`` or ``batch``.
        rep: Repetition number, from 1.
        seed: The run's seed.
        out_dir: The run directory (absolute).
        config: ``RunConfig`` fields. For a batch job, the teacher and administration fields
            are filled in by the worker from ``source_dir``.
        source_dir: For a batch job, the finished progressive run whose cases it retrains on.
        batch_budget: For a batch job, its evaluations.
        work: Expected episodes, the unit of the campaign progress bar.
    """

    key: str
    method: str
    variant: Variant
    rep: int
    seed: int
    out_dir: str
    config: dict[str, Any] = field(default_factory=dict)
    source_dir: str | None = None
    batch_budget: int | None = None
    work: float = 1.0


@dataclass(frozen=True)
class JobResult:
    """The outcome of one job: ``complete``, ``failed`` or ``skipped`` (already complete)."""

    key: str
    status: str
    error: str | None = None
    wall_time_s: float = 0.0


def run_status(out_dir: str | Path) -> str:
    """``absent``, ``started`` (directory but no summary), ``running``, ``complete`` or ``failed``.

    ``running`` is also what an interrupted run leaves behind.
    """
    out_dir = Path(out_dir)
    summary = out_dir / "summary.json"
    if not summary.exists():
        return "started" if (out_dir / "config.json").exists() else "absent"
    try:
        return str(json.loads(summary.read_text(encoding="utf-8")).get("status", "running"))
    except (json.JSONDecodeError, OSError):
        return "running"  # caught mid-write; the run will rewrite it


def load_backend(module: str) -> ModuleType:
    """Import a backend module and check that it names itself.

    Raises:
        ImportError: the module is missing or has no ``NAME``.
    """
    backend = importlib.import_module(module)
    if not isinstance(getattr(backend, "NAME", None), str):
        raise ImportError(
            f"campaign backend {module!r} has no NAME; a backend module defines NAME, "
            "start(config, out_dir) and resume(out_dir)"
        )
    return backend


def recorded_backend(out_dir: str | Path) -> str | None:
    """The backend recorded in a run's ``config.json`` (None when there is no config yet)."""
    path = Path(out_dir) / "config.json"
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        return None
    except (OSError, json.JSONDecodeError):
        return "unreadable config.json"
    return str(data.get("backend", _FORMAT_1_BACKEND))


def backend_mismatch(job: RunJob, backend_name: str) -> str | None:
    """Why ``job.out_dir`` must not be skipped or resumed by ``backend_name``, or None."""
    recorded = recorded_backend(job.out_dir)
    if recorded is None or recorded == backend_name:
        return None
    return (
        f"{job.out_dir} holds a run written by the {recorded!r} backend, not {backend_name!r}; "
        "its results must not be mixed into this campaign. Move it away (or use a new campaign "
        "directory) and rerun"
    )


def read_cases(run_dir: str | Path) -> list[tuple[str, str]]:
    """``(case_name, case)`` of every stage of a finished run, in stage order."""
    from currigen.curriculum import RunDirectory

    summary = RunDirectory(Path(run_dir)).read_summary()
    if summary is None:
        raise FileNotFoundError(f"{run_dir} holds no summary.json to take the cases from")
    return [(stage.case_name, stage.case) for stage in summary.stages]


def write_curriculum_file(cases: list[tuple[str, str]], path: Path, *, source: str) -> Path:
    """Write cases as an arena file (``currigen.domains.navigation.arena``): ``name grid`` per
    line."""
    lines = [f"# curriculum of {source}", *(f"{name} {case}" for name, case in cases)]
    atomic_write_text(path, "\n".join(lines) + "\n")
    return path


def curriculum_path(batch_dir: str | Path) -> Path:
    """Where a batch run's curriculum file goes: beside the run directory, not inside it,
    because ``run_curriculum`` refuses a non-empty directory that holds no run."""
    batch_dir = Path(batch_dir)
    return batch_dir.with_name(batch_dir.name + ".curriculum.txt")


def batch_config(job: RunJob) -> dict[str, Any]:
    """The full ``RunConfig`` fields of a batch job, writing its curriculum file first."""
    assert job.source_dir is not None and job.batch_budget is not None
    cases = read_cases(job.source_dir)
    curriculum = write_curriculum_file(cases, curriculum_path(job.out_dir), source=job.source_dir)
    return {
        **job.config,
        "teacher": f"file:{curriculum}",
        "stages": len(cases),
        "administration": "batch",
        "batch_evaluations": job.batch_budget,
    }


def _use_one_numba_thread() -> None:
    # Before numba loads, the environment variable sizes its pool. Once numba is loaded the
    # variable must not change (numba refuses a different value after its threads start), so
    # limit this thread at run time instead.
    if "numba" in sys.modules:
        import numba

        numba.set_num_threads(1)
    else:
        os.environ["NUMBA_NUM_THREADS"] = "1"


def execute_job(
    job: RunJob, backend: str = DEFAULT_BACKEND, single_thread: bool = False
) -> JobResult:
    """Produce ``job.out_dir``: skip it if complete, resume it if begun, else start it.

    Args:
        job: The job.
        backend: Module path of the backend (see ``DEFAULT_BACKEND``).
        single_thread: Run numba on one thread, so parallel workers do not each start one
            thread per core.

    Returns:
        The outcome; exceptions are caught and returned as ``failed`` with the traceback.
    """
    if single_thread:
        _use_one_numba_thread()
    t0 = time.perf_counter()
    status = run_status(job.out_dir)
    try:
        module = load_backend(backend)
        mismatch = backend_mismatch(job, module.NAME)
        if mismatch is not None:
            return JobResult(job.key, "failed", mismatch, time.perf_counter() - t0)
        if status == "absent":
            Path(job.out_dir).parent.mkdir(parents=True, exist_ok=True)
            config = batch_config(job) if job.variant == "batch" else dict(job.config)
            module.start(config, Path(job.out_dir))
        elif status == "complete":
            return JobResult(job.key, "skipped")
        else:
            module.resume(Path(job.out_dir))
    except Exception as error:  # recorded, never fatal to the campaign
        detail = "".join(traceback.format_exception(error))
        return JobResult(
            job.key,
            "failed",
            f"{type(error).__name__}: {error}\n{detail}",
            time.perf_counter() - t0,
        )
    final = run_status(job.out_dir)
    if final != "complete":
        return JobResult(
            job.key, "failed", f"run ended with status {final!r}", time.perf_counter() - t0
        )
    return JobResult(job.key, "complete", None, time.perf_counter() - t0)
