"""``currigen evaluate``: run a saved policy on arenas and report how it does on each.

Per arena: ``f`` (the fitness, ``0.9 d(600) + 0.1 mean_k d(k)``; the design's ``f_single``), the
final distance ``d(600)`` in metres, and whether it reached the target (``d(600) < 0.05``); then the
means. The column names are those of every other table (:mod:`currigen.cli._columns`).
``--json`` prints one JSON object and nothing else on stdout, for scripts.
"""

from __future__ import annotations

import json

import click

from currigen.cli import _columns as col
from currigen.cli._common import console, friendly_errors, load_bag, load_policy_file


@click.command(epilog=col.help_epilog(col.F, col.FINAL_DISTANCE, col.REACHED))
@click.argument("policy", metavar="POLICY")
@click.option(
    "--arenas",
    "arenas_spec",
    required=True,
    metavar="FILE",
    help="Arena file, builtin:NAME (builtin:expert, builtin:classic, builtin:test), or "
    "run:DIR for the curriculum of a finished run.",
)
@click.option("--json", "as_json", is_flag=True, help="Print one JSON object instead of a table.")
@friendly_errors
def evaluate(policy: str, arenas_spec: str, as_json: bool) -> None:
    """Evaluate the policy in POLICY on the arenas in FILE.

    POLICY is a best.json, or the run folder holding one.

    --json prints {"arenas": [{"name", "fitness", "final_distance", "reached", ...}],
    "mean_fitness", "mean_final_distance", "reached_fraction"}; fitness is the column f.

    \b
    Example:
      currigen evaluate runs/demo --arenas builtin:classic
      currigen evaluate runs/train1/best.json --arenas my_arenas.txt
    """
    from currigen.domains.navigation.sim import evaluate_trees

    tree = load_policy_file(policy).tree
    arenas = load_bag(arenas_spec)
    batch = evaluate_trees([tree], arenas)
    rows = batch.case_records([a.name or f"arena_{c}" for c, a in enumerate(arenas)])
    report = {
        "arenas": rows,
        "mean_fitness": float(batch.fitness[0].mean()),
        "mean_final_distance": float(batch.final_distance[0].mean()),
        "reached_fraction": float(batch.reached[0].mean()),
    }
    if as_json:
        click.echo(json.dumps(report))
        return
    _print_table(policy, arenas_spec, report)


def _print_table(policy: str, arenas_spec: str, report: dict) -> None:
    from rich.text import Text

    # Text: no markup in paths
    table = col.policy_table(Text(f"{policy} on {arenas_spec}"), report["arenas"])
    n = len(report["arenas"])
    reached = round(report["reached_fraction"] * n)
    table.add_section()
    table.add_row("mean", f"{report['mean_fitness']:.4f}", f"{report['mean_final_distance']:.4f}",
                  f"{reached}/{n}", style="bold")  # fmt: skip
    console().print(table)
