"""s_v: the archive member chosen on a selection bag, recorded beside s* and switchable."""

from __future__ import annotations

import json
import shutil

import numpy as np
import pytest
from click.testing import CliRunner
from toy_number_domain import number_plugin

from currigen.cli.main import cli
from currigen.curriculum import RunConfig, resume_run, run_curriculum
from currigen.curriculum._seeding import selection_seed, teacher_seed, validation_seed
from currigen.curriculum._selection import BEST_VALIDATED, SELECTION_SIZE, selection_bag
from currigen.domains import make_plugin
from currigen.domains.navigation import NavigationDomain
from currigen.domains.navigation.arena import load_builtin


def _config(**kw) -> RunConfig:
    return RunConfig(teacher="random", stages=2, evaluations=150, seed=4, pictures="sent", **kw)


def _run(out, config):
    return run_curriculum(config, out, plugin=make_plugin("navigation", config.test_cases))


@pytest.fixture(scope="module")
def train_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("sv") / "run"
    return out, _run(out, _config())


def test_every_stage_records_s_v_on_its_bag_and_on_the_test_arenas(train_run):
    out, summary = train_run
    for stage in summary.stages:
        m = stage.metrics
        assert m.f_val is not None and m.f_val_test is not None
        # s_v is an archive member, so the archive's best on test is at least as good.
        assert m.archive_best_test <= m.f_val_test
        metrics = json.loads((out / f"stages/stage_{stage.stage:02d}/metrics.json").read_text())
        assert metrics["f_val_test"] == m.f_val_test and metrics["f_val"] == m.f_val
    assert (out / BEST_VALIDATED).is_file()
    assert json.loads((out / "config.json").read_text())["select"] == "train"


def test_select_validation_writes_s_v_to_best_json_and_changes_no_number(train_run, tmp_path):
    out, summary = train_run
    other = _run(tmp_path / "run", _config(select="validation"))
    assert (tmp_path / "run/best.json").read_bytes() == (
        tmp_path / f"run/{BEST_VALIDATED}"
    ).read_bytes()
    assert (tmp_path / f"run/{BEST_VALIDATED}").read_bytes() == (out / BEST_VALIDATED).read_bytes()
    assert [s.metrics for s in other.stages] == [s.metrics for s in summary.stages]


def test_resume_select_switches_a_complete_run_and_back_to_the_same_s_star(train_run, tmp_path):
    out, _ = train_run
    copy = tmp_path / "copy"
    shutil.copytree(out, copy)
    s_star = (copy / "best.json").read_bytes()
    runner = CliRunner()
    result = runner.invoke(cli, ["resume", str(copy), "--select", "validation"])
    assert result.exit_code == 0, result.output
    assert (copy / "best.json").read_bytes() == (copy / BEST_VALIDATED).read_bytes()
    for name in ("config.json", "summary.json"):
        data = json.loads((copy / name).read_text())
        assert (data if name == "config.json" else data["config"])["select"] == "validation"
    result = runner.invoke(cli, ["resume", str(copy), "--select", "train"])
    assert result.exit_code == 0, result.output
    assert (copy / "best.json").read_bytes() == s_star
    assert resume_run(copy).status == "complete"


def test_the_selection_bag_is_its_own_stream_disjoint_from_every_other_bag_and_the_test_set():
    domain = NavigationDomain()
    test = {a.grid for a in load_builtin("test")}
    for seed in range(40):
        bag = selection_bag(domain, seed=selection_seed(seed), n=SELECTION_SIZE)
        assert len(bag) == SELECTION_SIZE
        grids = {a.grid for a in bag}
        # The procedural teacher draws its bag from its teacher seed (teachers/procedural.py);
        # modality v from another stream of the run seed.
        stream = np.random.SeedSequence(teacher_seed(seed), spawn_key=(0x5A1,))
        teachers = domain.validation_cases(seed=int(stream.generate_state(1)[0]), n=24)
        v_bag = domain.validation_cases(seed=validation_seed(seed), n=12)
        assert not grids & {a.grid for a in teachers}
        assert not grids & {a.grid for a in v_bag}
        assert not grids & test


def test_the_selection_bag_drops_a_case_of_the_validation_bag():
    domain = NavigationDomain()
    bag = selection_bag(domain, seed=11, n=6)
    assert selection_bag(domain, seed=11, n=6, exclude=bag[:2]) == bag[2:]


def test_a_domain_that_draws_no_cases_records_no_s_v_and_refuses_select_validation(tmp_path):
    config = RunConfig(teacher="random", domain="number", stages=2, evaluations=40, seed=3)
    summary = run_curriculum(config, tmp_path / "a", plugin=number_plugin())
    assert summary.stages[-1].metrics.f_val_test is None
    assert not (tmp_path / "a" / BEST_VALIDATED).exists()
    with pytest.raises(ValueError, match="select = 'validation' needs a domain"):
        run_curriculum(
            config.model_copy(update={"select": "validation"}),
            tmp_path / "b",
            plugin=number_plugin(),
        )
