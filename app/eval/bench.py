"""The batch benchmark: the paper's simulation study, repeated for one or more controllers.

Episode seeds are derived from the bench seed (recorded per episode), so every controller runs
the very same scenarios; each episode is a task on the run's cluster (:mod:`app.eval.cluster`), and
its record goes to the run's folder as soon as it finishes (:mod:`app.eval.run_dir`).
"""

from __future__ import annotations

import json
import os
import time
from collections import Counter
from dataclasses import dataclass
from itertools import groupby
from pathlib import Path

import numpy as np
from tqdm import tqdm

from app.control.base import CONTROLLERS
from app.control.parts import ALL, ordered
from app.control.parts import label as parts_label
from app.errors import UserError
from app.eval.cluster import Cluster, check_workers
from app.eval.episode import run_episode
from app.eval.faults import FaultConfig
from app.eval.perceive import PERCEPTIONS
from app.eval.run_dir import RunDir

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


@dataclass(frozen=True)
class EpisodeTask:
    """One benchmark episode, as a worker runs it."""

    seed: int
    controller: str
    perception: str
    max_steps: int
    faults: FaultConfig
    auto_light: bool
    parts: tuple[str, ...] | None = None  # the parts of "paper" (app.control.parts; None: the perception's)

    @property
    def key(self) -> tuple[str, str, int]:
        return self.controller, self.faults.label(), self.seed


def record_key(record: dict) -> tuple[str, str, int]:
    """What names an episode in a run: its controller, fault level and seed (as :attr:`EpisodeTask.key`)."""
    return record["controller"], record["faults"], int(record["seed"])


def run_task(task: EpisodeTask) -> tuple[dict, float]:
    """One episode in a worker: its record and the CPU seconds it took (process time)."""
    t0 = time.process_time()
    record = run_episode(task.seed, task.controller, task.perception, max_steps=task.max_steps,
                         faults=task.faults, auto_light=task.auto_light, parts=task.parts).record
    return record, time.process_time() - t0


def episode_tasks(seeds: list[int], controllers: list[str], levels: list[FaultConfig], perception: str,
                  max_steps: int, auto_light: bool, parts: frozenset[str] | None = None) -> list[EpisodeTask]:
    """The run's episodes in its order: controller-major, then fault level, then seed."""
    chosen = None if parts is None else tuple(ordered(parts))
    return [EpisodeTask(s, c, perception, max_steps, level, auto_light, chosen)
            for c in controllers for level in levels for s in seeds]


# What decides a run's records, as ``DIR/run.json`` keeps it, and the option that sets each (a resume
# with another value is refused naming it).
SETTING_FLAGS = {"command": "the command", "perception": "--perception", "faults": "--faults",
                 "max_steps": "--max-steps", "auto_light": "--auto-light", "controllers": "--controller",
                 "split": "--split", "seed": "--seed", "n": "--n", "episodes": "--episodes", "parts": "--parts"}


def run_settings(command: str, n: int, seed: int, split: str, episodes: list[int] | None, controllers: list[str],
                 perception: str, max_steps: int, auto_light: bool, levels: list[FaultConfig],
                 parts: frozenset[str] = ALL) -> dict:
    """``parts``: those of "paper" (eyels+ runs with all), named as :func:`app.control.parts.label` does."""
    given = episodes is not None  # --episodes: the seeds themselves, no bench seed or split
    return {"command": command, "perception": perception, "faults": [level.label() for level in levels],
            "max_steps": max_steps, "auto_light": auto_light, "controllers": controllers,
            "split": None if given else split, "seed": None if given else seed, "n": n, "episodes": episodes,
            "parts": parts_label(parts)}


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
    check_workers(workers)


def _outcomes(counts: Counter) -> str:
    return ", ".join(f"{k} {counts[k]}" for k in ("landed", "failed", "stuck") if counts[k] or k == "landed")


class OutcomeBar:
    """A tqdm bar over finished episodes with the outcome counts so far after it (``counts``: those
    of episodes finished before, e.g. by the run resumed); ``with OutcomeBar(...) as bar: bar.add(o)``."""

    def __init__(self, total: int, desc: str, enabled: bool = True, counts: Counter | None = None) -> None:
        self.counts = Counter(counts or {})
        self._bar = tqdm(total=total, initial=sum(self.counts.values()), desc=desc, unit="ep", disable=not enabled)
        self._bar.set_postfix_str(_outcomes(self.counts), refresh=False)

    def add(self, outcome: str) -> None:
        self.counts[outcome] += 1
        self._bar.set_postfix_str(_outcomes(self.counts), refresh=False)
        self._bar.update()

    def __enter__(self) -> OutcomeBar:
        return self

    def __exit__(self, *exc) -> None:
        self._bar.close()


# Episodes per Dask task. An oracle episode takes some 40 ms of CPU, not far above what Dask spends on
# a task (a few ms of the scheduler's, the worker's and this process's time, on the same cores), so
# oracle episodes go up to 8 a task, while every worker still gets at least 4 tasks (the load spreads,
# a stop loses little). An image episode takes seconds: one a task, each kept as soon as it ends.
ORACLE_EPISODES_PER_TASK = 8
TASKS_PER_WORKER = 4


def episodes_per_task(perception: str, episodes: int, workers: int) -> int:
    if perception != "oracle":
        return 1
    return max(1, min(ORACLE_EPISODES_PER_TASK, episodes // (TASKS_PER_WORKER * max(workers, 1))))


def run_episodes(tasks: list[EpisodeTask], cluster: Cluster, run: RunDir, progress: bool = True,
                 desc: str = "bench", on_group=None, code: str | None = None) -> list[dict]:
    """The records of all ``tasks``, in their order: those ``run`` holds already as they are, the rest
    run on ``cluster`` group by group (consecutive tasks of one controller and fault level), each
    appended to ``run`` as it finishes. Each group's wall and CPU time goes to ``run.add_times`` (also
    when it stops part way: Ctrl-C), with ``code`` (the version that ran them); ``on_group(controller,
    faults_label, records)`` follows each group, those done before too."""
    done = {record_key(r): r for r in run.records}
    wanted = {t.key for t in tasks}
    stray = next((k for k in done if k not in wanted), None)
    if stray is not None:
        raise UserError(f"--resume: {run.path} holds episode {stray[2]} ({stray[0]}, faults {stray[1]}), "
                        "which is not one of this run's")
    counts = Counter(done[t.key]["outcome"] for t in tasks if t.key in done)
    with OutcomeBar(len(tasks), desc, progress, counts) as bar:
        for (controller, label), group in groupby(tasks, key=lambda t: (t.controller, t.faults.label())):
            group = list(group)
            todo = [t for t in group if t.key not in done]
            t0, cpu, k, load = time.perf_counter(), 0.0, 0, load_average()
            try:
                batch = episodes_per_task(group[0].perception, len(todo), cluster.workers)
                for i, (record, cpu_s) in cluster.map(run_task, todo, batch):
                    done[todo[i].key] = record
                    run.append(record)
                    cpu, k = cpu + cpu_s, k + 1
                    bar.add(record["outcome"])
            finally:
                if k:
                    run.add_times({"controller": controller, "faults": label, "episodes": k,
                                   "wall_s": round(time.perf_counter() - t0, 3), "cpu_s": round(cpu, 3),
                                   "workers": cluster.describe(), "code": code, "load_start": load, "load_end": load_average()})
            if on_group is not None:
                on_group(controller, label, [done[t.key] for t in group])
    return [done[t.key] for t in tasks]


def load_average() -> str:
    return "/".join(f"{v:.2f}" for v in os.getloadavg())


def write_episodes(records: list[dict], path: Path) -> None:
    with path.open("w") as fh:
        for r in records:
            fh.write(json.dumps(r) + "\n")
