"""One error rule for every command: a typed error becomes a few lines and an exit code.

* Usage errors (exit 2): what the user handed us is wrong: a flag, a campaign or case file, a
  policy file, a run directory that cannot be used, a teacher spec that names nothing.
* Runtime failures (exit 1): the input was fine but the work could not finish: the provider
  did not answer, a case stayed invalid with ``--on-invalid stop``, the disk is full.
* Interrupted (exit 130): Ctrl-C (SIGINT) at any point; what was finished is kept.
* Done (exit 0).

The message keeps the error's own text (which names the file, line or field and the fix),
capped at :data:`MAX_LINES` lines. Nothing else reaches the user as a traceback: an error of no
known type is reported in one line as an internal error, with ``CURRIGEN_DEBUG=1`` to see it.
"""

from __future__ import annotations

import os
import sys
from collections.abc import Callable
from typing import Any

import click

USAGE = 2
RUNTIME = 1
MAX_LINES = 12
MAX_LINE_CHARS = 1000
INTERRUPTED = 130


class CommandError(click.ClickException):
    """A message for the user and the exit code it ends with."""

    def __init__(self, message: str, exit_code: int = RUNTIME) -> None:
        super().__init__(capped(message))
        self.exit_code = exit_code


def capped(message: str, limit: int = MAX_LINES) -> str:
    """``message`` with at most ``limit`` lines (the rest counted on the last one), each cut
    at :data:`MAX_LINE_CHARS` (a value echoed back from a huge input stays readable)."""
    lines = [_cut(line.rstrip()) for line in str(message).strip().splitlines()] or [""]
    if len(lines) <= limit:
        return "\n".join(lines)
    return "\n".join([*lines[: limit - 1], f"  ... and {len(lines) - limit + 1} more lines"])


def _cut(line: str) -> str:
    if len(line) <= MAX_LINE_CHARS:
        return line
    return f"{line[:MAX_LINE_CHARS]}... ({len(line) - MAX_LINE_CHARS:,} more characters)"


def _usage_types() -> tuple[type[BaseException], ...]:
    from pydantic import ValidationError

    from currigen._plugins import PluginError
    from currigen._safe_json import JSONInputError
    from currigen.curriculum import CaseInputError, RunDirectoryError
    from currigen.experiments import CampaignError
    from currigen.gp import TreeFormatError
    from currigen.teachers._presets import PromptError

    # CaseInputError: any domain's bad case text, case file or case set name (navigation's
    # arena errors derive from it).
    return (
        CaseInputError,
        CampaignError,
        TreeFormatError,
        RunDirectoryError,
        PromptError,
        PluginError,
        JSONInputError,
        ValidationError,
    )


def _runtime_types() -> tuple[type[BaseException], ...]:
    from currigen.curriculum import CurriculumStopped, TeacherError
    from currigen.llm import LLMError

    return (CurriculumStopped, TeacherError, LLMError)


def _validation_text(exc: Any) -> str:
    parts = []
    for err in exc.errors()[:MAX_LINES]:
        field = ".".join(str(p) for p in err["loc"]) or "settings"
        parts.append(f"{field}: {err['msg']}")
    return "invalid settings: " + "; ".join(parts)


def translate(exc: BaseException) -> CommandError | None:
    """The :class:`CommandError` for a typed currigen error, or None for any other."""
    if isinstance(exc, click.ClickException | click.exceptions.Exit | click.exceptions.Abort):
        # Already a message with its exit code, or click's own control flow (``--help``,
        # ``--version``, Ctrl-C). Checked first so that ``currigen run --help`` does not pay
        # for importing every module below (SciPy, numba, pyribs: about 2 s).
        return None
    from pydantic import ValidationError

    if isinstance(exc, _usage_types()):
        text = _validation_text(exc) if isinstance(exc, ValidationError) else str(exc)
        return CommandError(text, USAGE)
    if isinstance(exc, _runtime_types()):
        return CommandError(str(exc), RUNTIME)
    if isinstance(exc, FileNotFoundError | IsADirectoryError | NotADirectoryError):
        return CommandError(f"{exc.filename or exc}: {exc.strerror}", USAGE)
    if isinstance(exc, OSError):
        where = f" ({exc.filename})" if exc.filename else ""
        return CommandError(f"{exc.strerror or exc}{where}", RUNTIME)
    if isinstance(exc, UnicodeDecodeError):
        return CommandError(f"a file is not UTF-8 text ({exc.reason}); save it as UTF-8", USAGE)
    return None


def invoke_translating(invoke: Callable[[], Any]) -> Any:
    """Run a command; turn its typed errors into :class:`CommandError` (used by the group)."""
    try:
        return invoke()
    except Exception as exc:
        error = translate(exc)
        if error is None:
            raise
        raise error from None


def run_main(command: click.Group) -> None:
    """The ``currigen`` process: any error no layer caught becomes one line, never a
    traceback (unless ``CURRIGEN_DEBUG=1``)."""
    from currigen import _interrupt

    _interrupt.install()
    try:
        code = command(standalone_mode=False)
        if _interrupt.requested():  # swallowed somewhere, e.g. by a finaliser: not a success
            raise KeyboardInterrupt
    except click.exceptions.Abort:
        click.echo("aborted", err=True)
        sys.exit(INTERRUPTED)
    except click.ClickException as error:
        error.show()
        sys.exit(error.exit_code)
    except click.exceptions.Exit as stop:
        sys.exit(stop.exit_code)
    except KeyboardInterrupt:
        click.echo("interrupted", err=True)
        sys.exit(INTERRUPTED)
    except Exception as exc:
        if os.environ.get("CURRIGEN_DEBUG"):
            raise
        error = translate(exc) or CommandError(
            f"internal error: {type(exc).__name__}: {capped(str(exc), 3)} (a bug in currigen; "
            "rerun with CURRIGEN_DEBUG=1 to see the traceback, and please report it)",
            RUNTIME,
        )
        error.show()
        sys.exit(error.exit_code)
    sys.exit(code if isinstance(code, int) else 0)
