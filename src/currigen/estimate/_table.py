"""``--dry-run``: the estimate of a run or a campaign as a table in the terminal."""

from __future__ import annotations

import os
from collections.abc import Sequence

from currigen.curriculum import RunConfig
from currigen.estimate._calibrate import Calibration, calibrate, usable_cpus
from currigen.estimate._plan import ASSUMPTIONS, Estimate, estimate_run

__all__ = [
    "campaign_estimates",
    "estimate_table",
    "print_campaign_estimate",
    "print_run_estimate",
    "total",
]


def total(estimates: Sequence[Estimate], workers: int = 1) -> Estimate:
    """The sum of ``estimates``; wall time divided among ``workers`` parallel runs."""

    def add(values):
        values = list(values)
        return None if any(v is None for v in values) else sum(values)

    wall = add(e.wall_s for e in estimates)
    return Estimate(
        "total",
        sum(e.runs for e in estimates),
        sum(e.requests for e in estimates),
        sum(e.input_tokens for e in estimates),
        sum(e.image_tokens for e in estimates),
        sum(e.output_tokens for e in estimates),
        add(e.cost_usd for e in estimates),
        None,
        sum(e.episodes for e in estimates),
        add(e.optimizer_s for e in estimates),
        None if wall is None else wall / max(1, workers),
    )


def _duration(seconds: float | None) -> str:
    if seconds is None:
        return "unknown"
    minutes = seconds / 60
    return (
        f"{seconds:.0f} s"
        if minutes < 2
        else f"{minutes:.0f} min"
        if minutes < 120
        else (f"{minutes / 60:.1f} h")
    )


def _count(n: int) -> str:
    """A count as people read it in a table: 987, 12.3 k, 4.56 M."""
    if n < 10_000:
        return f"{n:,}"
    if n < 1_000_000:
        return f"{n / 1e3:.1f}k"
    return f"{n / 1e6:.2f}M"


def _cost(e: Estimate) -> str:
    if e.cost_usd is None:
        return "unknown price" if e.requests else "-"
    return f"{e.cost_usd:,.2f}"


#: What a campaign spends besides its runs: the analysis (results, statistics, figures), the
#: report and the last run finishing alone. The paper campaign's offline part took 28-29 s more
#: than its runs' sum over 2 workers (docs/reproduction/paper-s8 and paper-s15).
CAMPAIGN_OVERHEAD_S = 30.0

_COLUMNS = ("method", "runs", "LLM req", "in tok", "images", "out tok", "USD", "episodes", "wall")


def _cells(e: Estimate, wall_s: float | None) -> list[str]:
    return [
        e.name,
        f"{e.runs}",
        _count(e.requests),
        _count(e.input_tokens),
        _count(e.image_tokens),
        _count(e.output_tokens),
        _cost(e),
        _count(e.episodes),
        _duration(wall_s),
    ]


def estimate_table(
    estimates: Sequence[Estimate], *, title: str, workers: int = 1, overhead_s: float = 0.0
):
    """A rich ``Table``: one row per method, then the total.

    With ``workers`` runs in parallel each method's wall time is its share of the campaign's
    (its runs' time over the workers), and ``overhead_s`` (the analysis and the report) is a
    row of its own, so the rows add up to the total. The number columns keep their full width
    at any terminal width (80 columns in a pipe); only the method's name folds.
    """
    from rich import box
    from rich.table import Table

    parallel = max(1, workers)
    rows = [(e, None if e.wall_s is None else e.wall_s / parallel) for e in estimates]
    if overhead_s:
        extra = Estimate("analysis", 0, 0, 0, 0, 0, 0.0, None, 0, 0.0, 0.0)
        rows.append((extra, overhead_s))
    every = total([e for e, _ in rows])
    walls = [w for _, w in rows]
    grand = None if any(w is None for w in walls) else sum(walls)
    cells = [_cells(e, w) for e, w in rows] + [_cells(every, grand)]
    columns = list(_COLUMNS)
    if not every.requests:  # no method calls a model: its five columns would all read 0
        keep = [0, 1, 7, 8]
        columns = [columns[k] for k in keep]
        cells = [[row[k] for k in keep] for row in cells]
    table = Table(title=title, title_justify="left", box=box.SIMPLE_HEAD)
    table.pad_edge, table.collapse_padding = False, True
    for k, column in enumerate(columns):
        width = max(len(column), *(len(row[k]) for row in cells))
        if k == 0:
            table.add_column(column, justify="left", overflow="fold", min_width=8)
        else:
            table.add_column(column, justify="right", no_wrap=True, min_width=width)
    for i, row in enumerate(cells):
        table.add_row(*row, end_section=i == len(cells) - 2)
    return table


def _models(estimates: Sequence[Estimate]) -> str:
    models = {}
    for e in estimates:
        if e.model:
            models.setdefault(e.model, []).append(e.name)
    return "; ".join(f"{', '.join(names)}: {model}" for model, names in models.items())


def _notes(calibration: Calibration | None, workers: int) -> str:
    from currigen.llm import PRICES_AS_OF

    timing = "wall time unknown (no calibration for this domain)"
    if calibration is not None:
        threads = (
            f" ({calibration.parallel} processes side by side, one thread and CPU time each)"
            if calibration.parallel > 1
            else ""
        )
        timing = (
            f"calibration on this machine{threads}: "
            f"{calibration.seconds_per_episode * 1e3:.3f} ms per episode ({calibration.episodes} "
            f"episodes in {calibration.seconds:.2f} s, median of 5), times the measured ratio "
            "of a whole run to it (docs/cost-estimate.md)"
        )
    parallel = (
        f"; wall: each method's share of the campaign with {workers} runs in parallel; "
        "analysis: the results, statistics, figures and the report"
        if workers > 1
        else ""
    )
    parallel += _busy()
    return (
        f"Estimate only, nothing was called. LLM req: requests; in tok / out tok: input / "
        f"output tokens; images: the images' share of in tok. {ASSUMPTIONS}. Prices: list "
        f"prices as of {PRICES_AS_OF} (override: --prices, or provider_options.prices). "
        f"{timing}{parallel}."
    )


def _busy() -> str:
    """A warning when other programs keep this machine busy now (the runs would share it)."""
    try:
        load = os.getloadavg()[0]
    except (AttributeError, OSError):
        return ""
    cpus = usable_cpus()
    if load <= cpus:
        return ""
    return (
        f". This machine is busy now (load average {load:.1f} on {cpus} CPUs): the estimate "
        "is for a machine that runs nothing else, and runs started now take longer"
    )


def print_run_estimate(
    config: RunConfig, *, calibration: Calibration | None = None, console=None
) -> Estimate:
    """Print the estimate of one run (``currigen run --dry-run``) and return it."""
    from rich.console import Console

    console = console or Console()
    calibration = calibration or calibrate(config.domain, config.optimizer)
    estimate = estimate_run(config, calibration=calibration, name="run")
    # The spec may be a long path: on a line of its own, so the table keeps its numbers.
    console.print(f"teacher: {config.teacher}", markup=False, highlight=False, soft_wrap=True)
    console.print(estimate_table([estimate], title="Estimated cost of this run"))
    if estimate.model:
        console.print(f"model: {estimate.model}")
    console.print(_notes(calibration, 1), style="dim")
    return estimate


def campaign_estimates(
    campaign,
    methods: Sequence[str] | None = None,
    *,
    calibration: Calibration | None = None,
    parallel: int = 1,
) -> list[Estimate]:
    """One estimate per selected method (all repetitions), then the batch variant's runs."""
    reps = campaign.campaign.repetitions
    seed = campaign.campaign.rep_seeds()[0]
    rows, batch = [], []
    for m in campaign.methods:
        if methods and m.name not in methods:
            continue
        config = RunConfig.model_validate(campaign.run_config(m, seed))
        # Timed with the method's own optimizer options: a profile may be another simulator.
        timing = calibration or calibrate(config.domain, config.optimizer, parallel=parallel)
        rows.append(estimate_run(config, calibration=timing, name=m.name).times(reps))
        budget = campaign.batch_budget()
        if budget is not None:
            fields = {
                **config.model_dump(),
                "administration": "batch",
                "batch_evaluations": budget,
                "teacher": "expert",
                "teacher_options": {},
            }
            batch.append(estimate_run(RunConfig.model_validate(fields), calibration=timing))
    if batch:
        rows.append(total(batch).times(reps, name="batch (RQ2)"))
    return rows


def _campaign_domain(campaign) -> tuple[str, dict]:
    """The domain the campaign's runs use and the first method's optimizer options (a
    campaign has one domain; the notes show that method's calibration)."""
    seed = campaign.campaign.rep_seeds()[0]
    config = RunConfig.model_validate(campaign.run_config(campaign.methods[0], seed))
    return config.domain, config.optimizer


def print_campaign_estimate(
    campaign, *, methods=None, workers: int = 1, calibration=None, console=None
) -> list[Estimate]:
    """Print the estimate of a campaign (``currigen campaign FILE --dry-run``)."""
    from rich.console import Console

    console = console or Console()
    # Runs side by side beyond the cores do not go faster; each worker's run has one thread.
    parallel = max(1, min(workers, usable_cpus()))
    side_by_side = parallel if workers > 1 else 1
    rows = campaign_estimates(campaign, methods, calibration=calibration, parallel=side_by_side)
    calibration = calibration or calibrate(*_campaign_domain(campaign), parallel=side_by_side)
    title = f"Estimated cost of campaign {campaign.campaign.name!r}"
    overhead = CAMPAIGN_OVERHEAD_S if calibration is not None else 0.0
    console.print(
        estimate_table(rows, title=title, workers=parallel, overhead_s=overhead), soft_wrap=False
    )
    if _models(rows):
        console.print(f"models: {_models(rows)}")
    console.print(_notes(calibration, workers), style="dim")
    return rows
