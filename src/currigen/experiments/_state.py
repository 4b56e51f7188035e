"""``campaign_state.json``: the status, error and wall time of every run of a campaign.

Only the driver process writes it, atomically, after every change, so it can be read at any
time (e.g. by ``currigen report``) and survives an interrupted campaign.
"""

from __future__ import annotations

import datetime as dt
import json
import os
from pathlib import Path

from currigen.experiments._campaign import Campaign
from currigen.experiments._jobs import RunJob


def write_json(path: Path, data: object) -> None:
    tmp = path.with_suffix(".tmp")
    tmp.write_text(json.dumps(data, indent=2, default=str), encoding="utf-8")
    tmp.replace(path)  # atomic, so a reader never sees half a file


class CampaignState:
    """``campaign_state.json``: one record per run, rewritten after every change."""

    def __init__(self, out_dir: Path, campaign: Campaign, skipped: dict[str, str]) -> None:
        self.path = out_dir / "campaign_state.json"
        old = json.loads(self.path.read_text(encoding="utf-8")) if self.path.exists() else {}
        self.data = {
            "campaign": campaign.campaign.name,
            "runs": old.get("runs", {}),
            "skipped_methods": skipped,
            "batch": {"mode": campaign.batch.evaluations, "evaluations": campaign.batch_budget()},
        }

    def record(
        self, job: RunJob, status: str, error: str | None = None, wall_time_s: float | None = None
    ) -> None:
        rec = self.data["runs"].setdefault(job.key, {})
        rec.update(
            method=job.method,
            variant=job.variant,
            rep=job.rep,
            seed=job.seed,
            path=os.path.relpath(job.out_dir, self.path.parent),
            status=status,
            error=error,
            updated=dt.datetime.now(dt.UTC).isoformat(timespec="seconds"),
        )
        if job.batch_budget is not None:
            rec["batch_budget"] = job.batch_budget
        if wall_time_s is not None:
            rec["wall_time_s"] = round(wall_time_s, 3)
        write_json(self.path, self.data)
