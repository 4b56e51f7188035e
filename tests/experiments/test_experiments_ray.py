"""The ray executor on a small local instance gives the same run directories as serial."""

import pandas as pd
import pytest
from experiments_helpers import make_campaign, run_synthetic

from currigen.experiments import tidy_results

pytestmark = [pytest.mark.ray, pytest.mark.timeout(120)]


def test_ray_executor_gives_the_same_results_as_serial(tmp_path):
    pytest.importorskip("ray", reason="ray is an optional extra: pip install 'currigen[ray]'")
    campaign = make_campaign(reps=2, stages=2)
    run_synthetic(campaign, tmp_path / "serial", analyse=False)
    outcome = run_synthetic(campaign, tmp_path / "ray", executor="ray", workers=2, analyse=False)
    assert not outcome.failed, outcome.results
    drop = ["wall_time_s"]
    pd.testing.assert_frame_equal(
        tidy_results(tmp_path / "serial").drop(columns=drop),
        tidy_results(tmp_path / "ray").drop(columns=drop),
    )


def test_missing_ray_gives_the_install_hint(monkeypatch):
    import builtins

    from currigen.experiments import make_executor

    real_import = builtins.__import__

    def no_ray(name, *args, **kwargs):
        if name == "ray":
            raise ImportError("No module named 'ray'")
        return real_import(name, *args, **kwargs)

    monkeypatch.setattr(builtins, "__import__", no_ray)
    with pytest.raises(ImportError, match=r'pip install "currigen\[ray\]"'):
        make_executor("ray", workers=1)


def test_address_is_refused_for_non_ray_executors():
    from currigen.experiments import make_executor

    with pytest.raises(ValueError, match="ray executor only"):
        make_executor("local", workers=1, address="auto")
