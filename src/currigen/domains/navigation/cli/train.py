"""``currigen train``: optimize one MAP-Elites stage on a bag of arenas.

The output folder holds what a curriculum stage holds: ``best.json`` (the policy ``s*``),
``result.json`` (its results per arena), ``archive.json`` (the final archive, which
``--init-from`` warm-starts from), ``progression.json`` and ``progression.png`` (the best-so-far
policy's final distance per arena against evaluations) and ``trajectories.png`` (``s*`` driving
in every arena). Every file is written atomically.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from pathlib import Path

import click
import numpy as np

from currigen.curriculum._config import MAX_SEED
from currigen.domains.navigation.cli import _columns as col
from currigen.domains.navigation.cli._common import (
    PROFILE_HELP,
    CliError,
    atomic_write_bytes,
    check_evaluations,
    console,
    friendly_errors,
    load_archive,
    load_bag,
    navigation_options,
    stage_progress,
)

#: Fields of result.json that measure time, so they differ between identical runs.
TIMING_FIELDS = ("wall_time_s",)

# A folder holding any of these already has a train result in it.
_RESULT_FILES = ("best.json", "result.json", "archive.json", "progression.json")


@click.command(epilog=col.help_epilog(col.F, col.FINAL_DISTANCE, col.REACHED))
@click.option(
    "--arenas",
    "arenas_spec",
    required=True,
    metavar="FILE",
    help="Arena file, builtin:NAME (builtin:expert, builtin:classic, builtin:test), or "
    "run:DIR for the curriculum of a finished run.",
)
@click.option(
    "--evals",
    type=int,
    default=10_000,
    show_default=True,
    help="Budget of fitness evaluations (each is one episode per arena).",
)
@click.option(
    "--seed", type=click.IntRange(0, MAX_SEED), default=0, show_default=True, help="Stage seed."
)
@click.option(
    "--init-from",
    "init_from",
    metavar="DIR",
    default=None,
    help="Warm-start from DIR/archive.json, the output of an earlier train.",
)
@click.option("--profile", default=None, metavar="NAME", help=PROFILE_HELP)
@click.option("--out", "out", required=True, metavar="DIR", help="Folder for the results.")
@click.option("--force", is_flag=True, help="Overwrite a previous train result in --out.")
@friendly_errors
def train(
    arenas_spec: str,
    evals: int,
    seed: int,
    init_from: str | None,
    profile: str | None,
    out: str,
    force: bool,
) -> None:
    """Optimize one MAP-Elites stage on the bag of arenas in FILE.

    \b
    Example:
      currigen train --arenas builtin:expert --evals 2000 --out runs/train1
      currigen train --arenas more.txt --init-from runs/train1 --out runs/train2
    """
    from currigen.curriculum import case_name
    from currigen.domains.navigation import make_evaluator, profile_record, train_stage

    check_evaluations(evals)
    options = navigation_options(profile)
    out_dir = Path(out)
    _check_out_dir(out_dir, force)
    arenas = load_bag(arenas_spec)
    names = [a.name or case_name(i) for i, a in enumerate(arenas)]
    warm = load_archive(init_from) if init_from is not None else None

    evaluator = make_evaluator(options)
    with stage_progress(evals, description="train") as on_iteration:
        result = train_stage(
            arenas,
            evaluations=evals,
            seed=seed,
            warm_start=warm,
            options=options,
            evaluator=evaluator,
            on_iteration=on_iteration,
            case_names=names,
        )

    # Re-simulate s* once for the trajectories and "reached" (the stage keeps neither), with
    # an evaluator of its own so that the stage's episode count stays the stage's.
    batch = make_evaluator(options).evaluate([result.best], arenas, trajectories=True)
    per_arena = batch.case_records(names)
    summary = {
        **profile_record(options.profile),
        "arenas_spec": arenas_spec,
        "arena_names": names,
        "arenas": per_arena,
        "fitness": float(result.best_fitness),
        "descriptors": [float(d) for d in result.descriptors],
        "evaluations": int(result.evaluations),
        "wall_time_s": float(result.wall_time_s),
        "episodes_simulated": int(evaluator.stats.episodes_simulated),
        "seed": seed,
        "init_from": str(init_from) if init_from is not None else None,
    }
    _write_outputs(out_dir, result, summary, arenas, batch.trajectories[0])
    _print_summary(out_dir, summary)


def _check_out_dir(out_dir: Path, force: bool) -> None:
    if out_dir.exists() and not out_dir.is_dir():
        raise CliError(f"--out {out_dir} is a file; give a folder for the results")
    if not out_dir.is_dir() or force:
        return
    found = [name for name in _RESULT_FILES if (out_dir / name).exists()]
    if found:
        raise CliError(
            f"--out {out_dir} already holds a previous train result ({', '.join(found)}); "
            "pass --force to overwrite it, or choose another --out folder"
        )


def _write_outputs(out_dir: Path, result, summary: dict, arenas, trajectories) -> None:
    from currigen._atomic import atomic_write_text
    from currigen.domains.navigation.arena import render_arenas
    from currigen.gp import TreeGenotype, save_policy

    out_dir.mkdir(parents=True, exist_ok=True)
    names = summary["arena_names"]
    result.archive.save(out_dir / "archive.json", TreeGenotype())
    progression = {"arena_names": names, **result.progression.to_dict()}
    atomic_write_text(out_dir / "progression.json", json.dumps(progression))
    atomic_write_bytes(out_dir / "progression.png", progression_png(result.progression, names))
    titles = [
        f"{a['name']}: d={a['final_distance']:.3f}{' (reached)' if a['reached'] else ''}"
        for a in summary["arenas"]
    ]
    png = render_arenas(arenas, trajectories=list(trajectories), titles=titles)
    atomic_write_bytes(out_dir / "trajectories.png", png)
    # The policy file holds only what the seed determines, so the same command writes the same
    # bytes; the timing is in result.json (docs/architecture.md, "Reproducible artifacts").
    facts = {k: v for k, v in summary.items() if k not in TIMING_FIELDS}
    from currigen.domains.navigation import DEFAULT_PROFILE, policy_record

    facts.update(policy_record(facts.get("profile", DEFAULT_PROFILE), result.best))
    from currigen.domains.navigation._inputs import NAVIGATION_INPUTS

    save_policy(
        out_dir / "best.json",
        result.best,
        input_names=NAVIGATION_INPUTS.names,
        source="currigen train",
        **facts,
    )
    # result.json last: its presence means every other file is complete.
    atomic_write_text(out_dir / "result.json", json.dumps(summary, indent=1))


def progression_png(progression, names: Sequence[str], *, dpi: int = 110) -> bytes:
    """Line plot of the best-so-far policy's final distance per arena against evaluations.

    Args:
        progression: A :class:`currigen.curriculum.Progression`; for navigation its
            ``quality`` ``(I, C)`` is the final distance, metres.
        names: The C arena names, used as the legend.
    """
    import io

    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    evals = np.asarray(progression.evaluations)
    dist = np.asarray(progression.quality).reshape(len(evals), -1)
    fig = Figure(figsize=(7.5, 4.0), dpi=dpi, layout="constrained")
    FigureCanvasAgg(fig)
    ax = fig.subplots()
    colors = _palette(dist.shape[1])
    marker = "o" if len(evals) <= 40 else None  # one dot per iteration while they stay apart
    for c in range(dist.shape[1]):
        ax.plot(
            evals,
            dist[:, c],
            label=names[c],
            color=colors[c],
            linewidth=1.6,
            marker=marker,
            markersize=3,
        )
    ax.set_xlabel("fitness evaluations")
    ax.set_ylabel("final distance to target (m)")
    ax.set_title("Progression of the best-so-far policy (lower is better)")
    ax.set_xlim(0, max(int(evals[-1]), 1))
    ax.set_ylim(0, max(float(np.nanmax(dist)) * 1.05, 0.1))
    ax.grid(True, alpha=0.3)
    # Outside the axes, so it never hides a line.
    fig.legend(
        title="arena", loc="outside right upper", fontsize=8, ncol=1 if dist.shape[1] <= 12 else 2
    )
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi, metadata={"Software": None})
    return buf.getvalue()


def _palette(n: int) -> list:
    from matplotlib import colormaps

    cmap = colormaps["tab10" if n <= 10 else "tab20"]
    return [cmap(i % cmap.N) for i in range(n)]


def _print_summary(out_dir: Path, summary: dict) -> None:
    table = col.policy_table(f"s* on {len(summary['arenas'])} arena(s)", summary["arenas"])
    out = console()
    out.print(table)
    out.print(
        f"{col.F}(s*; C) = {summary['fitness']:.4f} after {summary['evaluations']} evaluations "
        f"in {summary['wall_time_s']:.1f} s"
    )
    out.print(
        f"Results in {out_dir}/: best.json, result.json, archive.json, progression.json, "
        "progression.png, trajectories.png"
    )
