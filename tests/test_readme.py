"""The README's commands and code stay in sync with the CLI (docs that cannot drift)."""

from __future__ import annotations

import re
import shlex
import warnings
from pathlib import Path

import click
import pytest

from currigen.cli.main import cli

README = Path(__file__).resolve().parents[1] / "README.md"


def _code_blocks(lang: str) -> list[str]:
    return re.findall(rf"```{lang}\n(.*?)```", README.read_text(), flags=re.S)


def _currigen_commands() -> list[list[str]]:
    commands = []
    for block in _code_blocks("bash"):
        for line in block.splitlines():
            line = line.split("#", 1)[0].strip()
            for part in line.split("&&"):
                words = shlex.split(part)
                if words and words[0] == "currigen":
                    commands.append(words[1:])
    return commands


def test_the_readme_shows_currigen_commands():
    assert len(_currigen_commands()) >= 6


@pytest.mark.parametrize("argv", _currigen_commands(), ids=" ".join)
def test_every_readme_command_parses_with_the_real_cli(argv):
    _parse(argv)


def test_the_parser_check_rejects_an_unknown_flag():
    with pytest.raises(click.UsageError):
        _parse(["run", "--out", "x", "--no-such-flag"])


def _parse(argv: list[str]) -> None:
    warnings.simplefilter("ignore", DeprecationWarning)  # click 8.2+ deprecates protected_args
    ctx = cli.make_context("currigen", list(argv), resilient_parsing=True)
    group: click.Group = cli
    name, cmd, rest = group.resolve_command(ctx, ctx.protected_args + ctx.args)
    while isinstance(cmd, click.Group):
        sub = cmd.make_context(name, rest, parent=ctx, resilient_parsing=True)
        name, cmd, rest = cmd.resolve_command(sub, sub.protected_args + sub.args)
        ctx = sub
    # Unknown options raise NoSuchOption even in resilient mode.
    cmd.make_context(name, rest, parent=ctx)


def test_the_readme_python_example_runs():
    (block,) = _code_blocks("python")
    namespace: dict = {}
    exec(compile(block, "README.md", "exec"), namespace)  # the README's own example
    obs, _ = namespace["env"].reset(seed=0)
    assert obs.shape == (21,)
