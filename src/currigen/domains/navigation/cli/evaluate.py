"""``currigen evaluate``: run a saved policy on arenas and report how it does on each.

Per arena: ``f`` (the fitness, ``0.9 d(600) + 0.1 mean_k d(k)``; the design's ``f_single``), the
final distance ``d(600)`` in metres, and whether it reached the target (``d(600) < 0.05``); then the
means. The column names are those of every other table (:mod:`._columns`).
``--json`` prints one JSON object and nothing else on stdout, for scripts.

The policy is a policy file, or (``--tree``) a tree in JGEA's syntax, so that anyone can check
a JGEA policy here: ``--profile jgea`` runs it as the authors' code does, and ``--json`` gives,
per arena, the numbers their records hold (``fitness``, ``final_d``, ``mean_d``, ``dx``,
``dy``).
"""

from __future__ import annotations

import json

import click

from currigen.domains.navigation.cli import _columns as col
from currigen.domains.navigation.cli._common import (
    PROFILE_HELP,
    console,
    friendly_errors,
    load_bag,
    navigation_options,
)
from currigen.domains.navigation.cli._policy_source import TREE_HELP, policy_and_profile


@click.command(epilog=col.help_epilog(col.F, col.FINAL_DISTANCE, col.REACHED))
@click.argument("policy", metavar="[POLICY]", required=False)
@click.option("--tree", "tree_text", metavar="STRING|FILE", default=None, help=TREE_HELP)
@click.option(
    "--arenas",
    "arenas_spec",
    required=True,
    metavar="FILE",
    help="Arena file, builtin:NAME (builtin:expert, builtin:classic, builtin:test, "
    "builtin:jgea-test, ...), or run:DIR for the curriculum of a finished run.",
)
@click.option(
    "--profile",
    default=None,
    metavar="NAME",
    help=PROFILE_HELP + " Default: the profile the policy file records (paper when it records "
    "none); jgea for --tree.",
)
@click.option("--json", "as_json", is_flag=True, help="Print one JSON object instead of a table.")
@friendly_errors
def evaluate(
    policy: str | None, tree_text: str | None, arenas_spec: str, profile: str | None, as_json: bool
) -> None:
    """Evaluate the policy in POLICY (or --tree) on the arenas in FILE.

    POLICY is a best.json, or the run folder holding one.

    --json prints {"profile", "arenas": [{"name", "fitness", "final_distance", "reached",
    "final_d", "mean_d", "dx", "dy"}], "mean_fitness", "mean_final_distance",
    "reached_fraction"}. fitness is the column f; final_d and mean_d are the final and mean
    distance to the target (the authors' names); dx and dy are the MAP-Elites descriptors
    (under jgea, the final offsets divided by the arena's extent, y downward).

    \b
    Example:
      currigen evaluate runs/demo --arenas builtin:classic
      currigen evaluate --profile jgea --tree '+(x1;*(0.5;x0))' --arenas builtin:jgea-test
    """
    from currigen.domains.navigation import bag_evaluation, make_evaluator

    tree, profile = policy_and_profile(policy, tree_text, profile)
    options = navigation_options(profile)
    arenas = load_bag(arenas_spec)
    batch = make_evaluator(options).evaluate([tree], arenas)
    descriptors = bag_evaluation(batch, arenas).descriptors[0]
    rows = batch.case_records([a.name or f"arena_{c}" for c, a in enumerate(arenas)])
    for c, row in enumerate(rows):
        row["final_d"] = float(batch.final_distance[0, c])
        row["mean_d"] = float(batch.mean_distance[0, c])
        row["dx"], row["dy"] = (float(v) for v in descriptors[c])
    report = {
        "profile": options.profile,
        "arenas": rows,
        "mean_fitness": float(batch.fitness[0].mean()),
        "mean_final_distance": float(batch.final_distance[0].mean()),
        "reached_fraction": float(batch.reached[0].mean()),
    }
    if as_json:
        click.echo(json.dumps(report))
        return
    _print_table(policy or "--tree", arenas_spec, report)


def _print_table(policy: str, arenas_spec: str, report: dict) -> None:
    from rich.text import Text

    # Text: no markup in paths
    title = Text(f"{policy} on {arenas_spec} ({report['profile']} profile)")
    table = col.policy_table(title, report["arenas"])
    n = len(report["arenas"])
    reached = round(report["reached_fraction"] * n)
    table.add_section()
    table.add_row(
        "mean",
        f"{report['mean_fitness']:.4f}",
        f"{report['mean_final_distance']:.4f}",
        f"{reached}/{n}",
        style="bold",
    )
    console().print(table)
