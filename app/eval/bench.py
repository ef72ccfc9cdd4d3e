"""The batch benchmark: the paper's simulation study, repeated for one or more controllers.

Episode seeds are derived from the bench seed (recorded per episode), so every controller runs
the very same scenarios; episodes are spread over worker processes.
"""

from __future__ import annotations

import json
import os
import time
from multiprocessing import get_context
from pathlib import Path

import numpy as np
from tqdm import tqdm

from app.control.base import CONTROLLERS
from app.errors import UserError
from app.eval.episode import run_episode
from app.eval.faults import FaultConfig
from app.perception.pipeline import PERCEPTIONS

SPLITS = ("dev", "test")
# Test-split seeds come from their own stream and lie at or above 2**32: the dev stream draws below
# 2**31 and training manifests' scenario seeds are 32-bit (app.sim.dataset.scenario_seed), so no
# test episode is ever a dev episode or a training scene, by construction.
TEST_STREAM = 0x7E57
TEST_SEED_BASE = 2**32


def episode_seeds(bench_seed: int, n: int, split: str = "dev") -> list[int]:
    """Per-episode scenario seeds, a pure function of the bench seed and the split.

    "dev" is the stream every traced rule and the README's pool came from; "test" is a disjoint
    stream that no rule may be traced on (issue 33): rules are judged there."""
    if split == "dev":
        return [int(s) for s in np.random.default_rng(bench_seed).integers(0, 2**31 - 1, n)]
    if split == "test":
        rng = np.random.default_rng(np.random.SeedSequence([TEST_STREAM, bench_seed]))
        return [TEST_SEED_BASE + int(s) for s in rng.integers(0, 2**31 - 1, n)]
    raise UserError(f"--split: unknown {split!r} (allowed: {', '.join(SPLITS)})")


def _job(args: tuple) -> tuple[int, dict, float]:
    """One episode in a worker: its index, its record and the CPU seconds it took (process time)."""
    index, seed, controller, perception, max_steps, faults, auto_light = args
    t0 = time.process_time()
    record = run_episode(seed, controller, perception, max_steps=max_steps, faults=faults,
                         auto_light=auto_light).record
    return index, record, time.process_time() - t0


def parse_episode_seeds(text: str) -> list[int]:
    """``--episodes``: comma-separated episode seeds, each a whole number ≥ 0, none twice."""
    seeds: list[int] = []
    for item in (t.strip() for t in text.split(",")):
        if not item.isdigit():
            raise UserError(f"--episodes: {item!r} is not an episode seed (allowed: whole numbers >= 0, comma-separated)")
        if int(item) in seeds:
            raise UserError(f"--episodes: {item} is given twice")
        seeds.append(int(item))
    return seeds


def check_args(n: int, controllers: list[str], perception: str, workers: int) -> None:
    if n <= 0:
        raise UserError(f"--n: {n} must be a positive number of episodes")
    for c in controllers:
        if c not in CONTROLLERS:
            raise UserError(f"--controller: unknown {c!r} (allowed: {', '.join(CONTROLLERS)})")
    if perception not in PERCEPTIONS:
        raise UserError(f"--perception: unknown {perception!r} (allowed: {', '.join(PERCEPTIONS)})")
    if workers <= 0:
        raise UserError(f"--workers: {workers} must be at least 1")


def run_bench(
    n: int,
    bench_seed: int,
    controllers: list[str],
    perception: str = "oracle",
    workers: int = 2,
    max_steps: int = 3000,
    progress: bool = True,
    faults: FaultConfig | None = None,
    auto_light: bool = False,
    cpu_s: dict[str, float] | None = None,
    seeds: list[int] | None = None,
    split: str = "dev",
) -> tuple[list[dict], dict[str, float]]:
    """All episodes (controller-major, seed order) and the wall time per controller in seconds.

    ``cpu_s``, when given, receives the episodes' summed CPU time per controller (seconds of process
    time in the workers, so it does not grow with the load of other programs the way wall time does).
    ``seeds``: these episode seeds instead of the ``n`` the bench seed gives (a rerun of some episodes).
    ``split``: which seed stream the bench seed draws from (:func:`episode_seeds`).
    """
    if seeds is not None:
        n = len(seeds)
    check_args(n, controllers, perception, workers)
    if bench_seed < 0:
        raise UserError(f"--seed: {bench_seed} (allowed: a whole number >= 0)")
    seeds = episode_seeds(bench_seed, n, split) if seeds is None else seeds
    records: list[dict] = []
    wall: dict[str, float] = {}
    ctx = get_context("fork") if hasattr(os, "fork") else get_context()
    for controller in controllers:
        jobs = [(i, s, controller, perception, max_steps, faults, auto_light) for i, s in enumerate(seeds)]
        out: list[dict | None] = [None] * n
        cpu = 0.0
        t0 = time.perf_counter()
        bar = tqdm(total=n, desc=f"bench {controller}", unit="ep", disable=not progress)
        if workers == 1:
            for job in jobs:
                i, rec, dt = _job(job)
                out[i], cpu = rec, cpu + dt
                bar.update()
        else:
            with ctx.Pool(workers) as pool:
                # Chunks of 8 spare the oracle's short episodes the round trips; a few long image
                # episodes need small ones, or one worker gets them all (13 reruns: 8 and 5).
                chunk = max(1, min(8, n // (4 * workers)))
                for i, rec, dt in pool.imap_unordered(_job, jobs, chunksize=chunk):
                    out[i], cpu = rec, cpu + dt
                    bar.update()
        bar.close()
        wall[controller] = time.perf_counter() - t0
        if cpu_s is not None:
            cpu_s[controller] = cpu
        records.extend(r for r in out if r is not None)
    return records, wall


def write_episodes(records: list[dict], path: Path) -> None:
    with path.open("w") as fh:
        for r in records:
            fh.write(json.dumps(r) + "\n")
