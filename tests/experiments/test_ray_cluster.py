"""The smoke campaign on a real two-node Ray cluster: same numbers as local, and a node may die.

The cluster is started with ``ray start`` (a head node and a second node, each with its own
temporary directory, resources and free ports; see ``ray_cluster.py``), and the campaign
connects to it with ``--address`` as a user would. Halfway through, the second node is killed
with SIGKILL while it runs a job: the executor must submit that job again, the job must resume
its run directory on the surviving node, and every number must still equal the local run's.
"""

from __future__ import annotations

import logging
import threading
import time
from pathlib import Path

import pandas as pd
import pytest

from currigen.experiments import load_campaign, run_campaign, tidy_results
from currigen.experiments._jobs import run_status

pytestmark = [pytest.mark.ray, pytest.mark.slow, pytest.mark.timeout(600)]

SMOKE = Path(__file__).resolve().parents[2] / "campaigns" / "smoke.toml"


@pytest.fixture
def cluster():
    pytest.importorskip("ray", reason="ray is an optional extra: pip install 'currigen[ray]'")
    from ray_cluster import LocalRayCluster

    c = LocalRayCluster(head_cpus=1)
    try:
        c.add_node("second_node", cpus=1)
        yield c
    finally:
        c.shutdown()


def _runs_in_progress(out: Path) -> list[Path]:
    runs = out / "runs"
    if not runs.exists():
        return []
    return [d for d in runs.glob("*/rep_*") if d.is_dir() and run_status(d) != "complete"]


def _kill_mid_job(cluster, out: Path, killed: threading.Event, stop):
    # Kill the second node while it is certainly mid-job: frozen, one of its workers still
    # titled with the job function, and two runs unfinished (each node has one CPU, so the
    # second node's run is one of them and has not written its summary). Unfrozen, a short
    # run could end between the look and the kill, and its result would reach the driver.
    while not stop.is_set():
        busy = _runs_in_progress(out)
        if len(busy) >= 2 and any(list(d.glob("stages/*/metrics.json")) for d in busy):
            with cluster.frozen("second_node"):
                if "execute_job" in cluster.running_tasks("second_node") and (
                    len(_runs_in_progress(out)) >= 2
                ):
                    cluster.kill_node("second_node")
                    killed.set()
                    return
        time.sleep(0.2)


def test_smoke_campaign_on_a_two_node_cluster_survives_a_node_kill_with_local_numbers(
    cluster, tmp_path, caplog
):
    # Every picture drawn, as a run outside a campaign does: the smoke runs are so short that
    # without them a run can end between the watcher's look and its kill.
    smoke = load_campaign(SMOKE)
    campaign = smoke.model_copy(update={"defaults": {**smoke.defaults, "pictures": "all"}})
    local = run_campaign(campaign, tmp_path / "local", workers=2, executor="local",
                         progress=False, analyse=False)  # fmt: skip
    assert not local.failed, local.results

    killed, stop = threading.Event(), threading.Event()
    out = tmp_path / "cluster"
    watcher = threading.Thread(target=_kill_mid_job,
                               args=(cluster, out, killed, stop), daemon=True)  # fmt: skip
    watcher.start()
    try:
        with caplog.at_level(logging.WARNING, logger="currigen.experiments._executors"):
            on_cluster = run_campaign(campaign, out, executor="ray", address=cluster.address,
                                      progress=False, analyse=False)  # fmt: skip
    finally:
        stop.set()
        watcher.join(timeout=30)
    assert killed.is_set(), "the second node was never seen running a job"
    assert not on_cluster.failed, {k: r.error for k, r in on_cluster.results.items()}
    retries = [r for r in caplog.records if "submitting it again" in r.getMessage()]
    assert retries, "the job on the killed node was not submitted again"
    assert "NodeDiedError" in retries[0].getMessage() or "Worker" in retries[0].getMessage()

    drop = ["wall_time_s"]
    local_rows = tidy_results(tmp_path / "local").drop(columns=drop)
    cluster_rows = tidy_results(out).drop(columns=drop)
    assert len(cluster_rows) == len(local_rows) > 0

    pd.testing.assert_frame_equal(local_rows, cluster_rows)
