"""Helpers shared by navigation's commands (``train``, ``evaluate``, ``policy``, ``arena``).

* :func:`friendly_errors`: an arena or tree error raised inside a command becomes a
  :class:`~currigen.cli._common.CliError` (one ``Error: ...`` line, exit code 2).
* :func:`load_bag`, :func:`load_policy_file`, :func:`load_archive`: read user files and turn
  every expected failure into a :class:`CliError` that names the problem and the fix.
* :func:`stage_progress`: a rich progress bar fed by a stage's ``on_iteration``.
* :func:`atomic_write_bytes`: temp file + ``os.replace``, for PNGs (from ``currigen._atomic``).
"""

from __future__ import annotations

import functools
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import TYPE_CHECKING, Any, TypeVar

from currigen._atomic import atomic_write_bytes  # noqa: F401  (re-exported for the commands)

# Re-exported for the commands.
from currigen.cli._common import PROFILE_HELP, CliError, console  # noqa: F401

if TYPE_CHECKING:
    from currigen.domains.navigation.arena import Arena
    from currigen.gp import PolicyFile
    from currigen.qd import ArchiveSnapshot, IterationInfo

F = TypeVar("F", bound=Callable[..., Any])


def friendly_errors(func: F) -> F:
    """Turns currigen's input-error types raised inside a command into a :class:`CliError`.

    The loaders below already give specific messages; this is the backstop for an arena or
    tree error raised deeper down, so that the user never sees a traceback for bad input.
    """
    from currigen.domains.navigation.arena import ArenaError, ArenaFileError, UnknownArenaSetError
    from currigen.gp import TreeFormatError

    @functools.wraps(func)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        try:
            return func(*args, **kwargs)
        except ArenaFileError as exc:
            raise CliError(_arena_file_message(exc, exc.source)) from None
        except (ArenaError, UnknownArenaSetError, TreeFormatError) as exc:
            raise CliError(str(exc)) from None

    return wrapper  # type: ignore[return-value]


def check_evaluations(evals: int) -> None:
    """Rejects a budget below one evaluation, or one that would optimize for weeks (the bound
    of ``currigen run --evals``)."""
    from currigen.curriculum._config import MAX_EVALUATIONS

    if evals < 1:
        raise CliError(
            f"--evals must be at least 1, got {evals}; give the stage's budget of fitness "
            "evaluations, e.g. --evals 10000"
        )
    if evals > MAX_EVALUATIONS:
        raise CliError(
            f"--evals must be at most {MAX_EVALUATIONS:,}, got {evals:,}; the paper's stages "
            "have 10,000"
        )


def _arena_file_message(exc: Any, spec: str) -> str:
    first = exc.errors[0]
    detail = f"line {first.line}: {first.message}"
    if first.problems:
        detail += f" ({first.problems[0].message})"
    n = len(exc.errors)
    count = f"{n} bad lines, the first is " if n > 1 else ""
    return (
        f"bad arena file {exc.source} ({count}{detail}); fix the file "
        f"(run `currigen arena check {spec}` to list every problem)"
    )


def load_bag(spec: str) -> list[Arena]:
    """The arenas of ``--arenas`` (a file, ``builtin:NAME`` or ``run:DIR``), at least one.

    Raises:
        CliError: Missing file, unknown built-in set, bad lines, or no arenas.
    """
    from currigen.curriculum import RunCasesError
    from currigen.domains.navigation.arena import (
        ArenaFileError,
        UnknownArenaSetError,
        resolve_arenas,
    )

    try:
        arenas = resolve_arenas(spec)
    except ArenaFileError as exc:
        raise CliError(_arena_file_message(exc, spec)) from None
    except (FileNotFoundError, UnknownArenaSetError, RunCasesError) as exc:
        raise CliError(str(exc)) from None
    except (OSError, UnicodeDecodeError) as exc:
        raise CliError(f"cannot read arena file {spec!r} ({exc}); pass a UTF-8 text file") from None
    if not arenas:
        raise CliError(
            f"{spec} holds no arenas (only comments or blank lines); add 'name grid' lines"
        )
    return arenas


def navigation_options(profile: str | None, **options: Any):
    """The navigation plug-in's options for ``--profile`` (None: the default profile).

    Raises:
        CliError: an unknown profile, listing the known ones.
    """
    from currigen.domains.navigation import NavigationOptions

    given = {**options, **({} if profile is None else {"profile": profile})}
    try:
        return NavigationOptions.from_mapping(given)
    except ValueError as exc:
        raise CliError(f"--profile: {exc}") from None


def load_policy_file(path: str) -> PolicyFile:
    """A policy file, or a :class:`CliError` naming the file and what to pass instead.

    A folder stands for the ``best.json`` inside it: the ``--out`` folder of ``currigen run``
    or ``currigen train``, whose best policy is the one people mean.
    """
    from currigen.gp import N_INPUTS, TreeFormatError, load_policy

    if Path(path).is_dir():
        inside = Path(path) / "best.json"
        if not inside.is_file():
            raise CliError(
                f"{path} is a folder without a best.json; pass a policy file, or the --out "
                "folder of a `currigen run` or `currigen train`"
            )
        path = str(inside)
    try:
        return load_policy(path, n_inputs=N_INPUTS)  # the 21 inputs navigation's kernel feeds
    except TreeFormatError as exc:
        raise CliError(str(exc)) from None
    except OSError as exc:
        raise CliError(f"cannot read policy file {path} ({exc})") from None


def load_archive(folder: str) -> ArchiveSnapshot:
    """The ``archive.json`` of a previous ``currigen train`` output folder."""
    from currigen.gp import TreeGenotype
    from currigen.qd import ArchiveSnapshot

    path = Path(folder) / "archive.json"
    if not path.is_file():
        raise CliError(
            f"--init-from {folder}: no archive.json there; pass the --out folder of an earlier "
            "`currigen train`"
        )
    try:
        snapshot = ArchiveSnapshot.load(path, TreeGenotype())
    except (ValueError, KeyError, TypeError) as exc:
        raise CliError(f"--init-from {folder}: cannot use {path} ({exc})") from None
    if not snapshot.elites:
        raise CliError(f"--init-from {folder}: {path} holds no elites; train that folder again")
    return snapshot


@contextmanager
def stage_progress(
    budget: int, *, description: str = "MAP-Elites", console_=None, now=None
) -> Iterator[Callable[[IterationInfo], None]]:
    """A progress bar over one stage's evaluations; yields the ``on_iteration`` callback.

    The bar goes to stderr, so stdout keeps only the command's results. Without a terminal
    there is no bar (its characters would fill a log): a plain line at least every 30 s, even
    while the first evaluations compile the simulator, and one when the stage ends.
    """
    err = console_ or console(stderr=True)
    if not err.is_terminal:
        with _plain_stage_progress(budget, description, err, now) as on_iteration:
            yield on_iteration
        return
    from rich.progress import (
        BarColumn,
        MofNCompleteColumn,
        Progress,
        TextColumn,
        TimeElapsedColumn,
        TimeRemainingColumn,
    )

    progress = Progress(
        TextColumn("[bold]{task.description}"),
        BarColumn(),
        MofNCompleteColumn(),
        TextColumn("evals"),
        TextColumn("best f {task.fields[best]}"),
        TextColumn("archive {task.fields[archive]}"),
        TimeElapsedColumn(),
        TimeRemainingColumn(),
        console=err,
    )
    task = progress.add_task(description, total=budget, best="-", archive=0)

    def on_iteration(info: IterationInfo) -> None:
        progress.update(
            task,
            completed=info.evaluations,
            best=f"{info.best_fitness:.4f}",
            archive=info.archive_size,
        )

    with progress:
        yield on_iteration


@contextmanager
def _plain_stage_progress(budget: int, description: str, err, now=None):
    """:func:`stage_progress` for a pipe: plain lines, never a bar."""
    from currigen._clock import clock
    from currigen.cli._heartbeat import Heartbeat, Ticker

    state = {"evals": 0, "best": None}

    def line(elapsed: float) -> None:
        best = "" if state["best"] is None else f" · best f {state['best']:.4f}"
        err.print(
            f"{description}: {state['evals']:,} of {budget:,} evaluations{best} · "
            f"{clock(elapsed)} elapsed",
            markup=False,
            highlight=False,
        )

    ticker = Ticker(line, now=now)

    def on_iteration(info: IterationInfo) -> None:
        state["evals"], state["best"] = info.evaluations, info.best_fitness
        ticker.beat()

    beat = Heartbeat(ticker.beat).start() if now is None else None
    try:
        yield on_iteration
    finally:
        if beat is not None:
            beat.stop()
    line(ticker.now() - ticker.started_at)
