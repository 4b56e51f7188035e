"""Executors that run campaign jobs: in-process, a local process pool, or a ray cluster.

All three expose the same tiny interface, ``submit(fn, *args) -> concurrent.futures.Future`` and
``shutdown()``, so the runner schedules, waits and records in one way whatever runs the jobs.
A job's result depends only on its own seed, never on which worker ran it or when, so every
executor produces the same run directories.

On a cluster a node can die with a run half done. The ray executor then submits the job again
(up to ``max_retries`` times); the job resumes its run directory from the last finished stage,
and since a resumed run is identical to an uninterrupted one, so are the campaign's numbers.
"""

from __future__ import annotations

import concurrent.futures as cf
import logging
import multiprocessing
import os
import signal
import sys
import threading
from collections.abc import Callable
from typing import Any, Protocol

log = logging.getLogger(__name__)

EXECUTORS = ("local", "ray", "serial")


class Executor(Protocol):
    """What the runner needs from an executor."""

    workers: int

    def submit(self, fn: Callable[..., Any], *args: Any) -> cf.Future:
        """Schedule ``fn(*args)`` and return a future of its result."""

    def shutdown(self) -> None:
        """Release workers; pending jobs are cancelled."""

    def abort(self) -> None:
        """Stop now (Ctrl-C): running jobs are interrupted, pending ones cancelled. A run
        keeps its finished stages, so the same campaign command resumes it."""


class SerialExecutor:
    """Runs each job at once in this process (for debugging with pdb, and for tiny campaigns)."""

    workers = 1

    def submit(self, fn: Callable[..., Any], *args: Any) -> cf.Future:
        future: cf.Future = cf.Future()
        try:
            future.set_result(fn(*args))
        except Exception as error:  # the runner records it like any other failure
            future.set_exception(error)
        # A KeyboardInterrupt is not a failed run: it stops the campaign (run_campaign).
        return future

    def shutdown(self) -> None:
        pass

    def abort(self) -> None:
        pass


def _interruptible(fn: Callable[..., Any], *args: Any) -> Any:
    """Run ``fn`` in a pool worker with Ctrl-C on (a run stops between two writes), and off
    again while the worker waits for its next job."""
    signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        return fn(*args)
    finally:
        signal.signal(signal.SIGINT, signal.SIG_IGN)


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
        # The pool spawns its workers inside submit. A worker spawned while SIGINT is ignored
        # inherits that, so a Ctrl-C that reaches it while it is still starting up cannot print
        # a traceback from its bootstrap; the job turns SIGINT back on (_interruptible).
        if threading.current_thread() is not threading.main_thread():
            return self._pool.submit(_interruptible, fn, *args)
        previous = signal.signal(signal.SIGINT, signal.SIG_IGN)
        try:
            return self._pool.submit(_interruptible, fn, *args)
        finally:
            signal.signal(signal.SIGINT, previous)

    def shutdown(self) -> None:
        self._pool.shutdown(wait=True, cancel_futures=True)

    def abort(self, grace_s: float = 10.0) -> None:
        """Interrupt the workers as Ctrl-C in a terminal would (SIGINT: a run stops between
        two writes and keeps its finished stages), then end any that is still there after
        ``grace_s`` seconds. A SIGINT sent to this process alone never reaches them."""
        import signal
        import time

        processes = list((self._pool._processes or {}).values())  # no public accessor
        self._pool.shutdown(wait=False, cancel_futures=True)
        for process in processes:
            if process.is_alive() and process.pid is not None:
                try:
                    os.kill(process.pid, signal.SIGINT)
                except OSError:
                    continue
        deadline = time.monotonic() + grace_s
        for process in processes:
            process.join(max(0.0, deadline - time.monotonic()))
            if process.is_alive():
                process.terminate()


class RayExecutor:
    """Ray tasks, one CPU each, on a cluster at ``address`` or on a local instance.

    Args:
        workers: CPUs of the local instance started when ``address`` is None (ignored when
            connecting to a cluster, whose size decides the parallelism).
        address: Ray cluster address (``"auto"``, ``"HOST:PORT"`` of the head's GCS,
            ``"ray://host:10001"``), or None for a new local instance.
        max_retries: Times a job is submitted again after ray lost it (its worker process or
            node died). An exception raised by the job itself is never retried.

    Attributes:
        retried: ``(job description, error)`` of every resubmission, in order.
    """

    def __init__(self, workers: int, address: str | None = None, max_retries: int = 3) -> None:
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
        self.max_retries = max_retries
        self.retried: list[tuple[str, str]] = []
        self._remotes: dict[Callable[..., Any], Any] = {}

    def submit(self, fn: Callable[..., Any], *args: Any) -> cf.Future:
        outer: cf.Future = cf.Future()
        self._launch(outer, fn, args, attempt=1)
        return outer

    def _launch(self, outer: cf.Future, fn: Callable[..., Any], args: tuple, attempt: int):
        remote = self._remotes.get(fn)
        if remote is None:
            # Ray's own retries stay off: ours say what happened and count the attempts.
            remote = self._remotes[fn] = self._ray.remote(num_cpus=1, max_retries=0)(fn)
        inner = remote.remote(*args).future()

        def settle(done: cf.Future) -> None:
            error = done.exception()
            if error is None:
                outer.set_result(done.result())
            elif self._lost(error) and attempt <= self.max_retries:
                what = _describe(args)
                reason = f"{type(error).__name__}: {str(error).splitlines()[0]}"
                self.retried.append((what, reason))
                log.warning(
                    "ray lost %s (%s); submitting it again, attempt %d of %d",
                    what,
                    reason,
                    attempt + 1,
                    self.max_retries + 1,
                )
                self._launch(outer, fn, args, attempt + 1)
            else:
                outer.set_exception(error)

        inner.add_done_callback(settle)

    def _lost(self, error: BaseException) -> bool:
        """True for a system failure (dead worker or node, lost object), false for an error
        of the job itself or a cancellation."""
        exc = self._ray.exceptions
        if isinstance(error, exc.RayTaskError | exc.TaskCancelledError):
            return False
        return isinstance(error, exc.RayError)

    def shutdown(self) -> None:
        if self._owns_instance:
            self._ray.shutdown()

    def abort(self) -> None:
        self.shutdown()  # ray cancels the tasks of an instance it shuts down


def _describe(args: tuple) -> str:
    key = getattr(args[0], "key", None) if args else None
    return f"run {key}" if key else "a job"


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
