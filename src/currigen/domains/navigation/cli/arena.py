"""``currigen arena``: check, draw, list and repair arenas.

FILE arguments take an arena file path, ``builtin:NAME`` (``builtin:expert``, ``builtin:classic``,
``builtin:test``, ``builtin:jgea-train`` ...) or ``run:DIR`` (the curriculum of a finished run, in
order). A file may hold grids and arenas of segments. Bad input is reported as messages with line
numbers, never as a traceback, and ends with exit code 2 (the error rule of
:mod:`currigen.cli._errors`); long listings are capped.
"""

from __future__ import annotations

from pathlib import Path

import click

from currigen.cli._errors import USAGE, CommandError
from currigen.curriculum._config import MAX_SEED
from currigen.domains.navigation.arena import (
    ARENA_KINDS,
    AnyArena,
    Arena,
    ArenaFileError,
    builtin_description,
    builtin_names,
    describe_kind,
    generate_arena,
    load_builtin,
    minimal_repair,
    render_arenas,
    resolve_arenas,
    save_arenas,
)

_SPEC_HELP = "an arena file, builtin:NAME or run:DIR"

#: Lines ``check`` prints for the bad lines of one file, and ``repair`` for its changes, before
#: the rest is counted: one bad input never floods the terminal.
MAX_LISTED = 30
#: Characters of a name echoed back in a message.
MAX_ECHO = 60


def _load(spec: str) -> list[AnyArena]:
    """Resolve a spec, turning every expected failure into a usage error (exit 2)."""
    try:
        return resolve_arenas(spec)
    except ArenaFileError:
        raise
    except (OSError, ValueError) as exc:  # missing file, unknown set, unreadable bytes
        raise CommandError(str(exc), USAGE) from None


def _short(text: str, limit: int = MAX_ECHO) -> str:
    return text if len(text) <= limit else f"{text[:limit]}... ({len(text):,} characters)"


def _problem_lines(exc: ArenaFileError) -> list[str]:
    """Every problem of a bad arena file, one per line, capped at :data:`MAX_LISTED`."""
    lines: list[str] = []
    for shown, err in enumerate(exc.errors):
        block = [f"{exc.source}:{err.line}: {err.message}"]
        block += [f"{exc.source}:{err.line}:   - {p.message}" for p in err.problems]
        if len(lines) + len(block) > MAX_LISTED:
            rest = len(exc.errors) - shown
            lines.append(
                f"{exc.source}: ... and {rest} more bad line{'s' * (rest != 1)} (fix these and "
                "check again)"
            )
            break
        lines += block
    return lines


def _describe(arena: AnyArena) -> str:
    n = len(arena.walls)
    walls = f"{n} wall segment{'s' * (n != 1)}"
    if isinstance(arena, Arena):
        (sr, sc), (tr, tc) = arena.start_cell, arena.target_cell
        return f"s (row {sr}, col {sc}) -> t (row {tr}, col {tc}), {walls}"
    # An arena of segments: the pose simulated, in the text's frame (metres, y downward).
    geometry = arena.jgea_geometry()
    (sx, sy), (tx, ty) = geometry.start, geometry.target
    width, height = arena.extent
    drawn = ", pose drawn from ranges" if arena.has_ranges else ""
    return (
        f"{width:g} x {height:g} m, start ({sx:.4g}, {sy:.4g}) -> target ({tx:.4g}, {ty:.4g})"
        f"{drawn}, {walls}"
    )


@click.group()
def arena() -> None:
    """Check, draw, list, repair, generate and export arena files (one arena per line).

    Wherever arenas are read, FILE may also be builtin:NAME (see `currigen arena list`) or
    run:DIR, the curriculum of the finished run in DIR.
    """


@arena.command()
@click.argument("files", nargs=-1, required=True, metavar="FILE...")
def check(files: tuple[str, ...]) -> None:
    """Validate arena files; FILE is a path, builtin:NAME or run:DIR.

    Prints one OK line per valid arena. Exits with status 2 if a file is missing, empty or has
    a bad line (as every command that reads it would refuse it), after printing the problems
    with their line numbers (the first lines of each file; the rest are counted).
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
            for line in _problem_lines(exc):
                click.echo(line)
            continue
        if not arenas:
            failed = True
            click.echo(f"{spec}: no arenas (only comments or blank lines); add 'name grid' lines")
        for a in arenas:
            click.echo(f"OK {spec}: {_short(a.name)}: {_describe(a)}")
    if failed:
        raise SystemExit(USAGE)


@arena.command()
@click.argument("file", metavar="FILE")
@click.option("--out", "out", required=True, type=click.Path(dir_okay=False), help="PNG to write.")
@click.option("--ncols", type=click.IntRange(min=1), default=None, help="Panels per row.")
@click.option("--dpi", type=click.IntRange(min=10), default=100, show_default=True)
def show(file: str, out: str, ncols: int | None, dpi: int) -> None:
    """Draw every arena of FILE (a path, builtin:NAME or run:DIR) into one PNG."""
    try:
        arenas = _load(file)
    except ArenaFileError as exc:
        raise CommandError(f"{exc}\nrun 'currigen arena check {file}' for details", USAGE) from None
    if not arenas:
        raise CommandError(f"{file} holds no arenas; add 'name grid' lines", USAGE)
    try:
        render_arenas(arenas, out, ncols=ncols, dpi=dpi)
    except OSError as exc:
        raise CommandError(f"cannot write {out}: {exc}; choose a writable --out", USAGE) from None
    click.echo(f"wrote {len(arenas)} arena{'s' * (len(arenas) != 1)} to {out}")


@arena.command(name="list")
def list_() -> None:
    """List the built-in arena sets and their arenas."""
    for name in builtin_names():
        arenas = load_builtin(name)
        click.echo(f"builtin:{name} ({len(arenas)} arenas): {builtin_description(name)}")
        for a in arenas:
            click.echo(f"  {a.name:<18} {_describe(a)}")


def _name_option(ctx: click.Context, param: click.Parameter, value: str | None) -> str | None:
    from currigen.domains.navigation.arena._files import MAX_NAME_CHARS

    # A prefix gets "_<k>" appended (k up to 10,000), and the name must still be readable.
    limit = MAX_NAME_CHARS - (6 if param.name == "prefix" else 0)
    if value is not None and len(value) > limit:
        raise click.BadParameter(f"{_short(value)} is too long; give at most {limit} characters")
    return value


@arena.command()
@click.argument("grid")
@click.option("--name", default="", callback=_name_option, help="Name of the repaired arena.")
def repair(grid: str, name: str) -> None:
    """Repair a malformed GRID string minimally and print the changes and the result.

    At most 30 changes are listed; the rest are counted.
    """
    repaired, changes = minimal_repair(grid, name=name)
    changes = list(changes) or ["nothing to repair: the grid is valid"]
    for change in changes[:MAX_LISTED]:
        click.echo(f"- {_short(change, 200)}")
    if len(changes) > MAX_LISTED:
        click.echo(f"- ... and {len(changes) - MAX_LISTED} more changes")
    click.echo(f"{repaired.name} {repaired.grid}".strip())


_KIND_HELP = "\n".join(f"  {k}: {describe_kind(k)}" for k in (*ARENA_KINDS, "any"))


@arena.command(
    name="random",
    epilog="\b\nKinds (see docs/arenas.md for a picture of each):\n" + _KIND_HELP,
)
@click.option(
    "--kind",
    type=click.Choice([*ARENA_KINDS, "any"]),
    default="any",
    show_default=True,
    help="Motif to draw; 'any' draws a kind at random for each arena.",
)
@click.option(
    "--difficulty",
    type=click.FloatRange(0.0, 1.0),
    default=0.5,
    show_default=True,
    help="0 is the gentlest version of the motif, 1 the hardest.",
)
@click.option("--n", "count", type=click.IntRange(1, 10_000), default=8, show_default=True)
@click.option("--seed", type=click.IntRange(0, MAX_SEED), default=0, show_default=True)
@click.option(
    "--out",
    type=click.Path(dir_okay=False),
    default=None,
    help="Arena file to write (atomically); default: print to standard output.",
)
@click.option(
    "--prefix",
    default=None,
    callback=_name_option,
    help="Arena names are PREFIX_1, PREFIX_2, ... (default: the kind).",
)
def random_(
    kind: str, difficulty: float, count: int, seed: int, out: str | None, prefix: str | None
):
    """Generate N valid, solvable arenas of a structured KIND at a DIFFICULTY.

    Every arena is drawn from the seed alone, so the same command writes the same file. Draw the
    result with 'currigen arena show FILE --out PNG'.
    """
    import numpy as np

    rng = np.random.default_rng(seed)
    label = prefix or kind
    arenas = [
        generate_arena(rng, kind=kind, difficulty=difficulty, name=f"{label}_{i + 1}")
        for i in range(count)
    ]
    header = (
        f"currigen arena random --kind {kind} --difficulty {difficulty:g} --n {count} --seed {seed}"
    )
    if out is None:
        click.echo(f"# {header}")
        for a in arenas:
            click.echo(f"{a.name} {a.grid}")
        return
    try:
        save_arenas(arenas, out, header=header)
    except OSError as exc:
        raise CommandError(f"cannot write {out}: {exc}; choose a writable --out", USAGE) from None
    click.echo(
        f"wrote {count} {kind} arena{'s' * (count != 1)} (difficulty {difficulty:g}) to {out}"
    )


@arena.command()
@click.argument("run_dir", metavar="RUN_DIR")
@click.option(
    "--out",
    required=True,
    type=click.Path(dir_okay=False),
    help="Arena file to write (atomically).",
)
def export(run_dir: str, out: str) -> None:
    """Write the curriculum of the finished run in RUN_DIR as an arena file.

    One 'name grid' line per arena in the order the run added them, each with a comment naming
    the stage that added it and its source (as proposed by the teacher, repaired, or a
    fallback). The file works wherever arenas are read, e.g. to retrain the curriculum with
    another budget: currigen run --teacher file:FILE --evals 20000 --out NEW_DIR

    \b
    Example:
      currigen arena export runs/demo --out demo.txt && currigen arena check demo.txt
    """
    from currigen._atomic import atomic_write_text
    from currigen.curriculum import RunCasesError
    from currigen.domains.navigation.arena._runs import run_arena_file

    try:
        text, count = run_arena_file(run_dir)
    except RunCasesError as exc:
        raise CommandError(str(exc), USAGE) from None
    try:
        atomic_write_text(Path(out), text)
    except OSError as exc:
        raise CommandError(
            f"cannot write {out} ({exc.strerror or exc}); choose a writable --out path", USAGE
        ) from None
    click.echo(f"wrote the {count} arenas of {run_dir} to {out}")
