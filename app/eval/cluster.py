"""Where the batch commands run their tasks: a Dask distributed cluster, local or given, or this process.

One code path: every batch command (bench, faults-sweep, bench-perception, the held-out renders of
seg-eval / feat-eval, dataset) maps a module-level function over its tasks with :meth:`Cluster.map`.

- ``--workers N`` (N ≥ 2) starts a ``distributed.LocalCluster`` of N single-threaded worker processes
  on 127.0.0.1 for the command's lifetime;
- ``--scheduler tcp://HOST:PORT`` (or ``$DASK_SCHEDULER_ADDRESS``) uses a cluster already running
  (``dask scheduler`` / ``dask worker``, docs/cluster.md); ``--workers`` is then the cluster's;
- ``--workers 1`` without a scheduler runs the same function in this process, one task after another.

Results come back as tasks finish. A task whose worker dies is rerun on another one by the scheduler
(up to ``distributed.scheduler.allowed-failures`` times); each Dask task (one task of the command's,
or a batch of consecutive ones) is keyed by its first index and yielded once, so each index is
yielded exactly once. Heavy state (segmentation weights, the renderer's textures and views) lives in
per-process caches (``functools.lru_cache`` in :mod:`app.perception.image_pipeline` and
:func:`app.sim.render.cached_renderer`): a worker process loads it once and keeps it for all its
tasks.
"""

from __future__ import annotations

import argparse
import importlib.util
import logging
import os
import sys
import uuid
from collections.abc import Callable, Iterator, Sequence
from typing import Any

from app.errors import UserError

SCHEDULER_ENV = "DASK_SCHEDULER_ADDRESS"
CONNECT_TIMEOUT_S = 5  # an unreachable scheduler is refused within this (the target: under 10 s)
TASK_RETRIES = 2  # reruns of a task that raised (a worker's death is rescheduled apart from these)
QUEUED_PER_WORKER = 4  # tasks submitted ahead per worker thread: enough to keep each busy, few in memory


# The local clusters' Dask settings. Workers are forked on Linux: they start in half a second with
# this process's modules already imported (spawned ones take 3-5 s here to import numpy, cv2,
# pydantic, app again); elsewhere Dask's default (spawn). A worker runs its task in a thread beside
# its event loop, and each wake of the loop takes the GIL from the task: on cores shared with other
# work every such hand-over can wait for the OS, so the loop wakes less often here (its health
# tick each second, not each 20 ms; the system monitor each 5 s, not 0.5 s; no statistical
# profiler, which samples each 10 ms), and the tasks' own wall time comes nearer a plain process's.
LOCAL_CONFIG = {
    **({"distributed.worker.multiprocessing-method": "fork"} if sys.platform == "linux" else {}),
    "distributed.worker.profile.enabled": False,
    "distributed.admin.tick.interval": "1s",
    "distributed.admin.system-monitor.interval": "5s",
}


def add_cluster_args(p: argparse.ArgumentParser, workers_default: int = 2) -> None:
    """``--workers`` and ``--scheduler``, as every batch command takes them."""
    p.add_argument("--workers", type=int, default=workers_default, help="worker processes of a local Dask "
                   f"cluster on 127.0.0.1 (default {workers_default}; 1: run here, serially)")
    p.add_argument("--scheduler", metavar="tcp://HOST:PORT", help="run on this running Dask cluster instead "
                   f"(default ${SCHEDULER_ENV} when set; see docs/cluster.md)")


def check_workers(workers: int) -> None:
    if workers <= 0:
        raise UserError(f"--workers: {workers} must be at least 1")


def has_dashboard() -> bool:
    """Whether Dask's dashboard can be served (bokeh, the ``[dashboard]`` extra, is installed)."""
    return importlib.util.find_spec("bokeh") is not None


class Cluster:
    """A context manager: ``with Cluster(workers, scheduler) as c: for i, out in c.map(fn, tasks): ...``."""

    def __init__(self, workers: int = 2, scheduler: str | None = None) -> None:
        check_workers(workers)
        self.address = scheduler or os.environ.get(SCHEDULER_ENV) or None
        self.workers = workers
        self._local = None
        self._config = None  # the dask.config.set of LOCAL_CONFIG while a local cluster runs
        self.client = None

    @property
    def serial(self) -> bool:
        return self.client is None

    def __enter__(self) -> Cluster:
        if self.address is None and self.workers == 1:
            return self
        from distributed import Client, LocalCluster

        if self.address is not None:
            try:
                self.client = Client(self.address, timeout=CONNECT_TIMEOUT_S)
            except (OSError, TimeoutError, ValueError, TypeError) as e:
                why = (str(e).strip().splitlines() or [type(e).__name__])[0][:120]
                raise UserError(f"--scheduler: cannot reach a Dask scheduler at {self.address} ({why})") from None
            try:
                self._check_given_workers()
            except BaseException:
                self.client.close()
                raise
            self.workers = max(1, self._threads())
        else:
            import dask

            # Set for the cluster's lifetime, so that a worker restarted after a death gets it too.
            self._config = dask.config.set(LOCAL_CONFIG)
            try:
                # Every server on loopback: the scheduler's and the workers' HTTP servers (the
                # dashboard's, when bokeh is there) too, each on a free port.
                self._local = LocalCluster(n_workers=self.workers, threads_per_worker=1, processes=True,
                                           host="127.0.0.1", silence_logs=logging.ERROR,
                                           dashboard_address="127.0.0.1:0", worker_dashboard_address="127.0.0.1:0")
            except BaseException:
                self._config.__exit__(None, None, None)
                raise
            self.client = Client(self._local)
            # Ctrl-C in a terminal goes to the whole process group, these workers too: they leave it to
            # this process, which keeps what finished and closes the cluster (no traceback per worker).
            # Not on a given cluster: its workers are someone's `dask worker`, stopped by Ctrl-C there.
            from app.eval.worker_plugin import IgnoreCtrlC

            self.client.register_plugin(IgnoreCtrlC(), name="eyels-ignore-ctrl-c")
        if has_dashboard() and self.client.dashboard_link:
            print(f"Dask dashboard: {self.client.dashboard_link}", flush=True)
        return self

    def __exit__(self, *exc) -> None:
        if self.client is not None:
            self.client.close()
        if self._local is not None:
            self._local.close()
        if self._config is not None:
            self._config.__exit__(None, None, None)
        self.client = self._local = self._config = None

    def _check_given_workers(self) -> None:
        """A given cluster has workers, and they run this process's code (the same commit, as
        ``code_version`` tells it), or the records would not be this checkout's."""
        from app.eval.code_version import code_version

        try:
            self.client.wait_for_workers(1, timeout=CONNECT_TIMEOUT_S)
        except TimeoutError:
            raise UserError(f"--scheduler: the cluster at {self.address} has no workers (start them with "
                            f"`dask worker {self.address}`, docs/cluster.md)") from None
        here = code_version()
        try:
            theirs = self.client.run(code_version)
        except Exception as e:  # noqa: BLE001 - whatever a worker raised: it cannot import or run app
            why = (str(e).strip().splitlines() or [""])[0][:120]
            raise UserError(f"--scheduler: the workers at {self.address} cannot run eyels tasks ({type(e).__name__}: "
                            f"{why}; start them in this checkout's environment, docs/cluster.md)") from None
        odd = next(((w, v) for w, v in sorted(theirs.items()) if v != here), None)
        if odd is not None:
            raise UserError(f"--scheduler: worker {odd[0]} runs code {odd[1]}, this process {here} (start every "
                            "worker from the same commit, docs/cluster.md)")

    def _threads(self) -> int:
        return sum(w.get("nthreads", 1) for w in self.client.scheduler_info()["workers"].values())

    def describe(self) -> str:
        """What ran the tasks, for a run's meta: a worker count, and the scheduler when one was given."""
        return f"{self.workers}" + (f" on {self.address}" if self.address else "")

    def map(self, fn: Callable[[Any], Any], tasks: Sequence[Any], batch: int = 1) -> Iterator[tuple[int, Any]]:
        """``(index, fn(tasks[index]))`` for every task, in the order they finish, each index once.

        ``batch``: how many consecutive tasks one Dask task runs (their results come back together).
        Dask spends a few milliseconds of the scheduler's, the worker's and this process's time on
        each task; for work of some tens of milliseconds (an oracle episode) a batch of them keeps
        that a small share."""
        if self.serial:
            for i, task in enumerate(tasks):
                yield i, fn(task)
            return
        from distributed import as_completed

        prefix = f"{getattr(fn, '__name__', 'task')}-{uuid.uuid4().hex[:8]}"
        pending: dict[str, tuple[int, Any]] = {}  # key → (first index, future) of the batches not yet yielded
        starts = iter(range(0, len(tasks), max(1, batch)))

        def submit_next():
            start = next(starts, None)
            if start is None:
                return None
            chunk = list(tasks[start:start + max(1, batch)])
            fut = self.client.submit(_run_batch, fn, chunk, key=f"{prefix}-{start}", retries=TASK_RETRIES, pure=False)
            pending[fut.key] = (start, fut)
            return fut

        ac = as_completed([f for f in (submit_next() for _ in range(QUEUED_PER_WORKER * self.workers)) if f])
        try:
            for fut in ac:
                start, _ = pending.pop(fut.key)
                outs = fut.result()
                fut.release()
                nxt = submit_next()
                if nxt is not None:
                    ac.add(nxt)
                yield from enumerate(outs, start)
        finally:  # stopped early (Ctrl-C, an error): cancel what is still queued or running
            if pending:
                self.client.cancel([f for _, f in pending.values()])

    def map_ordered(self, fn: Callable[[Any], Any], tasks: Sequence[Any]) -> Iterator[Any]:
        """``fn(task)`` for every task, in the tasks' order (results that finish early wait their turn)."""
        waiting: dict[int, Any] = {}
        want = 0
        for i, out in self.map(fn, tasks):
            waiting[i] = out
            while want in waiting:
                yield waiting.pop(want)
                want += 1


def _run_batch(fn: Callable[[Any], Any], tasks: list[Any]) -> list[Any]:
    """One Dask task: ``fn`` over consecutive tasks, in a worker."""
    return [fn(t) for t in tasks]
