"""``--dry-run``: the estimate of a run or a campaign as a table in the terminal."""

from __future__ import annotations

from collections.abc import Sequence

from currigen.curriculum import RunConfig
from currigen.estimate._calibrate import Calibration, calibrate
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


def estimate_table(estimates: Sequence[Estimate], *, title: str, workers: int = 1):
    """A rich ``Table``: one row per method, then the total."""
    from rich import box
    from rich.table import Table

    table = Table(
        title=title,
        title_justify="left",
        box=box.SIMPLE_HEAD,
        pad_edge=False,
        collapse_padding=True,
    )
    for column in (
        "method",
        "runs",
        "LLM req",
        "in tok",
        "images",
        "out tok",
        "USD",
        "episodes",
        "wall",
    ):
        table.add_column(column, justify="left" if column == "method" else "right", no_wrap=True)
    rows = [*estimates, total(estimates, workers)]
    for i, e in enumerate(rows):
        table.add_row(
            e.name,
            f"{e.runs}",
            _count(e.requests),
            _count(e.input_tokens),
            _count(e.image_tokens),
            _count(e.output_tokens),
            _cost(e),
            _count(e.episodes),
            _duration(e.wall_s),
            end_section=i == len(rows) - 2,
        )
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
        timing = (
            f"calibration on this machine: {calibration.seconds_per_episode * 1e3:.2f} ms "
            f"per episode ({calibration.episodes} episodes in {calibration.seconds:.1f} s)"
        )
    parallel = f"; wall time with {workers} runs in parallel" if workers > 1 else ""
    return (
        f"Estimate only, nothing was called. LLM req: requests; in tok / out tok: input / "
        f"output tokens; images: the images' share of in tok. {ASSUMPTIONS}. Prices: list "
        f"prices as of {PRICES_AS_OF} (override: --prices, or provider_options.prices). "
        f"{timing}{parallel}."
    )


def print_run_estimate(
    config: RunConfig, *, calibration: Calibration | None = None, console=None
) -> Estimate:
    """Print the estimate of one run (``currigen run --dry-run``) and return it."""
    from rich.console import Console

    console = console or Console()
    calibration = calibration or calibrate(config.domain, config.optimizer)
    estimate = estimate_run(config, calibration=calibration, name=config.teacher)
    console.print(estimate_table([estimate], title="Estimated cost of this run"))
    if estimate.model:
        console.print(f"model: {estimate.model}")
    console.print(_notes(calibration, 1), style="dim")
    return estimate


def campaign_estimates(
    campaign, methods: Sequence[str] | None = None, *, calibration: Calibration | None = None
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
        timing = calibration or calibrate(config.domain, config.optimizer)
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
    rows = campaign_estimates(campaign, methods, calibration=calibration)
    calibration = calibration or calibrate(*_campaign_domain(campaign))
    title = f"Estimated cost of campaign {campaign.campaign.name!r}"
    console.print(estimate_table(rows, title=title, workers=workers))
    if _models(rows):
        console.print(f"models: {_models(rows)}")
    console.print(_notes(calibration, workers), style="dim")
    return rows
