"""A small benchmark, programmatically: the same seeded episodes for each controller, summed up.

    python examples/bench_run.py --n 20 --seed 0
(`eyels bench` does this on a Dask cluster, with the report and plots.)
"""

from __future__ import annotations

import argparse
import time

from app.eval.bench import episode_seeds
from app.eval.episode import run_episode
from app.eval.report import summarize, summary_line

p = argparse.ArgumentParser()
p.add_argument("--n", type=int, default=20)
p.add_argument("--seed", type=int, default=0)
p.add_argument("--perception", default="oracle")
a = p.parse_args()

seeds = episode_seeds(a.seed, a.n)  # the benchmark's seed stream: the same episodes as `eyels bench`
for controller in ("paper", "eyels+"):
    t0 = time.perf_counter()
    records = [run_episode(seed, controller, a.perception, auto_light=True).record for seed in seeds]
    print(summary_line(controller, summarize(records, time.perf_counter() - t0)))
