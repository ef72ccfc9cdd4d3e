"""The worker plugin of the local clusters :class:`app.eval.cluster.Cluster` starts (a module of its
own: importing ``distributed`` takes a second, which a serial run does not pay)."""

from __future__ import annotations

import signal

from distributed.diagnostics.plugin import WorkerPlugin


class IgnoreCtrlC(WorkerPlugin):
    """The worker process ignores SIGINT: a terminal's Ctrl-C reaches the whole process group, and
    it is the command's own process that stops the run, keeps what finished and closes the cluster."""

    def setup(self, worker) -> None:
        signal.signal(signal.SIGINT, signal.SIG_IGN)
