"""Executors that run campaign jobs: in-process, a local process pool, or a ray cluster.

All three expose the same tiny interface, ``submit(fn, *args) -> concurrent.futures.Future`` and
``shutdown()``, so the runner schedules, waits and records in one way whatever runs the jobs.
A job's result depends only on its own seed, never on which worker ran it or when, so every
executor produces the same run directories.
"""

from __future__ import annotations

import concurrent.futures as cf
import multiprocessing
import os
import sys
from collections.abc import Callable
from typing import Any, Protocol

EXECUTORS = ("local", "ray", "serial")


class Executor(Protocol):
    """What the runner needs from an executor."""

    workers: int

    def submit(self, fn: Callable[..., Any], *args: Any) -> cf.Future:
        """Schedule ``fn(*args)`` and return a future of its result."""

    def shutdown(self) -> None:
        """Release workers; pending jobs are cancelled."""


class SerialExecutor:
    """Runs each job at once in this process (for debugging with pdb, and for tiny campaigns)."""

    workers = 1

    def submit(self, fn: Callable[..., Any], *args: Any) -> cf.Future:
        future: cf.Future = cf.Future()
        try:
            future.set_result(fn(*args))
        except BaseException as error:  # the runner records it like any other failure
            future.set_exception(error)
        return future

    def shutdown(self) -> None:
        pass


class LocalExecutor:
    """A ``ProcessPoolExecutor`` with the spawn start method.

    Spawn rather than fork: numba's threading layer and ray are not fork-safe, and spawned
    workers behave the same on Linux and macOS.

    Args:
        workers: Number of worker processes.
    """

    def __init__(self, workers: int) -> None:
        self.workers = workers
        self._pool = cf.ProcessPoolExecutor(
            max_workers=workers, mp_context=multiprocessing.get_context("spawn")
        )

    def submit(self, fn: Callable[..., Any], *args: Any) -> cf.Future:
        return self._pool.submit(fn, *args)

    def shutdown(self) -> None:
        self._pool.shutdown(wait=True, cancel_futures=True)


class RayExecutor:
    """Ray tasks, one CPU each, on a cluster at ``address`` or on a local instance.

    Args:
        workers: CPUs of the local instance started when ``address`` is None (ignored when
            connecting to a cluster, whose size decides the parallelism).
        address: Ray cluster address (``"auto"``, ``"ray://host:10001"``), or None for a new
            local instance.
    """

    def __init__(self, workers: int, address: str | None = None) -> None:
        try:
            import ray
        except ImportError:
            raise ImportError(
                'the ray executor needs the optional ray extra: pip install "currigen[ray]"'
            ) from None
        self._ray = ray
        self.workers = workers
        self._owns_instance = False
        if not ray.is_initialized():
            if address is None:
                # Workers must import the same code as the driver, also from a source checkout.
                env = {"PYTHONPATH": os.pathsep.join(p for p in sys.path if p)}
                ray.init(
                    num_cpus=workers,
                    include_dashboard=False,
                    log_to_driver=False,
                    runtime_env={"env_vars": env},
                )
            else:
                ray.init(address=address, log_to_driver=False)
            self._owns_instance = True
        self._remotes: dict[Callable[..., Any], Any] = {}

    def submit(self, fn: Callable[..., Any], *args: Any) -> cf.Future:
        remote = self._remotes.get(fn)
        if remote is None:
            remote = self._remotes[fn] = self._ray.remote(num_cpus=1, max_retries=0)(fn)
        return remote.remote(*args).future()

    def shutdown(self) -> None:
        if self._owns_instance:
            self._ray.shutdown()


def make_executor(kind: str, *, workers: int, address: str | None = None) -> Executor:
    """Build an executor by name: ``local``, ``ray`` or ``serial``.

    Raises:
        ValueError: for an unknown name, or ``address`` given to a non-ray executor.
    """
    if kind not in EXECUTORS:
        raise ValueError(f"unknown executor {kind!r}; choose one of {', '.join(EXECUTORS)}")
    if address is not None and kind != "ray":
        raise ValueError(f"--address applies to the ray executor only, not {kind!r}")
    if workers < 1:
        raise ValueError(f"workers must be at least 1, got {workers}")
    if kind == "serial":
        return SerialExecutor()
    if kind == "local":
        return LocalExecutor(workers)
    return RayExecutor(workers, address)
