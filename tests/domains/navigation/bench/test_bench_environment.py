"""What `currigen bench` records about the machine and software beside its figures."""

from __future__ import annotations

import json
import shutil
import subprocess
from importlib import metadata
from pathlib import Path

import pytest
from click.testing import CliRunner

from currigen.cli.main import cli
from currigen.domains.navigation.bench._environment import (
    PACKAGES,
    cpu_model,
    environment,
    repo_root,
    source_commit,
)
from currigen.domains.navigation.cli.bench import _environment_line


def test_environment_names_the_versions_this_process_imports():
    import numba
    import numpy

    env = environment()
    assert env["packages"]["numpy"] == numpy.__version__
    assert env["packages"]["numba"] == numba.__version__
    assert set(env["packages"]) == set(PACKAGES)
    assert env["packages"]["currigen"] == metadata.version("currigen")
    assert 1 <= env["usable_cpus"] <= env["logical_cpus"]
    assert env["numba_threads"] == numba.get_num_threads()
    json.dumps(env)  # JSON-ready


def test_cpu_model_reads_the_model_name_and_falls_back_without_cpuinfo(tmp_path):
    info = tmp_path / "cpuinfo"
    info.write_text("processor\t: 0\nvendor_id\t: X\nmodel name\t: Test CPU 9000\nflags\t: fpu\n")
    assert cpu_model(info) == "Test CPU 9000"
    assert cpu_model(tmp_path / "missing")  # platform's answer, never empty


def _git(root, *args):
    return subprocess.run(["git", "-C", str(root), *args], check=True, capture_output=True,
                          text=True).stdout.strip()  # fmt: skip


@pytest.mark.skipif(shutil.which("git") is None, reason="git is not installed")
def test_source_commit_gives_the_sha_and_flags_uncommitted_changes(tmp_path):
    _git(tmp_path, "init", "-q")
    (tmp_path / "a.txt").write_text("one")
    _git(tmp_path, "add", "a.txt")
    _git(tmp_path, "-c", "user.name=t", "-c", "user.email=t@t", "commit", "-q", "-m", "one")
    sha = _git(tmp_path, "rev-parse", "HEAD")
    assert source_commit(tmp_path) == {"sha": sha, "dirty": False}
    (tmp_path / "untracked.txt").write_text("not part of the code")
    assert source_commit(tmp_path)["dirty"] is False
    (tmp_path / "a.txt").write_text("two")
    assert source_commit(tmp_path) == {"sha": sha, "dirty": True}


def test_source_commit_is_none_outside_a_checkout(tmp_path):
    assert source_commit(tmp_path) is None


def test_the_table_line_names_machine_versions_and_commit():
    env = {
        "cpu": "Test CPU", "usable_cpus": 2, "numba_threads": 2, "python": "3.11.7",
        "packages": {"numpy": "2.4.6", "numba": "0.68.1", "llvmlite": "0.50.0"},
        "commit": {"sha": "0123456789abcdef", "dirty": True},
    }  # fmt: skip
    line = _environment_line(env)
    assert "Test CPU, 2 usable CPUs" in line
    assert "numba 0.68.1" in line and "llvmlite 0.50.0" in line
    assert "commit 0123456789 with uncommitted changes" in line
    assert "not a git checkout" in _environment_line({**env, "commit": None})


def test_bench_json_carries_the_environment(monkeypatch):
    # The measurements themselves take minutes; this checks only what the command prints.
    import currigen.domains.navigation.bench

    monkeypatch.setattr(
        currigen.domains.navigation.bench,
        "run_benchmarks",
        lambda config, log: {"environment": environment()},
    )
    result = CliRunner().invoke(cli, ["bench", "--json", "--baseline", "none"])
    assert result.exit_code == 0, result.output
    assert json.loads(result.output)["environment"]["packages"]["numba"]


def test_the_bench_finds_the_checkout_it_runs_from():
    # The bench sits four folders below src/; a worktree's .git is a file, a clone's a folder.
    import currigen

    checkout = Path(__file__).resolve().parents[4]
    if Path(currigen.__file__).resolve().parents[2] != checkout:
        pytest.skip("currigen is not imported from this checkout")
    assert repo_root() == checkout
    assert source_commit() is not None
