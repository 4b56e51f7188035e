"""Click options collected into typed dataclasses, so a command takes a few groups, not 30 flags.

A group is a frozen dataclass whose fields are declared with :func:`flag` (the click
declarations and attributes of one option). :func:`option_groups` adds every field of every
group as a click option, in the order declared, and calls the command with one instance per
group::

    @dataclass(frozen=True)
    class Output:
        out_dir: Path | None = flag("--out", "-o", type=click.Path(path_type=Path))
        quiet: bool = flag("--quiet", "-q", is_flag=True)

    @click.command()
    @option_groups(output=Output)
    def run(output: Output) -> None: ...

A new option is one field in one group; the command's signature does not change.
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from dataclasses import field, fields
from typing import Any, TypeVar

import click

F = TypeVar("F", bound=Callable[..., Any])

_CLICK = "currigen.click"


def flag(*decls: str, **attrs: Any) -> Any:
    """A dataclass field that is the click option ``click.option(*decls, NAME, **attrs)``.

    ``NAME`` is the field's name, so the declarations hold only the ``--flag`` spellings.
    """
    return field(metadata={_CLICK: (decls, attrs)})


def option_groups(**groups: type) -> Callable[[F], F]:
    """Add the options of each group and pass the command one instance per group.

    Args:
        groups: Parameter name of the command -> group dataclass. Field names must be unique
            over all groups (each is one click parameter).
    """
    owner: dict[str, str] = {}
    for param, cls in groups.items():
        for f in fields(cls):
            if f.name in owner:
                raise TypeError(f"option {f.name!r} is in groups {owner[f.name]!r} and {param!r}")
            owner[f.name] = param

    def decorate(func: F) -> F:
        @functools.wraps(func)
        def command(**kwargs: Any) -> Any:
            built = {
                param: cls(**{f.name: kwargs.pop(f.name) for f in fields(cls)})
                for param, cls in groups.items()
            }
            return func(**built, **kwargs)

        # click lists a command's parameters in the reverse order of their decorators.
        for cls in reversed(list(groups.values())):
            for f in reversed(fields(cls)):
                decls, attrs = f.metadata[_CLICK]
                command = click.option(*decls, f.name, **attrs)(command)
        return command  # type: ignore[return-value]

    return decorate
