"""Option groups: click options declared as dataclass fields reach the command as instances."""

from __future__ import annotations

from dataclasses import dataclass

import click
import pytest
from click.testing import CliRunner

from currigen.cli._groups import flag, option_groups


@dataclass(frozen=True)
class _Size:
    width: int = flag("--width", default=3, type=int)
    height: int = flag("--height", default=4, type=int)


@dataclass(frozen=True)
class _Look:
    colour: str = flag("--colour", default="red")


def test_a_command_gets_one_instance_per_group_with_the_parsed_values():
    seen = []

    @click.command()
    @option_groups(size=_Size, look=_Look)
    @click.option("--loud", is_flag=True)
    def draw(size: _Size, look: _Look, loud: bool) -> None:
        seen.append((size, look, loud))

    result = CliRunner().invoke(draw, ["--height", "9", "--colour", "blue", "--loud"])
    assert result.exit_code == 0, result.output
    assert seen == [(_Size(width=3, height=9), _Look(colour="blue"), True)]


def test_help_lists_the_options_in_the_order_the_groups_declare_them():
    @click.command()
    @option_groups(size=_Size, look=_Look)
    def draw(size: _Size, look: _Look) -> None:
        pass

    text = CliRunner().invoke(draw, ["--help"]).output
    assert text.index("--width") < text.index("--height") < text.index("--colour")


def test_an_option_in_two_groups_is_refused():
    @dataclass(frozen=True)
    class _Other:
        width: int = flag("--other-width", default=1, type=int)

    with pytest.raises(TypeError, match="'width' is in groups"):
        option_groups(size=_Size, other=_Other)
