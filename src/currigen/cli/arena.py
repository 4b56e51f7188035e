"""``currigen arena``: check, draw, list and repair arenas.

FILE arguments take an arena file path or ``builtin:NAME`` (``builtin:expert``, ``builtin:classic``,
``builtin:test``). Bad input is reported as messages with line numbers, never as a traceback.
"""

from __future__ import annotations

import click

from currigen.arena import (
    Arena,
    ArenaFileError,
    builtin_description,
    builtin_names,
    load_builtin,
    minimal_repair,
    render_arenas,
    resolve_arenas,
)

_SPEC_HELP = "an arena file or builtin:NAME"


def _load(spec: str) -> list[Arena]:
    """Resolve a spec, turning every expected failure into a one-line click error."""
    try:
        return resolve_arenas(spec)
    except ArenaFileError:
        raise
    except (OSError, ValueError) as exc:  # missing file, unknown set, unreadable bytes
        raise click.ClickException(str(exc)) from None


def _describe(arena: Arena) -> str:
    (sr, sc), (tr, tc) = arena.start_cell, arena.target_cell
    n = len(arena.walls)
    return f"s (row {sr}, col {sc}) -> t (row {tr}, col {tc}), {n} wall segment{'s' * (n != 1)}"


@click.group()
def arena() -> None:
    """Check, draw and list arena files (one 'name grid' per line)."""


@arena.command()
@click.argument("files", nargs=-1, required=True, metavar="FILE...")
def check(files: tuple[str, ...]) -> None:
    """Validate arena files; FILE is a path or builtin:NAME.

    Prints one OK line per valid arena. Exits with status 1 if any line of any file is bad,
    after printing every problem with its line number.
    """
    failed = False
    for spec in files:
        try:
            arenas = _load(spec)
        except click.ClickException as exc:
            failed = True
            click.echo(f"{spec}: {exc.message}")
            continue
        except ArenaFileError as exc:
            failed = True
            for err in exc.errors:
                click.echo(f"{exc.source}:{err.line}: {err.message}")
                for problem in err.problems:
                    click.echo(f"{exc.source}:{err.line}:   - {problem.message}")
            continue
        if not arenas:
            click.echo(f"{spec}: no arenas (only comments or blank lines)")
        for a in arenas:
            click.echo(f"OK {spec}: {a.name}: {_describe(a)}")
    if failed:
        raise SystemExit(1)


@arena.command()
@click.argument("file", metavar="FILE")
@click.option("--out", "out", required=True, type=click.Path(dir_okay=False), help="PNG to write.")
@click.option("--ncols", type=click.IntRange(min=1), default=None, help="Panels per row.")
@click.option("--dpi", type=click.IntRange(min=10), default=100, show_default=True)
def show(file: str, out: str, ncols: int | None, dpi: int) -> None:
    """Draw every arena of FILE (a path or builtin:NAME) into one PNG."""
    try:
        arenas = _load(file)
    except ArenaFileError as exc:
        raise click.ClickException(
            f"{exc}\nrun 'currigen arena check {file}' for details"
        ) from None
    if not arenas:
        raise click.ClickException(f"{file} holds no arenas")
    try:
        render_arenas(arenas, out, ncols=ncols, dpi=dpi)
    except OSError as exc:
        raise click.ClickException(f"cannot write {out}: {exc}") from None
    click.echo(f"wrote {len(arenas)} arena{'s' * (len(arenas) != 1)} to {out}")


@arena.command(name="list")
def list_() -> None:
    """List the built-in arena sets and their arenas."""
    for name in builtin_names():
        arenas = load_builtin(name)
        click.echo(f"builtin:{name} ({len(arenas)} arenas): {builtin_description(name)}")
        for a in arenas:
            click.echo(f"  {a.name:<18} {_describe(a)}")


@arena.command()
@click.argument("grid")
@click.option("--name", default="", help="Name of the repaired arena.")
def repair(grid: str, name: str) -> None:
    """Repair a malformed GRID string minimally and print the changes and the result."""
    repaired, changes = minimal_repair(grid, name=name)
    for change in changes or ["nothing to repair: the grid is valid"]:
        click.echo(f"- {change}")
    click.echo(f"{repaired.name} {repaired.grid}".strip())
