"""What the navigation commands' CLI tests share: invoking the CLI, and the one-line error rule."""

from __future__ import annotations

from click.testing import CliRunner

from currigen.cli.main import cli


def run(*args):
    """``currigen ARGS...`` in-process; arguments may be paths or numbers."""
    return CliRunner().invoke(cli, [str(a) for a in args])


def assert_one_line_error(result, *fragments: str) -> None:
    """Bad input: exit 2, no traceback, one ``Error:`` line holding every fragment."""
    assert result.exit_code == 2, result.output
    assert "Traceback" not in result.output
    lines = [line for line in result.stderr.splitlines() if line.strip()]
    assert len(lines) == 1 and lines[0].startswith("Error: "), result.stderr
    for fragment in fragments:
        assert fragment in lines[0]
