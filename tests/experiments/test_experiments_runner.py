import json

import pandas as pd
from experiments_helpers import SYNTHETIC, make_campaign, run_synthetic

from currigen.experiments import RunJob, execute_job, run_status, tidy_results


def _state(out):
    return json.loads((out / "campaign_state.json").read_text())["runs"]


def test_campaign_writes_one_run_directory_per_method_and_repetition(tmp_path):
    outcome = run_synthetic(make_campaign(reps=2), tmp_path, analyse=False)
    assert not outcome.failed
    for method in ("expert", "random"):
        for rep in ("rep_01", "rep_02", "rep_01_batch", "rep_02_batch"):
            assert run_status(tmp_path / "runs" / method / rep) == "complete"
    assert all(r["status"] == "complete" for r in _state(tmp_path).values())


def test_batch_run_trains_once_on_all_cases_of_its_progressive_run(tmp_path):
    run_synthetic(make_campaign(reps=1, stages=3, evaluations=100), tmp_path, analyse=False)
    prog = json.loads((tmp_path / "runs/expert/rep_01/summary.json").read_text())
    batch = json.loads((tmp_path / "runs/expert/rep_01_batch/summary.json").read_text())
    assert batch["config"]["administration"] == "batch"
    assert batch["config"]["batch_evaluations"] == 200  # equal episodes: 100 * (3 + 1) / 2
    assert batch["config"]["teacher"].startswith("file:")
    lines = (tmp_path / "runs/expert/rep_01_batch.curriculum.txt").read_text().splitlines()
    assert [ln.split()[1] for ln in lines[1:]] == [s["case"] for s in prog["stages"]]
    assert _state(tmp_path)["expert/rep_01_batch"]["batch_budget"] == 200


def test_rerunning_a_finished_campaign_skips_every_run(tmp_path):
    campaign = make_campaign(reps=1)
    run_synthetic(campaign, tmp_path, analyse=False)
    summary = tmp_path / "runs/expert/rep_01/summary.json"
    before = summary.stat().st_mtime_ns
    again = run_synthetic(campaign, tmp_path, analyse=False)
    assert {r.status for r in again.results.values()} == {"skipped"}
    assert summary.stat().st_mtime_ns == before


def test_a_failed_run_is_recorded_and_the_others_go_on(tmp_path):
    campaign = make_campaign(reps=2, overrides={"random": {"synthetic_error": "boom"}})
    outcome = run_synthetic(campaign, tmp_path, analyse=False)
    assert sorted(outcome.failed) == [
        "random/rep_01",
        "random/rep_01_batch",
        "random/rep_02",
        "random/rep_02_batch",
    ]
    state = _state(tmp_path)
    assert "RuntimeError: boom" in state["random/rep_01"]["error"]
    assert "progressive run random/rep_01 failed" in state["random/rep_01_batch"]["error"]
    assert state["expert/rep_02_batch"]["status"] == "complete"
    assert set(tidy_results(tmp_path)["method"]) == {"expert"}


def test_an_interrupted_run_is_resumed_and_ends_identical_to_an_uninterrupted_one(tmp_path):
    broken = make_campaign(
        reps=1, methods=("expert",), batch=None, overrides={"expert": {"synthetic_fail_at": 2}}
    )
    first = run_synthetic(broken, tmp_path / "a", analyse=False)
    assert first.failed == ["expert/rep_01"]
    assert run_status(tmp_path / "a/runs/expert/rep_01") == "running"
    second = run_synthetic(broken, tmp_path / "a", analyse=False)  # resume_run finishes it
    assert not second.failed
    run_synthetic(
        make_campaign(reps=1, methods=("expert",), batch=None), tmp_path / "b", analyse=False
    )
    a, b = (
        json.loads((tmp_path / p / "runs/expert/rep_01/summary.json").read_text()) for p in "ab"
    )
    assert a["stages"] == b["stages"]


def test_local_process_pool_gives_the_same_results_as_serial(tmp_path):
    campaign = make_campaign(reps=2, stages=2)
    run_synthetic(campaign, tmp_path / "serial", analyse=False)
    run_synthetic(campaign, tmp_path / "pool", executor="local", workers=2, analyse=False)
    cols = lambda f: f.drop(columns=["wall_time_s"])  # noqa: E731
    pd.testing.assert_frame_equal(
        cols(tidy_results(tmp_path / "serial")), cols(tidy_results(tmp_path / "pool"))
    )


def test_execute_job_never_raises_and_sets_single_thread_numba(tmp_path):
    import numba

    job = RunJob(
        "m/rep_01",
        "m",
        "progressive",
        1,
        3,
        str(tmp_path / "r"),
        {"teacher": "expert", "stages": 1, "synthetic_error": "nope"},
    )
    before = numba.get_num_threads()
    try:
        result = execute_job(job, SYNTHETIC, True)
        assert result.status == "failed" and "nope" in result.error
        assert numba.get_num_threads() == 1
    finally:
        numba.set_num_threads(before)
    missing = execute_job(job, "currigen.no_such_backend")
    assert missing.status == "failed" and "ModuleNotFoundError" in missing.error
