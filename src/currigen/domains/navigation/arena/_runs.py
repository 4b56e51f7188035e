"""Arenas of a finished curriculum run: ``run:DIR`` specs and ``currigen arena export``.

The export is an ordinary arena file: one ``name text`` line per arena, in curriculum order,
each followed by a comment with the stage that added it and where it came from, under a
header naming the run. The arena-file reader ignores comments, so the file loads anywhere an
arena file does and gives the same arenas as ``run:DIR``.
"""

from __future__ import annotations

from currigen.domains.navigation.arena._parse import AnyArena, parse_arena

_SOURCES = {
    "teacher": "",
    "repaired": ", minimally repaired",
    "fallback": ", a fallback case (the teacher's proposals were unusable)",
}


def _run_cases(spec: str):
    from currigen.curriculum import RunCasesError, read_run_cases, run_dir_of

    cases = read_run_cases(run_dir_of(spec))
    if cases.domain != "navigation":
        raise RunCasesError(
            f"{spec}: the run's cases belong to the {cases.domain!r} domain, not arenas; give "
            "the folder of a navigation run"
        )
    return cases


def load_run_arenas(spec: str) -> list[AnyArena]:
    """The arenas a complete run trained on, in curriculum order, named ``s0``, ``s1``, ...

    Args:
        spec: ``run:DIR`` (or just ``DIR``).

    Raises:
        currigen.curriculum.RunCasesError: Not a run directory, or the run is not complete.
        ArenaError: A recorded case is not a valid arena (a damaged run directory).
    """
    return [parse_arena(c.text, name=c.name) for c in _run_cases(spec).cases]


def run_arena_file(spec: str) -> tuple[str, int]:
    """The text of the arena file holding a run's curriculum, and its number of arenas.

    Args:
        spec: ``run:DIR`` (or just ``DIR``).

    Raises:
        currigen.curriculum.RunCasesError: Not a run directory, or the run is not complete.
        ArenaError: A recorded case is not a valid arena (a damaged run directory).
    """
    run = _run_cases(spec)
    schedule = (
        f"{len(run.cases)} stages x {run.evaluations:,} evaluations"
        if run.administration == "progressive"
        else f"one batch stage of {run.evaluations:,} evaluations"
    )
    lines = [
        f"# The curriculum of the run {run.root}",
        f"# teacher {run.teacher}, seed {run.seed}, {schedule}.",
        "# One arena per line, in the order the run added them; the comment after each names",
        "# the stage that added it and the teacher that proposed it.",
    ]
    for position, case in enumerate(run.cases, start=1):
        parse_arena(case.text, name=case.name)  # a damaged record fails here, not when read back
        where = (
            f"stage {case.stage}"
            if run.administration == "progressive"
            else f"case {position} of the batch stage"
        )
        how = _SOURCES.get(case.source, f", {case.source}")
        lines.append(f"{case.name} {case.text}  # {where}, source: {run.teacher}{how}")
    return "\n".join(lines) + "\n", len(run.cases)


def is_run_spec(spec: str) -> bool:
    """Whether ``spec`` names a run directory (``run:DIR``)."""
    from currigen.curriculum import RUN_PREFIX

    return spec.startswith(RUN_PREFIX)
