"""``currigen bench``: simulator and optimizer speed, measured side by side."""

from __future__ import annotations

import json

import click

from currigen.curriculum._config import MAX_EVALUATIONS, MAX_SEED


@click.command()
@click.option("--json", "as_json", is_flag=True, help="Print one JSON object and nothing else.")
@click.option(
    "--evals",
    default=10_000,
    show_default=True,
    type=click.IntRange(100, MAX_EVALUATIONS),
    help="Budget of each timed stage.",
)
@click.option(
    "--full-run",
    is_flag=True,
    help="Also time real 8-stage runs (8 x --evals evaluations, warm starts), this version and "
    "the previous release interleaved, --repeats times each (a few minutes).",
)
@click.option(
    "--run-teacher",
    "run_teacher",
    metavar="SPEC",
    help="Also time `currigen run --teacher SPEC` for --seeds, side by side with the previous "
    "release (e.g. file:campaigns/paper-appendix.txt).",
)
@click.option(
    "--seeds",
    default="1,2,3",
    show_default=True,
    help="Seeds of the --run-teacher runs (comma-separated).",
)
@click.option(
    "--baseline",
    default="auto",
    show_default=True,
    metavar="auto|none|PATH|rev:REV",
    help="Release to compare with: auto exports the commit before the issue-12 speed-ups from "
    "this git checkout; PATH is a source tree; none skips the comparison.",
)
@click.option(
    "--repeats",
    default=3,
    show_default=True,
    type=click.IntRange(min=1),
    help="Full runs per version (the median is reported).",
)
@click.option("--seed", default=0, show_default=True, type=click.IntRange(0, MAX_SEED))
def bench(
    as_json: bool,
    evals: int,
    full_run: bool,
    run_teacher: str | None,
    seeds: str,
    baseline: str,
    repeats: int,
    seed: int,
) -> None:
    """Measure robot-steps/s, episodes/s and stage wall times against the NumPy reference.

    Trees come from a real MAP-Elites archive (their sizes are reported). The kernel is timed
    on 1 and 8 arenas with the cache off, and the time of a robot-step is split between the
    tree, the rays and the collision test; stages are real 10,000-evaluation runs (cache on).
    """
    from rich.console import Console

    from currigen.domains.navigation.bench import BenchConfig, run_benchmarks

    err = Console(stderr=True)

    def log(message: str) -> None:
        err.print(f"[dim]{message}[/dim]")

    # Every option is checked before the minutes of measuring start.
    seed_list = _seeds(seeds)
    teacher = _absolute_teacher(run_teacher) if run_teacher else None
    versions = _versions(baseline) if (full_run or run_teacher) else []
    result = run_benchmarks(BenchConfig(stage_evals=evals, seed=seed), log=log)
    if full_run:
        from currigen.domains.navigation.bench._baseline import compare_full_runs

        result["full_run"] = compare_full_runs(
            versions, evals=evals, seed=seed, repeats=repeats, log=log
        )
    if teacher:
        from currigen.domains.navigation.bench._baseline import compare_cli_runs

        result["cli_run"] = compare_cli_runs(versions, teacher=teacher, seeds=seed_list, log=log)
    if as_json:
        click.echo(json.dumps(result, indent=1))
        return
    _print_table(result)


def _seeds(text: str) -> list[int]:
    try:
        seeds = [int(s) for s in text.split(",") if s.strip()]
    except ValueError:
        seeds = [-1]
    if not seeds or not all(0 <= s <= MAX_SEED for s in seeds):
        raise click.BadParameter(
            f"{text[:60]!r}: give seeds from 0 to 2^63-1 separated by commas", param_hint="--seeds"
        )
    return seeds


def _versions(baseline: str) -> list:
    from currigen.domains.navigation.bench._baseline import BaselineError, Version, baseline_source

    current = Version("this version", None)
    if baseline == "none":
        return [current]
    try:
        return [current, baseline_source(baseline)]
    except BaselineError as error:  # a --baseline that names no usable source
        from currigen.cli._errors import USAGE, CommandError

        raise CommandError(str(error), USAGE) from None


def _absolute_teacher(spec: str) -> str:
    # The runs happen in temporary directories; a relative arena file must still resolve.
    from pathlib import Path

    if spec.startswith("file:"):
        path = Path(spec[5:]).expanduser()
        if not path.is_file():
            raise click.BadParameter(f"no arena file {path}", param_hint="--run-teacher")
        return f"file:{path.resolve()}"
    return spec


def _print_table(r: dict) -> None:
    from rich.console import Console
    from rich.table import Table

    console = Console()
    console.print(_environment_line(r["environment"]))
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
    for key, sp in r["split"].items():
        ns = sp["ns_per_step"]
        table.add_row(
            f"one core, {key.replace('_', ' ')}: ns per simulated robot-step",
            f"{ns['full']:.0f} = tree {ns['tree']:.0f} + rays {ns['rays']:.0f} + collision "
            f"{ns['collision']:.0f} + rest {ns['rest']:.0f}",
        )
        table.add_row(
            f"  robot-steps/s (one core; {sp['steps_filled_in'] / sp['steps']:.0%} filled in)",
            f"{sp['steps_per_s']:,.0f}",
        )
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
    for key, title in (("full_run", "full run"), ("cli_run", "currigen run")):
        if key in r:
            _comparison_rows(table, r[key], title)
    console.print(table)


def _environment_line(env: dict) -> str:
    p = env["packages"]
    commit = env["commit"]
    source = (
        f"commit {commit['sha'][:10]}{' with uncommitted changes' if commit['dirty'] else ''}"
        if commit
        else "not a git checkout"
    )
    return (
        f"machine: {env['cpu']}, {env['usable_cpus']} usable CPUs, {env['numba_threads']} numba "
        f"threads; Python {env['python']}, numpy {p['numpy']}, numba {p['numba']}, llvmlite "
        f"{p['llvmlite']}; {source}"
    )


def _comparison_rows(table, comparison: dict, title: str) -> None:
    for v in comparison["versions"]:
        runs = ", ".join(f"{x['seconds']:.1f}" for x in v["runs"])
        table.add_row(
            f"{title}, {v['label']}: median wall s (runs)", f"{v['seconds']:.1f} ({runs})"
        )
        table.add_row("  median CPU s", f"{v['cpu_seconds']:.1f}")
    if "speedup" in comparison:
        table.add_row(f"  {title}: previous / this version", f"{comparison['speedup']:.2f}x")
    table.add_row("  same results", "yes" if comparison["identical"] else "NO")
    first = comparison["versions"][0]["runs"][0]
    if "cache_hit_rate" in first:
        table.add_row("  cache hit rate (this version)", f"{first['cache_hit_rate']:.1%}")
    if "steps_filled_in_share" in first:
        table.add_row("  robot-steps filled in", f"{first['steps_filled_in_share']:.1%}")
