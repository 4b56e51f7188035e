"""Built-in arena sets shipped as package data, and resolving an arena spec to arenas.

The sets live in ``currigen/domains/navigation/arena/data/<name>.txt`` (the arena file format);
``docs/arenas.md`` explains how each was designed or where it comes from. The sets of
:data:`TEST_SETS` are reserved for measuring generalization: no teacher may serve them
(:func:`held_out_reason`).
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path

from currigen._input_errors import CaseSetError
from currigen.domains.navigation.arena._files import load_arenas, parse_arena_text
from currigen.domains.navigation.arena._parse import AnyArena
from currigen.domains.navigation.arena._runs import is_run_spec, load_run_arenas

BUILTIN_PREFIX = "builtin:"

_DESCRIPTIONS: dict[str, str] = {
    "expert": "8 arenas from easy to hard, the expert curriculum",
    "classic": "deceptive arenas from the literature: barrier, U-trap, maze, snake, ...",
    "test": "held-out arenas for measuring generalization only",
    "test-wide": "52 held-out arenas of segments in 13 families that no generator draws; "
    "measuring only",
    "jgea-train": "the authors' trainProgressive curriculum (8 arenas, mazeS2N twice)",
    "jgea-test": "the authors' testProgressive test arenas (6); measuring only",
    "jgea-test-alt": "the authors' testArenas test arenas (6); measuring only",
}

TEST_SETS = frozenset({"test", "test-wide", "jgea-test", "jgea-test-alt"})
"""Built-in sets for measuring generalization only: never served by a teacher, never tuned on."""


class UnknownArenaSetError(KeyError, CaseSetError):
    """An unknown built-in arena set name (both a ``KeyError`` and a ``ValueError``)."""

    def __str__(self) -> str:
        # KeyError quotes its argument; show the message as written.
        return str(self.args[0])


def builtin_names() -> list[str]:
    """Names of the built-in arena sets, in a fixed order."""
    return list(_DESCRIPTIONS)


def builtin_description(name: str) -> str:
    """One-line description of a built-in set."""
    _check(name)
    return _DESCRIPTIONS[name]


def builtin_path(name: str) -> Path:
    """Path of a built-in set's arena file.

    Args:
        name: One of :func:`builtin_names`.

    Raises:
        UnknownArenaSetError: For an unknown name; the message lists the valid ones.
    """
    _check(name)
    resource = resources.files("currigen.domains.navigation.arena") / "data" / f"{name}.txt"
    # The package is installed as plain files (not zipped), so the resource has a real path.
    return Path(str(resource))


def load_builtin(name: str) -> list[AnyArena]:
    """Load a built-in arena set by name (one of :func:`builtin_names`).

    Raises:
        UnknownArenaSetError: For an unknown name; the message lists the valid ones.
    """
    _check(name)
    resource = resources.files("currigen.domains.navigation.arena") / "data" / f"{name}.txt"
    return parse_arena_text(
        resource.read_text(encoding="utf-8"), source=f"builtin:{name}", stem=name
    )


def resolve_arenas(spec: str) -> list[AnyArena]:
    """Arenas from a spec: ``builtin:NAME``, ``run:DIR`` or the path of an arena file.

    Args:
        spec: ``"builtin:expert"``, ``"run:runs/demo"`` (the curriculum of a complete run, in
            order, named ``s0``, ``s1``, ...; a run folder without the prefix is read the
            same way) or a file path.

    Returns:
        The arenas of the set or file.

    Raises:
        UnknownArenaSetError: For an unknown built-in name.
        FileNotFoundError: If the file does not exist; the message gives the absolute path tried
            and suggests ``builtin:NAME`` when ``spec`` is a built-in set's name.
        ArenaFileError: If the file has bad lines.
        currigen.curriculum.RunCasesError: For ``run:DIR`` when DIR holds no complete run.
    """
    if spec.startswith(BUILTIN_PREFIX):
        return load_builtin(spec[len(BUILTIN_PREFIX) :])
    if is_run_spec(spec):
        return load_run_arenas(spec)
    path = Path(spec)
    if not path.is_file():
        if (path / "config.json").is_file():  # a run directory: nothing else is meant
            return load_run_arenas(spec)
        what = "is a folder, not an arena file" if path.is_dir() else "does not exist"
        hint = (
            f"; did you mean {BUILTIN_PREFIX}{spec}?"
            if spec in _DESCRIPTIONS
            else f"; for a built-in set write {BUILTIN_PREFIX}NAME with NAME one of "
            f"{', '.join(builtin_names())}"
        )
        raise FileNotFoundError(f"arena file {spec!r} {what} (tried {path.resolve()}){hint}")
    return load_arenas(path)


def held_out_reason(spec: str) -> str | None:
    """Why a teacher must not serve the arenas of ``spec``, or None when it may.

    ``spec`` is refused when it names a set of :data:`TEST_SETS` (``builtin:test`` ...) or is
    the path of one of their files.
    """
    if spec.startswith(BUILTIN_PREFIX):
        name = spec[len(BUILTIN_PREFIX) :]
    else:
        try:
            path = Path(spec).resolve()
        except (OSError, RuntimeError, ValueError):
            return None
        name = next((n for n in sorted(TEST_SETS) if path == builtin_path(n).resolve()), "")
    if name not in TEST_SETS:
        return None
    return (
        f"{BUILTIN_PREFIX}{name} is a test set: it measures generalization and must never be "
        "a curriculum; train on builtin:expert, builtin:jgea-train or your own arena file"
    )


def _check(name: str) -> None:
    if name not in _DESCRIPTIONS:
        raise UnknownArenaSetError(
            f"unknown built-in arena set {name!r}; choose one of {', '.join(builtin_names())}"
        )
