"""The previous release, run side by side with this one (``currigen bench --full-run``).

A speed-up is only worth its number if the old figure comes from the same machine, at the same
time. So instead of keeping the old code path inside the package, the benchmark measures the
old code itself: it exports ``BASELINE_REV`` (the commit before the issue-12 speed-ups) from the
git checkout the package runs from, or takes a source tree given with ``--baseline PATH``, and
runs both versions in fresh subprocesses, interleaved (new, old, new, old, ...), so a burst of
load on a shared machine hits both alike. Both versions time the same function,
``time_full_run`` of the bench's ``_measure`` module (``currigen.bench`` before the navigation
plug-in held it), and must end with the same best fitness.
"""

from __future__ import annotations

import io
import json
import os
import shutil
import statistics
import subprocess
import sys
import tarfile
import tempfile
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

from currigen.domains.navigation.bench._environment import repo_root

#: main before the issue-12 speed-ups: the "today" of the issue's 49-60 s figure.
BASELINE_REV = "4d5b0f9"


class BaselineError(RuntimeError):
    """The previous release could not be found or exported."""


@dataclass(frozen=True)
class Version:
    """Code to time: a label and the source folder to put first on ``PYTHONPATH`` (None for
    the installed package)."""

    label: str
    src: Path | None


def _cache_dir() -> Path:
    base = os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache"
    return Path(base) / "currigen"


def baseline_source(spec: str) -> Version:
    """The baseline to time: ``"auto"`` (``BASELINE_REV`` from this git checkout), a git
    revision ``rev:REV``, or a path to a source tree (its ``src/`` or the folder holding the
    ``currigen`` package).

    Raises:
        BaselineError: nothing usable was found; the message says what to pass instead.
    """
    if spec == "auto" or spec.startswith("rev:"):
        rev = BASELINE_REV if spec == "auto" else spec[4:]
        return Version(f"previous ({rev})", _export_revision(rev))
    path = Path(spec).expanduser().resolve()
    for candidate in (path / "src", path):
        if (candidate / "currigen" / "__init__.py").is_file():
            return Version(f"baseline ({path})", candidate)
    raise BaselineError(
        f"--baseline {spec}: no currigen package under {path} or {path / 'src'}; give a "
        "source checkout of the release to compare with (e.g. git worktree add DIR REV)"
    )


def _export_revision(rev: str) -> Path:
    """``src/`` of ``rev`` exported once into the user cache (its numba cache lives there)."""
    root = repo_root()
    if root is None:
        raise BaselineError(
            "this currigen is not installed from a git checkout, so the previous release "
            "cannot be exported; pass --baseline PATH (a source tree of it) or --baseline none"
        )
    dest = _cache_dir() / f"baseline-{rev}"
    if (dest / "src" / "currigen" / "__init__.py").is_file():
        return dest / "src"
    try:
        archive = subprocess.run(
            ["git", "-C", str(root), "archive", "--format=tar", rev, "src"],
            capture_output=True,
            check=True,
        ).stdout
    except (OSError, subprocess.CalledProcessError) as error:
        raise BaselineError(
            f"cannot export revision {rev} from {root} ({error}); pass --baseline PATH or "
            "--baseline none"
        ) from None
    dest.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(dir=dest.parent, prefix=f".baseline-{rev}-"))
    with tarfile.open(fileobj=io.BytesIO(archive)) as tar:
        tar.extractall(tmp, filter="data")
    if dest.exists():
        shutil.rmtree(dest)
    tmp.rename(dest)  # another bench may race us; the loser's copy is equally good
    return dest / "src"


# Runs in the subprocess; uses only functions both versions have.
_FULL_RUN = """
import json, sys, time
try:
    from currigen.domains.navigation.bench._measure import BenchConfig, time_full_run
except ImportError:  # a version from before the navigation plug-in held the bench
    from currigen.bench._measure import BenchConfig, time_full_run
evals, seed = int(sys.argv[1]), int(sys.argv[2])
time_full_run(BenchConfig(stage_evals=100, seed=seed))  # JIT: compile or load the disk cache
cpu = time.process_time()
out = time_full_run(BenchConfig(stage_evals=evals, seed=seed))
out["cpu_seconds"] = time.process_time() - cpu
print(json.dumps(out))
"""


def _run(version: Version, evals: int, seed: int) -> dict:
    env = dict(os.environ)
    if version.src is not None:
        env["PYTHONPATH"] = os.pathsep.join([str(version.src), env.get("PYTHONPATH", "")])
    proc = subprocess.run(
        [sys.executable, "-c", _FULL_RUN, str(evals), str(seed)],
        capture_output=True,
        text=True,
        env=env,
    )
    if proc.returncode != 0:
        raise RuntimeError(f"{version.label}: full run failed:\n{proc.stderr[-2000:]}")
    return json.loads(proc.stdout.strip().splitlines()[-1])


def compare_full_runs(
    versions: Sequence[Version],
    *,
    evals: int,
    seed: int,
    repeats: int,
    log: Callable[[str], None] = lambda _: None,
) -> dict:
    """Times a full run of every version ``repeats`` times, interleaved; medians and ratios.

    Returns:
        ``{"versions": [{"label", "seconds" (median), "cpu_seconds" (median), "runs": [...]}],
        "speedup": old median / new median (first version is new), "identical": bool}``.
    """
    runs: dict[str, list[dict]] = {v.label: [] for v in versions}
    for r in range(repeats):
        for v in versions:
            log(f"full run {r + 1}/{repeats}: {v.label}")
            runs[v.label].append(_run(v, evals, seed))
    summary = []
    for v in versions:
        rs = runs[v.label]
        summary.append(
            {
                "label": v.label,
                "seconds": statistics.median(x["seconds"] for x in rs),
                "cpu_seconds": statistics.median(x["cpu_seconds"] for x in rs),
                "runs": rs,
            }
        )
    finals = {x["final_best_fitness"] for rs in runs.values() for x in rs}
    out = {"versions": summary, "identical": len(finals) == 1}
    if len(summary) > 1:
        out["speedup"] = summary[1]["seconds"] / summary[0]["seconds"]
        out["cpu_speedup"] = summary[1]["cpu_seconds"] / summary[0]["cpu_seconds"]
    return out


def _time_cli_run(version: Version, args: Sequence[str]) -> dict:
    env = dict(os.environ)
    if version.src is not None:
        env["PYTHONPATH"] = os.pathsep.join([str(version.src), env.get("PYTHONPATH", "")])
    with tempfile.TemporaryDirectory(prefix="currigen-bench-") as tmp:
        out = Path(tmp) / "run"
        cmd = [
            sys.executable,
            "-c",
            "from currigen.cli.main import main; main()",
            "run",
            *args,
            "--out",
            str(out),
            "--quiet",
            "--no-report",
        ]
        before = os.times()
        t0 = time.perf_counter()
        proc = subprocess.run(cmd, capture_output=True, text=True, env=env)
        seconds = time.perf_counter() - t0
        after = os.times()
        if proc.returncode != 0:
            raise RuntimeError(f"{version.label}: currigen run failed:\n{proc.stderr[-2000:]}")
        summary = json.loads((out / "summary.json").read_text())
    metrics = [s["metrics"] for s in summary["stages"]]
    return {
        "seconds": seconds,
        "cpu_seconds": (after.children_user + after.children_system)
        - (before.children_user + before.children_system),
        "f_test": [m["f_test"] for m in metrics],
        "f_train": [m["f_train"] for m in metrics],
    }


def compare_cli_runs(
    versions: Sequence[Version],
    *,
    teacher: str,
    seeds: Sequence[int],
    log: Callable[[str], None] = lambda _: None,
) -> dict:
    """Times ``currigen run --teacher TEACHER --seed S`` for every seed and version, interleaved.

    The runs write no report (``--no-report``); the per-stage test assessment is included.

    Returns:
        ``{"teacher", "seeds", "versions": [{"label", "seconds" (median over seeds),
        "cpu_seconds", "runs"}], "speedup", "identical"}`` (identical: the same train and test
        fitness after every stage, seed by seed).
    """
    runs: dict[str, list[dict]] = {v.label: [] for v in versions}
    for seed in seeds:
        for v in versions:
            log(f"currigen run --teacher {teacher} --seed {seed}: {v.label}")
            runs[v.label].append(_time_cli_run(v, ["--teacher", teacher, "--seed", str(seed)]))
    summary = [
        {
            "label": v.label,
            "seconds": statistics.median(x["seconds"] for x in runs[v.label]),
            "cpu_seconds": statistics.median(x["cpu_seconds"] for x in runs[v.label]),
            "runs": runs[v.label],
        }
        for v in versions
    ]
    per_seed = list(zip(*(runs[v.label] for v in versions), strict=True))
    identical = all(
        all((r["f_train"], r["f_test"]) == (rs[0]["f_train"], rs[0]["f_test"]) for r in rs)
        for rs in per_seed
    )
    out = {"teacher": teacher, "seeds": list(seeds), "versions": summary, "identical": identical}
    if len(summary) > 1:
        out["speedup"] = summary[1]["seconds"] / summary[0]["seconds"]
    return out
