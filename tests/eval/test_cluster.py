"""Batch runs on a real Dask cluster on loopback: the same records as serially, whether on a local
cluster of 2 worker processes, one of them killed mid-run, a cluster started with the ``dask``
command line, or a run stopped by Ctrl-C and resumed; and bad input refused with nothing changed.

Records are compared byte for byte (``episodes.jsonl`` is written in the run's order at the end);
a record holds no timing (the wall and CPU seconds are in ``times.jsonl``, which is what differs).
"""

from __future__ import annotations

import json
import os
import signal
import socket
import subprocess
import sys
import threading
import time
from pathlib import Path

import dask
import numpy as np
import pytest
from distributed import Client, LocalCluster

from app.cli import main
from app.eval.cluster import Cluster
from app.sim.heldout import heldout_frames, heldout_tasks, render_heldout

ROOT = Path(__file__).resolve().parents[2]
N = "20"
BENCH = ["bench", "--n", N, "--seed", "11", "--controller", "paper", "--no-progress"]
ENV = {**os.environ, "PYTHONPATH": str(ROOT), "PYTHONUNBUFFERED": "1"}


def _lines(out: Path) -> list[str]:
    return (out / "episodes.jsonl").read_text().splitlines()


def _controllers_but_time(out: Path) -> dict:
    s = json.loads((out / "summary.json").read_text())["controllers"]
    return {c: {k: v for k, v in m.items() if k != "wall_s"} for c, m in s.items()}


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _wait_lines(path: Path, k: int, proc=None, timeout_s: float = 120) -> int:
    end = time.monotonic() + timeout_s
    while time.monotonic() < end:
        n = len(path.read_text().splitlines()) if path.is_file() else 0
        if n >= k or (proc is not None and proc.poll() is not None):
            return n
        time.sleep(0.02)
    raise AssertionError(f"{path}: fewer than {k} lines after {timeout_s} s")


def _busy_worker_pid(client: Client, pids: dict[str, int], timeout_s: float = 30) -> int:
    """The process id of a worker that is running a task now."""
    end = time.monotonic() + timeout_s
    while time.monotonic() < end:
        busy = [w for w, keys in client.processing().items() if keys and w in pids]
        if busy:
            return pids[busy[0]]
        time.sleep(0.01)
    raise AssertionError(f"no worker was running a task within {timeout_s} s")


@pytest.fixture(scope="module")
def serial(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("serial") / "run"
    assert main([*BENCH, "--workers", "1", "--out", str(out)]) == 0
    assert len(_lines(out)) == int(N)
    return out


@pytest.fixture
def local_cluster():
    """A LocalCluster of 2 worker processes on 127.0.0.1, closed (its processes ended) afterwards."""
    with dask.config.set({"distributed.worker.multiprocessing-method": "fork"}):
        cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                               dashboard_address="127.0.0.1:0", worker_dashboard_address="127.0.0.1:0")
    try:
        yield cluster
    finally:
        cluster.close()


def test_local_cluster_gives_the_serial_records(serial, tmp_path):
    out = tmp_path / "w2"
    assert main([*BENCH, "--workers", "2", "--out", str(out)]) == 0
    assert _lines(out) == _lines(serial)
    assert _controllers_but_time(out) == _controllers_but_time(serial)
    times = [json.loads(t) for t in (out / "times.jsonl").read_text().splitlines()]
    assert [(t["controller"], t["episodes"], t["workers"]) for t in times] == [("paper", int(N), "2")]


def test_a_worker_killed_mid_run_loses_and_repeats_nothing(serial, tmp_path, local_cluster):
    out = tmp_path / "killed"
    client = Client(local_cluster)
    pids = client.run(os.getpid)  # worker address → its process id
    rc: list[int] = []
    t = threading.Thread(target=lambda: rc.append(main([*BENCH, "--scheduler", local_cluster.scheduler_address,
                                                         "--out", str(out)])))
    t.start()
    at_kill = _wait_lines(out / "episodes.jsonl", 3)
    victim = _busy_worker_pid(client, pids)
    os.kill(victim, signal.SIGKILL)  # with a task of the run on it
    t.join(300)
    assert rc == [0] and at_kill < int(N)  # killed with episodes still to run
    assert victim not in client.run(os.getpid).values()  # that process is gone (the nanny made a new one)
    assert _lines(out) == _lines(serial)  # all 20, none twice, the same records
    client.close()


def _ctrl_c_default() -> None:
    """In the child: Ctrl-C as a terminal's foreground job gets it. A test run started in the
    background of a non-interactive shell inherits SIGINT ignored, and Python then never raises
    KeyboardInterrupt, so the command would run to the end."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def test_interrupted_run_resumes_to_the_same_records(serial, tmp_path):
    out = tmp_path / "stopped"
    proc = subprocess.Popen([sys.executable, "-m", "app.cli", *BENCH, "--workers", "2", "--out", str(out)],
                            cwd=ROOT, env=ENV, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            start_new_session=True, preexec_fn=_ctrl_c_default)
    try:
        kept = _wait_lines(out / "episodes.jsonl", 4, proc)
        os.killpg(proc.pid, signal.SIGINT)  # Ctrl-C, as a terminal sends it: to the workers too
        _, err = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    done = _lines(out)
    assert proc.returncode == 130, f"rc {proc.returncode}, {kept} kept at Ctrl-C, {len(done)} at the end: {err}"
    assert kept <= len(done) < int(N)
    assert f"stopped: {len(done)} of {N} episodes are kept" in err and f"--resume {out}" in err
    assert "Traceback" not in err  # the workers leave Ctrl-C to the command's process
    assert set(done) <= set(_lines(serial)) and not (out / "summary.json").exists()
    assert main([*BENCH, "--workers", "2", "--resume", str(out)]) == 0
    assert _lines(out) == _lines(serial)
    assert _controllers_but_time(out) == _controllers_but_time(serial)
    times = [json.loads(t) for t in (out / "times.jsonl").read_text().splitlines()]
    assert sum(t["episodes"] for t in times) == int(N) and len(times) == 2  # two sessions, none run twice


def test_faults_sweep_cut_short_resumes_to_the_same_rows(tmp_path):
    """faults-sweep on the same path: a run killed mid-write (its last line cut short), resumed."""
    argv = ["faults-sweep", "--n", "3", "--seed", "4", "--levels", "dropout=0.2;jitter_px=2"]
    whole, cut = tmp_path / "whole", tmp_path / "cut"
    assert main([*argv, "--workers", "1", "--out", str(whole)]) == 0
    cut.mkdir()
    (cut / "run.json").write_bytes((whole / "run.json").read_bytes())
    lines = _lines(whole)
    (cut / "episodes.jsonl").write_text("\n".join(lines[:4]) + "\n" + lines[4][:25])  # killed mid-line
    assert main([*argv, "--workers", "2", "--resume", str(cut)]) == 0
    assert _lines(cut) == lines
    rows = [{k: v for k, v in r.items() if k != "wall_s"} for r in json.loads((cut / "sweep.json").read_text())]
    assert rows == [{k: v for k, v in r.items() if k != "wall_s"} for r in json.loads((whole / "sweep.json").read_text())]


def test_dask_command_line_cluster(serial, tmp_path):
    port = _free_port()
    address = f"tcp://127.0.0.1:{port}"
    dask_cli = [sys.executable, "-m", "dask"]
    procs = [subprocess.Popen([*dask_cli, "scheduler", "--host", "127.0.0.1", "--port", str(port), "--no-dashboard",
                               "--dashboard-address", "127.0.0.1:0"],
                              cwd=ROOT, env=ENV, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)]
    try:
        procs += [subprocess.Popen([*dask_cli, "worker", address, "--host", "127.0.0.1", "--nthreads", "1",
                                    "--no-nanny", "--no-dashboard",
                                    "--dashboard-address", "127.0.0.1:0"], cwd=ROOT, env=ENV,
                                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL) for _ in range(2)]
        with Client(address, timeout=60) as client:
            client.wait_for_workers(2, timeout=120)
        out = tmp_path / "cli"
        env = os.environ.get("DASK_SCHEDULER_ADDRESS")
        os.environ["DASK_SCHEDULER_ADDRESS"] = address  # the standard variable, as --scheduler
        try:
            assert main([*BENCH, "--out", str(out)]) == 0
        finally:
            os.environ.pop("DASK_SCHEDULER_ADDRESS") if env is None else os.environ.update(DASK_SCHEDULER_ADDRESS=env)
        assert _lines(out) == _lines(serial)
        times = json.loads((out / "times.jsonl").read_text().splitlines()[0])
        assert times["workers"] == f"2 on {address}"
    finally:
        for p in reversed(procs):
            p.terminate()
        for p in procs:
            try:
                p.wait(30)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()


def test_renders_on_the_cluster_equal_serial_ones(tmp_path, local_cluster):
    """dataset and the held-out renders of seg-eval / feat-eval: each frame a task, the same bytes."""
    address = local_cluster.scheduler_address
    argv = ["dataset", "--n", "4", "--seed", "3", "--imgsz", "96"]
    assert main([*argv, "--workers", "1", "--out", str(tmp_path / "serial")]) == 0
    assert main([*argv, "--scheduler", address, "--out", str(tmp_path / "cluster")]) == 0
    files = sorted(p.relative_to(tmp_path / "serial") for p in (tmp_path / "serial").rglob("*")
                   if p.is_file() and p.name != "data.yaml")  # data.yaml names its own folder
    assert len([f for f in files if f.suffix == ".jpg"]) == 4
    assert all((tmp_path / "serial" / f).read_bytes() == (tmp_path / "cluster" / f).read_bytes() for f in files)
    before = {f: (tmp_path / "serial" / f).read_bytes() for f in files}
    assert main(["dataset", "--n", "2", "--seed", "4", "--workers", "1", "--out", str(tmp_path / "serial")]) == 2
    assert {f: (tmp_path / "serial" / f).read_bytes() for f in files} == before  # another set is refused there
    tasks = heldout_tasks(3, 5, phase="overlap")
    with Cluster(scheduler=address) as cluster:
        got = list(cluster.map_ordered(render_heldout, tasks))
    want = list(heldout_frames(3, 5, phase="overlap"))
    assert [g.seed for g in got] == [w.seed for w in want] == [t.seed for t in tasks]
    for g, w in zip(got, want, strict=True):
        assert np.array_equal(g.frame.image, w.frame.image)
        assert all(np.array_equal(g.frame.masks[k], w.frame.masks[k]) for k in w.frame.masks)


def test_dashboard_address_printed_when_bokeh_is_there(capsys):
    pytest.importorskip("bokeh")
    with Cluster(workers=2) as cluster:
        link = cluster.client.dashboard_link
    assert link.startswith("http://127.0.0.1:")  # on loopback, as every server of a local cluster
    assert capsys.readouterr().out.splitlines() == [f"Dask dashboard: {link}"]


def _snapshot(d: Path) -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in sorted(d.iterdir())}


def test_unreachable_scheduler_fails_fast_naming_it(tmp_path, capsys):
    address = f"tcp://127.0.0.1:{_free_port()}"
    t0 = time.monotonic()
    assert main([*BENCH, "--scheduler", address, "--out", str(tmp_path / "never")]) == 2
    assert time.monotonic() - t0 < 10
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and address in err and "--scheduler" in err
    assert not (tmp_path / "never").exists()  # nothing made


def test_a_cluster_without_workers_is_refused(tmp_path, capsys):
    with LocalCluster(n_workers=0, processes=True, host="127.0.0.1", dashboard_address="127.0.0.1:0") as cluster:
        t0 = time.monotonic()
        assert main([*BENCH, "--scheduler", cluster.scheduler_address, "--out", str(tmp_path / "never")]) == 2
        assert time.monotonic() - t0 < 10
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "has no workers" in err and cluster.scheduler_address in err
    assert not (tmp_path / "never").exists()


def test_resume_refuses_other_settings_and_nothing_is_overwritten(tmp_path, capsys):
    out = tmp_path / "run"
    small = ["bench", "--n", "3", "--seed", "2", "--controller", "eyels+", "--workers", "1", "--no-progress"]
    assert main([*small, "--out", str(out)]) == 0
    (out / "summary.json").rename(tmp_path / "summary.json")  # as if stopped before the summary
    before = _snapshot(out)
    for change, flag in ((["--controller", "paper"], "--controller"), (["--perception", "classical"], "--perception"),
                         (["--max-steps", "99"], "--max-steps"), (["--auto-light"], "--auto-light"),
                         (["--faults", "dropout=0.1"], "--faults"), (["--split", "test"], "--split"),
                         (["--seed", "3"], "--seed"), (["--n", "4"], "--n")):
        capsys.readouterr()
        argv = [*small, "--resume", str(out), *change]
        assert main(argv) == 2, change
        err = capsys.readouterr().err
        assert f"--resume: {flag} is " in err and str(out) in err, err
        assert _snapshot(out) == before
    assert main([*small, "--out", str(out)]) == 2  # a new run into a run's folder
    assert "already holds" in capsys.readouterr().err and _snapshot(out) == before
    assert main([*small, "--resume", str(tmp_path / "nothing")]) == 2
    assert "holds no run to resume" in capsys.readouterr().err
    (tmp_path / "summary.json").rename(out / "summary.json")
    assert main([*small, "--resume", str(out)]) == 2  # finished: nothing to resume, nothing rewritten
    assert "finished already" in capsys.readouterr().err
