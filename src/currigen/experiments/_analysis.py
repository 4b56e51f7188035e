"""From run directories to the campaign's results, statistics tables and figures."""

from __future__ import annotations

import json
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

import pandas as pd

from currigen._atomic import atomic_write_text
from currigen.experiments._comparisons import by_set_table, comparisons_table, verdict_table
from currigen.experiments._effects import DEFAULT_MARGIN
from currigen.experiments._stats import (
    ALPHA,
    batch_vs_progressive,
    describe,
    pairwise,
    significance_matrix,
)
from currigen.experiments._tables import write_table
from currigen.experiments._tidy import final_rows, method_order, metric_columns, write_results

_NOTES = (
    f"Final stage of complete runs. Two-sided Mann-Whitney U; p_holm: Holm-corrected over the "
    f"comparisons of one metric; * / significant: p_holm < {ALPHA}. A12(a, b) = P(a > b) + "
    "P(a = b)/2; every metric is a cost, so A12 < 0.5 means a is better. NaN: no test (see note). "
    "diff = median(a) - median(b) with its 95 % BCa bootstrap interval [ci_low, ci_high] "
    "(paired by seed when both hold the same seeds) and 90 % interval [ci90_low, ci90_high]. "
    "verdict of a against b: better / worse (p_holm < 0.05 and the 95 % interval excludes 0), "
    "equivalent (the 90 % interval inside +-margin: two one-sided tests), else inconclusive. "
    "detectable: the smallest median difference this design detects with 80 % power, "
    "estimated by resampling the campaign's own runs."
)


@dataclass
class CampaignStats:
    """All statistics of a campaign, one table per kind.

    Attributes:
        summary: ``variant, method, metric, n, median, q1, q3``.
        pairwise: Per metric, the pairwise table of the progressive methods.
        matrix: Per metric, the significance matrix.
        batch: ``metric, method, ...``: progressive against batch (empty if no batch runs).
        profiles: Method names by the profile their runs name (``""``: none). Methods of
            different profiles are never compared: each profile's pairs are their own family
            of the Holm correction.
    """

    summary: pd.DataFrame
    pairwise: dict[str, pd.DataFrame] = field(default_factory=dict)
    matrix: dict[str, pd.DataFrame] = field(default_factory=dict)
    batch: pd.DataFrame = field(default_factory=pd.DataFrame)
    profiles: dict[str, list[str]] = field(default_factory=dict)

    @property
    def mixes_profiles(self) -> bool:
        """Whether the campaign's methods ran under more than one profile."""
        return len(self.profiles) > 1


def methods_by_profile(
    results: pd.DataFrame, methods: list[str], declared: Mapping[str, str] | None = None
) -> dict[str, list[str]]:
    """``{profile: [methods]}`` in method order; a table without profiles is one group.

    A method's profile is the one its runs name; ``declared`` (method -> profile, from the
    campaign file) places a method with no runs named, such as a skipped LLM method.
    """
    declared = declared or {}
    groups: dict[str, list[str]] = {}
    for m in methods:
        values = []
        if "profile" in results:
            values = results.loc[results["method"] == m, "profile"].dropna().astype(str).unique()
        named = values[0] if len(values) and values[0] else ""
        groups.setdefault(named or declared.get(m, ""), []).append(m)
    return groups


def _pairwise_within(groups: dict, profiles: dict[str, list[str]], margin: float) -> pd.DataFrame:
    """The pairwise table, profile by profile (never across two profiles)."""
    tables = [pairwise({m: groups[m] for m in names}, margin=margin) for names in profiles.values()]
    if len(tables) == 1:
        return tables[0]
    return pd.concat([t for t in tables if not t.empty] or tables[:1], ignore_index=True)


def _groups(final: pd.DataFrame, metric: str, methods: list[str]) -> dict[str, pd.Series]:
    """Each method's final values of ``metric``, indexed by the runs' seeds (for pairing)."""
    groups = {}
    for m in methods:
        rows = final.loc[final["method"] == m, ["seed", metric]].dropna()
        groups[m] = pd.Series(rows[metric].to_numpy(dtype=float), index=rows["seed"].to_numpy())
    return groups


def campaign_statistics(
    results: pd.DataFrame, methods: list[str] | None = None, *, margin: float = DEFAULT_MARGIN
) -> CampaignStats:
    """Compute every table from the tidy results.

    Args:
        results: The tidy table (``tidy_results``).
        methods: Method order; defaults to the order of appearance.
        margin: The campaign's ``equivalence_margin``.
    """
    methods = methods or list(dict.fromkeys(results["method"]))
    methods = [m for m in methods if m in set(results["method"])]
    prog, bat = final_rows(results), final_rows(results, variant="batch")
    metrics = metric_columns(results)
    rows = []
    for variant, final in (("progressive", prog), ("batch", bat)):
        for m in methods:
            for metric in metrics:
                values = final.loc[final["method"] == m, metric].dropna() if len(final) else []
                if variant == "batch" and not len(values):
                    continue
                rows.append(
                    {"variant": variant, "method": m, "metric": metric, **describe(list(values))}
                )
    # The columns are named even without rows: a campaign whose every run failed still gets
    # a readable (empty) summary table.
    columns = ["variant", "method", "metric", "n", "median", "q1", "q3"]
    profiles = methods_by_profile(results, methods)
    stats = CampaignStats(summary=pd.DataFrame(rows, columns=columns), profiles=profiles)
    batch_tables = []
    for metric in metrics:
        groups = _groups(prog, metric, methods) if len(prog) else {m: [] for m in methods}
        stats.pairwise[metric] = _pairwise_within(groups, profiles, margin)
        stats.matrix[metric] = significance_matrix(stats.pairwise[metric], methods)
        if len(bat):
            table = batch_vs_progressive(groups, _groups(bat, metric, methods), margin=margin)
            batch_tables.append(table.assign(metric=metric))
    if batch_tables:
        frame = pd.concat(batch_tables, ignore_index=True)
        stats.batch = frame[["metric", *[c for c in frame.columns if c != "metric"]]]
    return stats


def write_statistics(campaign_dir: str | Path, stats: CampaignStats) -> list[Path]:
    """Write ``comparisons.csv`` and ``stats/*.csv|md|tex``; return the paths."""
    out = Path(campaign_dir) / "stats"
    comparisons = comparisons_table(stats.pairwise, stats.batch)
    out.mkdir(parents=True, exist_ok=True)
    atomic_write_text(Path(campaign_dir) / "comparisons.csv", comparisons.to_csv(index=False))
    paths = [Path(campaign_dir) / "comparisons.csv"]
    if not comparisons.empty:
        paths += write_table(
            verdict_table(comparisons),
            out / "verdicts",
            title="Verdicts: every pair of methods on every metric",
            notes=_NOTES,
        )
    per_set = by_set_table(comparisons)
    if not per_set.empty:
        paths += write_table(
            per_set,
            out / "verdicts_by_set",
            title="Verdicts on each test set, and pooled",
            notes="Verdict of a against b (and median(a) - median(b)) on each test set and on "
            "all their cases pooled. flips: two sets give different decisive verdicts "
            "(better, worse, equivalent); an inconclusive set is not a flip.",
        )
    paths += write_table(
        stats.summary,
        out / "summary",
        title="Final-stage summary",
        notes="Median and quartiles over repetitions of complete runs.",
    )
    for metric, pairs in stats.pairwise.items():
        if not pairs.empty:
            paths += write_table(
                pairs,
                out / f"pairwise_{metric}",
                title=f"Pairwise comparisons of {metric}",
                notes=_NOTES,
            )
        if stats.matrix[metric].empty:
            continue  # no method has a complete run
        paths += write_table(
            stats.matrix[metric],
            out / f"matrix_{metric}",
            index=True,
            title=f"Significance matrix of {metric}",
            notes="Cell (row a, column b): Holm-corrected p and A12(a, b). " + _NOTES,
        )
    if not stats.batch.empty:
        paths += write_table(
            stats.batch,
            out / "batch_vs_progressive",
            title="Progressive versus batch administration",
            notes=_NOTES.replace("A12(a, b)", "A12(progressive, batch)"),
        )
    return paths


def campaign_margin(campaign_dir: str | Path) -> float:
    """The ``equivalence_margin`` recorded in ``campaign.json`` (the default when absent)."""
    path = Path(campaign_dir) / "campaign.json"
    if not path.exists():
        return DEFAULT_MARGIN
    settings = json.loads(path.read_text(encoding="utf-8")).get("campaign", {})
    return float(settings.get("equivalence_margin", DEFAULT_MARGIN))


def write_claims(campaign_dir: str | Path, results: pd.DataFrame) -> list[Path]:
    """``stats/claims.*`` when the campaign asks for the paper's claims (``claims = "paper"``)."""
    root = Path(campaign_dir)
    path = root / "campaign.json"
    campaign = json.loads(path.read_text(encoding="utf-8")) if path.exists() else {}
    if campaign.get("campaign", {}).get("claims") != "paper":
        return []
    from currigen.experiments._claims import claims_table, paper_claims

    state_path = root / "campaign_state.json"
    state = json.loads(state_path.read_text(encoding="utf-8")) if state_path.exists() else {}
    comparisons = pd.read_csv(root / "comparisons.csv", keep_default_na=False)
    for column in ("diff", "ci_low", "ci_high"):
        if column in comparisons:
            comparisons[column] = pd.to_numeric(comparisons[column], errors="coerce")
    claims = paper_claims(campaign, state, results, comparisons, margin=campaign_margin(root))
    return write_table(
        claims_table(claims),
        root / "stats" / "claims",
        title="The paper's claims",
        notes="holds / fails / not shown by our runs; untested: a method the claim needs did "
        "not run (needs says what it takes). See currigen/experiments/_claims.py.",
    )


def analyse_campaign(campaign_dir: str | Path, *, figures: bool = True) -> CampaignStats:
    """Write ``results.csv|parquet``, ``stats/`` and (optionally) ``figures/`` of a campaign."""
    root = Path(campaign_dir)
    results = write_results(root)
    order = method_order(root) or list(dict.fromkeys(results["method"]))
    stats = campaign_statistics(results, order, margin=campaign_margin(root))
    write_statistics(root, stats)
    write_claims(root, results)
    if figures and not results.empty:
        from currigen.experiments._figures import campaign_figures

        campaign_figures(root, results, stats, order)
    return stats
