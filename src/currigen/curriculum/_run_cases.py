"""The curriculum of a finished run, read back from its directory (``run:DIR`` specs).

A run directory records every case it trained on, with the stage that added it and where it
came from. Reading them back lets a curriculum be reused as a file: retrained with another
budget (``--teacher file:run:DIR``), trained on in one stage (``train --arenas run:DIR``),
used as test cases, or exported (``currigen arena export``). The case texts stay in the
domain's format; the domain parses them.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from currigen.curriculum._rundir import RunDirectory, RunDirectoryError

RUN_PREFIX = "run:"


class RunCasesError(ValueError):
    """A ``run:DIR`` that cannot give a curriculum; the message names the fix."""


@dataclass(frozen=True)
class RunCase:
    """One case of a run's curriculum.

    Attributes:
        name: Its name in the run (``s0``, ``s1``, ...).
        text: The case in the domain's text format.
        stage: The stage that added it (1-based; every case of a batch run has stage 1).
        source: ``teacher`` (used as proposed), ``repaired`` or ``fallback``.
    """

    name: str
    text: str
    stage: int
    source: str


@dataclass(frozen=True)
class RunCases:
    """A finished run's curriculum and what produced it.

    Attributes:
        root: The run directory, absolute.
        teacher: The run's teacher spec.
        domain: The run's domain name.
        seed: The run seed.
        administration: ``progressive`` or ``batch``.
        evaluations: Evaluations per stage (of the batch stage in batch administration).
        cases: The curriculum, in order.
    """

    root: Path
    teacher: str
    domain: str
    seed: int
    administration: str
    evaluations: int
    cases: tuple[RunCase, ...]


def run_dir_of(spec: str) -> str:
    """The folder of a ``run:DIR`` spec (the spec itself when it has no prefix)."""
    return spec[len(RUN_PREFIX) :] if spec.startswith(RUN_PREFIX) else spec


def read_run_cases(run_dir: str | Path) -> RunCases:
    """The curriculum of the complete run in ``run_dir``.

    Raises:
        RunCasesError: ``run_dir`` is missing, not a run directory, or not complete; the
            message says what to pass or run instead.
    """
    root = Path(run_dir).expanduser()
    if not root.is_dir():
        what = "is a file" if root.exists() else "does not exist"
        raise RunCasesError(
            f"run:{run_dir}: {root.resolve()} {what}; give the folder of a run (the --out of "
            "`currigen run`)"
        )
    rd = RunDirectory(root)
    try:
        config = rd.load_config()
        summary = rd.read_summary()
    except (RunDirectoryError, ValueError) as exc:
        raise RunCasesError(f"run:{run_dir}: {exc}") from None
    done = 0 if summary is None else len(summary.stages)
    if summary is None or summary.status != "complete":
        status = "has not started" if summary is None else f"is {summary.status}"
        raise RunCasesError(
            f"run:{run_dir}: the run {status} ({done} of {config.stage_count} stages done), so "
            f"its curriculum is not final; finish it with `currigen resume {run_dir}`"
        )
    if config.administration == "batch":
        final = summary.stages[-1].curriculum or []
        cases = tuple(RunCase(c.case_name, c.case, 1, c.source) for c in final)
    else:
        cases = tuple(RunCase(s.case_name, s.case, s.stage, s.source) for s in summary.stages)
    return RunCases(
        root=root.resolve(),
        teacher=config.teacher,
        domain=config.domain,
        seed=config.seed,
        administration=config.administration,
        evaluations=config.stage_budget(),
        cases=cases,
    )
