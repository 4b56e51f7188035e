"""``currigen policy``: read a saved policy as an exact formula, as LaTeX or as Python.

``show`` prints the tree's readable formula (:func:`currigen.gp.readable_formula`): exact
rewriting first (constant folding, dead branches, interval bounds), then SymPy within a time
limit, whichever is smaller; it never fails and never changes the function on the chosen
input domain. Under the formula come the conventions of the protected operators and a
glossary of the inputs the formula reads. ``stats`` measures this over many policies.
"""

from __future__ import annotations

import textwrap

import click

from currigen.domains.navigation._profile import DEFAULT_PROFILE
from currigen.domains.navigation.cli._common import CliError, console, friendly_errors
from currigen.domains.navigation.cli._policy_source import TREE_HELP, policy_and_profile

_INPUTS_HELP = (
    "Where the formula must equal the tree: any (every double, NaN included), finite (every "
    "real input vector; the controller only feeds these), in-range (every input within its "
    "range in docs/inputs.md; drops branches the robot can never take)."
)


@click.group()
def policy() -> None:
    """Inspect saved policies (best.json files)."""


def _inputs_option(func):
    from currigen.gp import INPUT_DOMAINS

    return click.option(
        "--inputs",
        type=click.Choice(INPUT_DOMAINS),
        default="finite",
        show_default=True,
        help=_INPUTS_HELP,
    )(func)


def _time_limit_option(func):
    from currigen.gp import DEFAULT_TIME_LIMIT

    return click.option(
        "--simplify-timeout",
        type=click.FloatRange(min=0),
        default=DEFAULT_TIME_LIMIT,
        show_default=True,
        metavar="S",
        help="Seconds SymPy may spend on one formula; 0 shows the exact rewriting only.",
    )(func)


@policy.command()
@click.argument("policy_path", metavar="[POLICY]", required=False)
@click.option("--tree", "tree_text", metavar="STRING|FILE", default=None, help=TREE_HELP)
@click.option(
    "--jgea",
    "as_jgea",
    is_flag=True,
    help="Print only the tree in JGEA's syntax (Tree.toString(); inputs x0..x20), for any policy.",
)
@click.option("--latex", is_flag=True, help="Print only the formula as LaTeX.")
@click.option(
    "--python", "as_python", is_flag=True, help="Print a standalone Python function inputs -> a'."
)
@_inputs_option
@_time_limit_option
@click.option(
    "--digits",
    type=click.IntRange(1, 17),
    default=4,
    show_default=True,
    help="Significant digits of the constants shown (17: every constant exactly).",
)
@click.option(
    "--width",
    type=click.IntRange(min=40),
    default=None,
    help="Wrap the formula to this many columns (default: the terminal's width).",
)
@friendly_errors
def show(
    policy_path: str | None,
    tree_text: str | None,
    as_jgea: bool,
    latex: bool,
    as_python: bool,
    inputs: str,
    simplify_timeout: float,
    digits: int,
    width: int | None,
) -> None:
    """Print the policy in POLICY as an exact formula, with a glossary of its inputs.

    POLICY is a best.json, or the run folder holding one; --tree gives a tree in JGEA's
    syntax instead.

    The formula's variables are the 21 controller inputs: 7 sensor readings (5 rays, the
    target distance and angle, each scaled to [-1, 1]), their trends and their means; the
    glossary under the formula and docs/inputs.md say what each one means. A policy of the
    jgea profiles (and a --tree) is printed in JGEA's syntax with the glossary of that
    profile's inputs, whose order and meaning differ (docs/fidelity.md).
    """
    from currigen.domains.navigation._inputs import NAVIGATION_INPUTS
    from currigen.gp import readable_formula, to_python

    given = [
        n for n, on in (("--latex", latex), ("--python", as_python), ("--jgea", as_jgea)) if on
    ]
    if len(given) > 1:
        listed = f"{', '.join(given[:-1])} and {given[-1]}"
        raise CliError(f"{listed} exclude each other; pass one of them")
    tree, profile = policy_and_profile(policy_path, tree_text, None)
    if as_jgea or profile != DEFAULT_PROFILE:
        from currigen.gp._jgea_syntax import to_jgea_string
    if as_jgea:
        click.echo(to_jgea_string(tree))
        return
    if profile != DEFAULT_PROFILE:
        if latex or as_python:
            raise CliError(
                f"--latex and --python name the paper profile's inputs; this policy is of the "
                f"{profile!r} profile. Use --jgea"
            )
        for line in _jgea_report(tree, profile, to_jgea_string(tree)):
            click.echo(line)
        return
    if as_python:
        click.echo(to_python(tree, inputs=inputs, space=NAVIGATION_INPUTS), nl=False)
        return
    formula = readable_formula(
        tree,
        time_limit=simplify_timeout,
        digits=digits,
        inputs=inputs,
        space=NAVIGATION_INPUTS,
    )
    if latex:
        click.echo(formula.latex)
        return
    out = console()
    for line in _report(formula, tree, width or min(out.width, 120)):
        out.print(line, markup=False)


def _jgea_report(tree, profile: str, text: str) -> list[str]:
    from currigen.domains.navigation._profile import (
        JGEA_CONVENTIONS,
        JGEA_INPUTS,
        JGEA_STEERING,
        profile_named,
    )

    operators = profile_named(profile).operators or "jan11"
    return [
        f"tree:    {tree.size} nodes, height {tree.height}, {profile} profile",
        "",
        text,
        "",
        JGEA_CONVENTIONS[operators],
        JGEA_STEERING,
        "",
        "Inputs (JGEA's order):",
        *(f"  {name:<9}{rng:<10}{meaning}" for name, rng, meaning in JGEA_INPUTS),
    ]


def _report(formula, tree, width: int) -> list[str]:
    from currigen.domains.navigation._inputs import (
        CONVENTIONS,
        NAVIGATION_INPUTS,
        SCALES,
        glossary_lines,
    )
    from currigen.gp import readable_formula, wrap_formula
    from currigen.gp._formula import DOMAIN_TEXT

    by = "SymPy" if formula.method == "sympy" else "exact rewriting"
    lines = [
        f"tree:    {tree.size} nodes, height {tree.height}",
        f"formula: {formula.nodes} nodes, by {by} in {formula.seconds:.1f} s; equals the tree "
        f"{DOMAIN_TEXT[formula.inputs]}",
    ]
    if formula.note:
        lines.append(f"         ({formula.note})")
    if formula.inputs != "in-range":
        narrower = readable_formula(tree, time_limit=0, inputs="in-range", space=NAVIGATION_INPUTS)
        if narrower.nodes < formula.nodes:
            lines.append(
                f"         {narrower.nodes} nodes with --inputs in-range (branches the robot "
                "can never take dropped; the form the run report shows)"
            )
    lines += ["", *wrap_formula(f"a' = {formula.text}", width=width, indent=6), ""]
    for convention in CONVENTIONS:
        lines += textwrap.wrap(convention, width=width, subsequent_indent="  ")
    lines.append("")
    used = formula.inputs_used
    if used:
        lines.append(f"Inputs ({len(used)} of 21, see docs/inputs.md):")
        lines += [f"  {line}" for line in glossary_lines(used)]
        lines += [f"  {line}" for line in SCALES]
    else:
        lines.append("The formula reads no input: the policy always does the same thing.")
    return lines


@policy.command()
@click.argument("paths", nargs=-1, required=True, metavar="PATH...")
@click.option(
    "--elites",
    type=click.IntRange(min=0),
    default=0,
    show_default=True,
    metavar="N",
    help="Also measure the N best elites of every archive.json found.",
)
@_inputs_option
@_time_limit_option
@click.option(
    "--budget",
    type=click.FloatRange(min=0),
    default=10.0,
    show_default=True,
    metavar="S",
    help="Seconds a formula may take in all; the summary gives the share under it.",
)
@click.option("--json", "json_out", metavar="FILE", help="Also write every measurement here.")
@friendly_errors
def stats(
    paths: tuple[str, ...],
    elites: int,
    inputs: str,
    simplify_timeout: float,
    budget: float,
    json_out: str | None,
) -> None:
    """Measure formula printing over every policy under PATH... (run folders or best.json).

    Each policy's formula (text and LaTeX) is timed from a cold SymPy cache, as a fresh
    `currigen policy show` would compute it. The table gives, per kind (final s* of a run,
    s* of a stage, archive elite, other policy file): how many printed a formula and LaTeX,
    the share under --budget seconds, the median and longest wall time, the median CPU
    time, the median node counts of the tree, after exact rewriting and as shown, and how
    often SymPy's form was the smaller one.
    """
    from currigen.domains.navigation.cli._policy_stats import (
        find_policies,
        measure,
        summary_rows,
        write_json,
    )

    records = []
    err = console(stderr=True)
    for source, kind, tree in find_policies(list(paths), elites):
        records.append(measure(source, kind, tree, time_limit=simplify_timeout, inputs=inputs))
        err.print(
            f"{len(records):5d} {kind:6s} {records[-1].seconds:5.1f} s  {source}", markup=False
        )
    if not records:
        raise CliError(
            f"no best.json under {', '.join(paths)}; pass run directories (from `currigen run`) "
            "or policy files"
        )
    rows = summary_rows(records, budget)
    _print_summary(rows, budget)
    if json_out:
        settings = {
            "inputs": inputs,
            "simplify_timeout": simplify_timeout,
            "budget": budget,
            "elites": elites,
            "paths": list(paths),
        }
        write_json(json_out, records, rows, settings)


def _print_summary(rows: list[dict], budget: float) -> None:
    header = (
        f"{'kind':<7}{'policies':>9}{'printed':>9}{f'< {budget:g} s':>9}{'median s':>10}"
        f"{'max s':>8}{'med CPU s':>10}   nodes: {'tree':>6}{'rewritten':>10}{'shown':>7}"
        f"{'SymPy':>7}"
    )
    out = console()
    out.print(header, markup=False)
    for r in rows:
        out.print(
            f"{r['kind']:<7}{r['policies']:>9}{r['printed_pct']:>8.0f}%"
            f"{r['under_budget_pct']:>8.0f}%{r['median_s']:>10.2f}{r['max_s']:>8.2f}"
            f"{r['median_cpu_s']:>10.2f}          {r['median_tree_nodes']:>6g}"
            f"{r['median_rewritten_nodes']:>10g}{r['median_nodes']:>7g}{r['sympy_pct']:>6.0f}%",
            markup=False,
        )
    out.print(
        "printed: formula and LaTeX shown; SymPy: share where SymPy's form was the smaller one "
        "(else the exact rewriting is shown)",
        markup=False,
    )
