"""``currigen policy``: read a saved policy as a formula, as LaTeX or as Python.

Before printing, the tree goes through the same exact simplification the simulator uses
(constant folding, dead ternary branches), which changes no output bit and often shrinks the
tree a lot. SymPy's ``simplify`` can take minutes on a large tree, so it runs under a time
limit; past it, the unsimplified SymPy form is shown and the output says so.
"""

from __future__ import annotations

import signal
import threading
import time
from collections.abc import Callable
from typing import TypeVar

import click

from currigen.cli._common import CliError, console, friendly_errors, load_policy_file

T = TypeVar("T")


class _TimeLimit(BaseException):
    """Raised by the alarm; a BaseException so that SymPy's ``except Exception`` cannot eat it."""


def _within(seconds: float, func: Callable[[], T]) -> T | None:
    """``func()``, or None if it takes longer than ``seconds`` (no limit off the main thread)."""
    if seconds <= 0:
        return None
    if (
        not hasattr(signal, "setitimer")
        or threading.current_thread() is not threading.main_thread()
    ):
        return func()

    def on_alarm(signum, frame):
        raise _TimeLimit

    previous = signal.signal(signal.SIGALRM, on_alarm)
    outer, _ = signal.setitimer(signal.ITIMER_REAL, seconds)
    started = time.monotonic()
    try:
        return func()
    except _TimeLimit:
        return None
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)
        if outer > 0:  # someone else's alarm (e.g. pytest-timeout) was pending: re-arm it
            left = outer - (time.monotonic() - started)
            signal.setitimer(signal.ITIMER_REAL, max(left, 0.001))


@click.group()
def policy() -> None:
    """Inspect saved policies (best.json files)."""


@policy.command()
@click.argument("policy_path", metavar="POLICY.json")
@click.option("--latex", is_flag=True, help="Print the simplified formula as LaTeX.")
@click.option(
    "--python", "as_python", is_flag=True, help="Print a standalone Python function inputs -> a'."
)
@click.option(
    "--simplify-timeout",
    type=float,
    default=10.0,
    show_default=True,
    metavar="S",
    help="Seconds SymPy may spend simplifying; 0 skips simplification.",
)
@friendly_errors
def show(policy_path: str, latex: bool, as_python: bool, simplify_timeout: float) -> None:
    """Print the policy in POLICY.json: size, height, formula and simplified formula.

    The formula's variables are the 21 controller inputs: the 7 current readings, their trends
    and their means (see `docs/architecture.md`).
    """
    from currigen.gp import (
        FormulaError,
        Tree,
        simplify_program,
        to_infix,
        to_latex,
        to_python,
        to_sympy,
    )

    if latex and as_python:
        raise CliError("--latex and --python exclude each other; pass one of them")
    original = load_policy_file(policy_path).tree
    tree = Tree(*simplify_program(original.ops, original.vals))

    if as_python:
        click.echo(to_python(tree), nl=False)
        return
    if latex:
        try:
            text = _within(simplify_timeout, lambda: to_latex(tree))
            click.echo(text if text is not None else to_latex(tree, simplify=False))
        except FormulaError as exc:
            raise CliError(f"no LaTeX for {policy_path}: {exc}; use --python instead") from None
        return

    from currigen.gp import simplified_formula

    out = console()
    out.print(f"size: {original.size} nodes, height {original.height}", markup=False)
    if tree.size != original.size:
        out.print(f"after exact folding: {tree.size} nodes, height {tree.height}", markup=False)
    out.print(f"formula: {to_infix(tree)}", markup=False)
    try:
        simplified = _within(simplify_timeout, lambda: simplified_formula(tree))
        if simplified is None:
            note = (
                "skipped"
                if simplify_timeout <= 0
                else f"SymPy gave up after {simplify_timeout:g} s"
            )
            out.print(
                f"simplified ({note}; unsimplified SymPy form): {to_sympy(tree)}", markup=False
            )
        else:
            out.print(f"simplified: {simplified}", markup=False)
    except FormulaError as exc:
        out.print(f"simplified: not available ({exc})", markup=False)
