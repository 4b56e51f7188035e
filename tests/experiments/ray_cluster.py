"""A real two-node Ray cluster on this machine, for the cluster tests (and the README recipe).

Each node is a ``ray start --block`` process in a session of its own, with its own temporary
directory and its own free ports, so it never meets another cluster on a shared machine and
``os.killpg`` of its process group stops exactly that node (raylet, workers, agents) and
nothing else; ``ray stop`` would stop every Ray process of the machine.
"""

from __future__ import annotations

import contextlib
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

# Ray's own processes that carry a ``ray::`` title without running a task.
_NOT_TASKS = {"IDLE", "DashboardAgent", "RuntimeEnvAgent"}

# Waits that are generous on a loaded 2-core machine but still bound the test.
_NODE_TIMEOUT_S = 90.0


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _node_ports() -> list[str]:
    flags = ("--node-manager-port", "--object-manager-port", "--runtime-env-agent-port",
             "--dashboard-agent-grpc-port", "--dashboard-agent-listen-port",
             "--metrics-export-port")  # fmt: skip
    return [arg for flag in flags for arg in (flag, str(free_port()))]


class LocalRayCluster:
    """A head node and any number of worker nodes, each with ``cpus`` CPUs.

    Attributes:
        address: ``127.0.0.1:PORT`` of the head's GCS, what ``--address`` takes.
    """

    def __init__(self, *, head_cpus: int = 1) -> None:
        # Short: Ray's unix sockets live under it, and socket paths are limited to 107 bytes.
        self.root = Path(tempfile.mkdtemp(prefix="crg-ray-", dir="/tmp"))
        self.address = f"127.0.0.1:{free_port()}"
        self._nodes: dict[str, subprocess.Popen] = {}
        self._ray = str(Path(sys.executable).with_name("ray"))
        self._start("head", head_cpus, [
            "--head", "--port", self.address.split(":")[1], "--include-dashboard", "false",
            "--dashboard-host", "127.0.0.1", "--dashboard-port", str(free_port()),
        ])  # fmt: skip
        self.wait_for_nodes(1)

    def _start(self, name: str, cpus: int, extra: list[str]) -> None:
        log = open(self.root / f"{name}.log", "w")  # noqa: SIM115 (kept open for the node)
        self._nodes[name] = subprocess.Popen(
            [
                self._ray,
                "start",
                "--block",
                "--node-ip-address",
                "127.0.0.1",
                "--num-cpus",
                str(cpus),
                "--temp-dir",
                str(self.root / name),
                "--object-store-memory",
                str(100 * 1024 * 1024),
                "--disable-usage-stats",
                *_node_ports(),
                *extra,
            ],  # fmt: skip
            stdout=log,
            stderr=subprocess.STDOUT,
            start_new_session=True,
        )

    def add_node(self, name: str, *, cpus: int = 1) -> None:
        """Starts a worker node with its own temporary directory and a resource ``name``."""
        self._start(name, cpus, ["--address", self.address, "--resources", f'{{"{name}": 1}}'])
        self.wait_for_nodes(len(self._nodes))

    def wait_for_nodes(self, n: int) -> None:
        """Blocks until ``n`` nodes are alive (asked from a separate driver process)."""
        script = (
            "import sys, time, ray\n"
            f"ray.init(address={self.address!r}, log_to_driver=False)\n"
            f"deadline = time.time() + {_NODE_TIMEOUT_S}\n"
            f"while sum(x['Alive'] for x in ray.nodes()) < {n}:\n"
            "    if time.time() > deadline: sys.exit('nodes did not come up')\n"
            "    time.sleep(0.5)\n"
        )
        deadline = time.time() + _NODE_TIMEOUT_S
        while True:
            proc = subprocess.run([sys.executable, "-c", script], capture_output=True,
                                  text=True, timeout=_NODE_TIMEOUT_S + 30)  # fmt: skip
            if proc.returncode == 0:
                return
            if time.time() > deadline:  # the head may still be starting its GCS
                raise RuntimeError(f"ray cluster at {self.address} not ready:\n{self.logs()}")
            time.sleep(1.0)

    def _session(self, name: str) -> list[int]:
        """Every process of node ``name``: those of the session ``ray start`` began. Ray may
        put a worker in a process group of its own, so a signal to the node's group alone
        can miss the very worker that runs a job."""
        session = self._nodes[name].pid
        pids = []
        for entry in Path("/proc").iterdir():
            if not entry.name.isdigit():
                continue
            try:
                if os.getsid(int(entry.name)) == session:
                    pids.append(int(entry.name))
            except OSError:
                continue  # the process ended while we looked
        return pids

    def _signal_all(self, name: str, sig: signal.Signals) -> None:
        for pid in self._session(name):
            with contextlib.suppress(ProcessLookupError):
                os.kill(pid, sig)

    def running_tasks(self, name: str) -> list[str]:
        """The tasks node ``name``'s workers run now, by the process title Ray gives a busy
        worker (``ray::FUNCTION``; an idle one is ``ray::IDLE``)."""
        tasks = []
        for pid in self._session(name):
            try:
                title = Path(f"/proc/{pid}/cmdline").read_bytes().split(b"\0")[0]
            except OSError:
                continue  # the process ended while we looked
            task = title.decode(errors="replace").strip().removeprefix("ray::")
            if title.startswith(b"ray::") and task not in _NOT_TASKS:
                tasks.append(task)
        return tasks

    @contextlib.contextmanager
    def frozen(self, name: str):
        """Stops every process of node ``name`` (SIGSTOP) while the block runs, so what the
        block sees of it (its tasks, their files) cannot change before the block acts."""
        self._signal_all(name, signal.SIGSTOP)
        try:
            yield
        finally:
            if name in self._nodes:  # not killed in the block
                self._signal_all(name, signal.SIGCONT)

    def kill_node(self, name: str) -> None:
        """SIGKILLs every process of node ``name``: a node dying without warning."""
        self._signal_all(name, signal.SIGKILL)
        proc = self._nodes.pop(name)
        with contextlib.suppress(ProcessLookupError):
            os.killpg(proc.pid, signal.SIGKILL)
        proc.wait(timeout=30)

    def logs(self) -> str:
        return "\n".join(
            f"--- {p.name}\n{p.read_text(errors='replace')[-3000:]}"
            for p in sorted(self.root.glob("*.log"))
        )

    def shutdown(self) -> None:
        """Kills every node started here and removes the temporary directory."""
        for name in list(self._nodes):
            self.kill_node(name)
        shutil.rmtree(self.root, ignore_errors=True)
