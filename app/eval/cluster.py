"""Where the batch commands run their tasks: a Dask distributed cluster, local or given, or this process.

One code path: every batch command (bench, faults-sweep, bench-perception, the held-out renders of
seg-eval / feat-eval, dataset) maps a module-level function over its tasks with :meth:`Cluster.map`.

- ``--workers N`` (N ≥ 2) starts a ``distributed.LocalCluster`` of N single-threaded worker processes
  on 127.0.0.1 for the command's lifetime;
- ``--scheduler tcp://HOST:PORT`` (or ``$DASK_SCHEDULER_ADDRESS``) uses a cluster already running
  (``dask scheduler`` / ``dask worker``, docs/cluster.md); ``--workers`` is then the cluster's;
- ``--workers 1`` without a scheduler runs the same function in this process, one task after another.

Results come back as tasks finish. A task whose worker dies is rerun on another one by the scheduler
(up to ``distributed.scheduler.allowed-failures`` times); tasks are keyed by their index, so each
index is yielded exactly once. Heavy state (segmentation weights, the renderer's textures and views)
lives in per-process caches (``functools.lru_cache`` in :mod:`app.perception.image_pipeline` and
:func:`app.sim.render.randomized_renderer`): a worker process loads it once and keeps it for all its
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
            self.workers = max(1, self._threads())
        else:
            import dask

            # Forked workers start in half a second with this process's modules already imported
            # (spawned ones take 3-5 s here: a re-import of numpy, cv2, pydantic, app), as the pool
            # before did; elsewhere Dask's default (spawn).
            method = {"distributed.worker.multiprocessing-method": "fork"} if sys.platform == "linux" else {}
            with dask.config.set(method):
                # Every server on loopback: the scheduler's and the workers' HTTP servers (the
                # dashboard's, when bokeh is there) too, each on a free port.
                self._local = LocalCluster(n_workers=self.workers, threads_per_worker=1, processes=True,
                                           host="127.0.0.1", silence_logs=logging.ERROR,
                                           dashboard_address="127.0.0.1:0", worker_dashboard_address="127.0.0.1:0")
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
        self.client = self._local = None

    def _threads(self) -> int:
        return sum(w.get("nthreads", 1) for w in self.client.scheduler_info()["workers"].values())

    def describe(self) -> str:
        """What ran the tasks, for a run's meta: a worker count, and the scheduler when one was given."""
        return f"{self.workers}" + (f" on {self.address}" if self.address else "")

    def map(self, fn: Callable[[Any], Any], tasks: Sequence[Any]) -> Iterator[tuple[int, Any]]:
        """``(index, fn(tasks[index]))`` for every task, in the order they finish, each index once."""
        if self.serial:
            for i, task in enumerate(tasks):
                yield i, fn(task)
            return
        from distributed import as_completed

        prefix = f"{getattr(fn, '__name__', 'task')}-{uuid.uuid4().hex[:8]}"
        pending: dict[str, tuple[int, Any]] = {}  # key → (index, future) of the tasks not yet yielded
        todo = iter(enumerate(tasks))

        def submit_next():
            nxt = next(todo, None)
            if nxt is None:
                return None
            fut = self.client.submit(fn, nxt[1], key=f"{prefix}-{nxt[0]}", retries=TASK_RETRIES, pure=False)
            pending[fut.key] = (nxt[0], fut)
            return fut

        ac = as_completed([f for f in (submit_next() for _ in range(QUEUED_PER_WORKER * self.workers)) if f])
        try:
            for fut in ac:
                i, _ = pending.pop(fut.key)
                out = fut.result()
                fut.release()
                nxt = submit_next()
                if nxt is not None:
                    ac.add(nxt)
                yield i, out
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
