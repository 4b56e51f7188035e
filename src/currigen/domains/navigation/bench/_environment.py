"""What a benchmark ran on: the machine, the library versions and the commit.

Why it is recorded beside the figures: timings from different days can only be compared when
they come from the same machine and the same compiler stack. The committed records showed
why: with no change to the kernel in between, the same code took 189-196 ns per robot-step in
the records of 2026-12-16 and 246-252 ns in those of 2026-12-21, and nothing in those files
could tell whether the machine or a library had changed.
"""

from __future__ import annotations

import os
import platform
import subprocess
from importlib import metadata
from pathlib import Path

#: Distributions whose versions decide what the kernel compiles to and what a run computes.
PACKAGES = ("currigen", "numpy", "numba", "llvmlite", "ribs", "scipy")


def environment() -> dict:
    """JSON-ready facts about this process's machine and software.

    Returns:
        ``{"python", "platform", "cpu", "logical_cpus", "usable_cpus", "numba_threads",
        "packages": {name: version or None}, "commit": {"sha", "dirty"} or None}``.
    """
    import numba

    usable = os.sched_getaffinity(0) if hasattr(os, "sched_getaffinity") else None
    return {
        "python": platform.python_version(),
        "platform": platform.platform(),
        "cpu": cpu_model(),
        "logical_cpus": os.cpu_count(),
        "usable_cpus": len(usable) if usable is not None else os.cpu_count(),
        "numba_threads": numba.get_num_threads(),
        "packages": {name: _version(name) for name in PACKAGES},
        "commit": source_commit(),
    }


def cpu_model(cpuinfo: Path = Path("/proc/cpuinfo")) -> str:
    """The processor's model name (Linux's ``/proc/cpuinfo``), else what ``platform`` says."""
    try:
        for line in cpuinfo.read_text().splitlines():
            key, _, value = line.partition(":")
            if key.strip() == "model name" and value.strip():
                return value.strip()
    except OSError:
        pass
    return platform.processor() or platform.machine() or "unknown"


def repo_root() -> Path | None:
    """The git checkout (or worktree) this package's files sit in, or None outside one."""
    for parent in Path(__file__).resolve().parents:
        if (parent / ".git").exists():  # a folder in a clone, a file in a worktree
            return parent
    return None


def source_commit(root: Path | None = None) -> dict | None:
    """``{"sha", "dirty"}`` of the git checkout currigen runs from, or None outside one.

    ``dirty`` is True when tracked files differ from the commit, so a figure measured on
    uncommitted changes says so.
    """
    root = root or repo_root()
    if root is None or not (root / ".git").exists():
        return None
    try:
        sha = _git(root, "rev-parse", "HEAD")
        dirty = bool(_git(root, "status", "--porcelain", "--untracked-files=no"))
    except (OSError, subprocess.CalledProcessError):
        return None
    return {"sha": sha, "dirty": dirty}


def _git(root: Path, *args: str) -> str:
    proc = subprocess.run(
        ["git", "-C", str(root), *args], capture_output=True, text=True, check=True, timeout=30
    )
    return proc.stdout.strip()


def _version(name: str) -> str | None:
    try:
        return metadata.version(name)
    except metadata.PackageNotFoundError:
        return None
