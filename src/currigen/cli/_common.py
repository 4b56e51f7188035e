"""Helpers every command shares.

* :class:`CliError`: bad input becomes one ``Error: ...`` line on stderr and exit code 2, never
  a traceback.
* :func:`console`: a rich console bound to the *current* stdout or stderr (click's test
  runner swaps the streams, so a console made at import time would write to the wrong place).
"""

from __future__ import annotations

import sys

import click
from rich.console import Console

BAD_INPUT = 2


class CliError(click.ClickException):
    """Bad input: printed as ``Error: <message>`` (one line), exit code 2."""

    exit_code = BAD_INPUT

    def __init__(self, message: str) -> None:
        super().__init__(" ".join(message.split()))  # one line, whatever the source said


def console(*, stderr: bool = False) -> Console:
    """A rich console writing to the current ``sys.stdout`` (or ``sys.stderr``)."""
    return Console(file=sys.stderr if stderr else sys.stdout, highlight=False, soft_wrap=True)


#: ``--profile`` of run, train and evaluate (the same text everywhere).
PROFILE_HELP = (
    "Semantics profile: paper (default: the paper's text), jgea (the authors' Java code, "
    "jsdynsym and JGEA, with the operators of 2026-01-11) or jgea-jan29 (their operators of "
    "2026-01-29); see docs/fidelity.md. Results of two profiles are never pooled."
)
