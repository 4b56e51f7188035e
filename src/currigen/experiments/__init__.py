"""Experiment campaigns: many runs from one TOML file, then tidy results, statistics, figures.

A campaign file (``campaigns/paper.toml``) names the compared methods, the repetitions and their
seeds, the stage budget, the test arenas and the batch variant of RQ2. ``run_campaign`` expands it
into run directories ``DIR/runs/<method>/rep_<k>[_batch]/``, runs them on an executor (``local``
process pool, ``ray`` or ``serial``), and resumes where it stopped. ``analyse_campaign`` turns the
run directories into ``results.csv|parquet``, ``stats/`` (Mann-Whitney U, Vargha-Delaney A12,
Holm) and ``figures/``.

Figures load matplotlib, so they are not imported here: use ``currigen.experiments.figures``
(campaign figures) and ``currigen.experiments.run_figures`` (per-run views).
"""

from currigen.experiments._analysis import (
    CampaignStats,
    analyse_campaign,
    campaign_statistics,
    write_statistics,
)
from currigen.experiments._campaign import (
    BatchSpec,
    Campaign,
    CampaignError,
    CampaignSettings,
    MethodSpec,
    load_campaign,
    parse_campaign,
)
from currigen.experiments._executors import EXECUTORS, make_executor
from currigen.experiments._jobs import JobResult, RunJob, execute_job, run_status
from currigen.experiments._runner import CampaignOutcome, plan_jobs, run_campaign
from currigen.experiments._stats import a12_magnitude, holm, pairwise, vargha_delaney_a12
from currigen.experiments._tidy import METRICS, final_rows, tidy_results, write_results

__all__ = [
    "EXECUTORS",
    "METRICS",
    "BatchSpec",
    "Campaign",
    "CampaignError",
    "CampaignOutcome",
    "CampaignSettings",
    "CampaignStats",
    "JobResult",
    "MethodSpec",
    "RunJob",
    "a12_magnitude",
    "analyse_campaign",
    "campaign_statistics",
    "execute_job",
    "final_rows",
    "holm",
    "load_campaign",
    "make_executor",
    "pairwise",
    "parse_campaign",
    "plan_jobs",
    "run_campaign",
    "run_status",
    "tidy_results",
    "vargha_delaney_a12",
    "write_results",
    "write_statistics",
]
