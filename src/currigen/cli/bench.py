"""``currigen bench``: simulator and optimizer speed, measured side by side."""

from __future__ import annotations

import json

import click


@click.command()
@click.option("--json", "as_json", is_flag=True, help="Print one JSON object and nothing else.")
@click.option(
    "--evals",
    default=10_000,
    show_default=True,
    type=click.IntRange(min=100),
    help="Budget of each timed stage.",
)
@click.option(
    "--full-run",
    is_flag=True,
    help="Also time a real 8-stage run (8 x --evals evaluations, about a minute).",
)
@click.option("--seed", default=0, show_default=True, type=int)
def bench(as_json: bool, evals: int, full_run: bool, seed: int) -> None:
    """Measure robot-steps/s, episodes/s and stage wall times against the NumPy reference.

    Trees come from a real MAP-Elites archive (their sizes are reported). The kernel is timed
    on 1 and 8 arenas with the cache off; stages are real 10,000-evaluation runs (cache on).
    """
    from rich.console import Console

    from currigen.bench import BenchConfig, run_benchmarks

    err = Console(stderr=True)
    config = BenchConfig(stage_evals=evals, full_run=full_run, seed=seed)
    result = run_benchmarks(config, log=(lambda m: err.print(f"[dim]{m}[/dim]")))
    if as_json:
        click.echo(json.dumps(result, indent=1))
        return
    _print_table(result)


def _print_table(r: dict) -> None:
    from rich.console import Console
    from rich.table import Table

    console = Console()
    s = r["trees"]["size"]
    ss = r["trees"]["simplified_size"]
    console.print(
        f"trees: {r['trees']['count']} from a MAP-Elites archive; size mean {s['mean']:.0f}, "
        f"median {s['median']:.0f}, p90 {s['p90']:.0f}, max {s['max']} "
        f"(simplified mean {ss['mean']:.0f}, median {ss['median']:.0f})"
    )
    table = Table(title="currigen bench")
    table.add_column("measure")
    table.add_column("value", justify="right")
    for key, k in r["kernel"].items():
        table.add_row(f"kernel {key.replace('_', ' ')}: robot-steps/s", f"{k['steps_per_s']:,.0f}")
        table.add_row(f"kernel {key.replace('_', ' ')}: episodes/s", f"{k['episodes_per_s']:,.0f}")
    ref = r["reference"]
    table.add_row("NumPy reference: robot-steps/s", f"{ref['steps_per_s']:,.0f}")
    table.add_row("kernel / reference (same trees)", f"{ref['speedup_same_trees']:,.0f}x")
    for key, st in r["stage"].items():
        label = key.replace("_", " ")
        table.add_row(
            f"stage of {r['config']['stage_evals']:,} evals, {label}", f"{st['seconds']:.1f} s"
        )
        table.add_row(
            f"  vs reference (estimated {st['reference_estimate_s'] / 60:,.0f} min)",
            f"{st['speedup_vs_reference']:,.0f}x",
        )
    table.add_row(
        f"full run estimate ({r['full_run_episodes']:,} episodes)",
        f"{r['full_run_estimate_s']:.0f} s",
    )
    if "full_run" in r:
        fr = r["full_run"]
        table.add_row("full run measured", f"{fr['seconds']:.0f} s")
        table.add_row("  cache hit rate", f"{fr['cache_hit_rate']:.1%}")
    console.print(table)
