"""``eyels bench-render``: time the renderer on one core (median and p95 ms per 1024² frame)."""

from __future__ import annotations

import argparse
import os
import time

import cv2
import numpy as np

from app.errors import UserError
from app.sim import reset, sample_scenario
from app.sim.approach import sample_approach_state
from app.sim.render import Renderer


def add_parser(sub) -> argparse.ArgumentParser:
    p = sub.add_parser("bench-render", help="median and p95 time of rendering one frame (one core)")
    p.add_argument("--n", type=int, default=200, help="frames to time (default 200)")
    p.add_argument("--seed", type=int, default=0, help="seed of the scenes (default 0)")
    return p


def run(args: argparse.Namespace) -> int:
    if args.n < 1:
        raise UserError(f"--n: {args.n} (allowed: at least 1)")
    cv2.setNumThreads(1)
    rng = np.random.default_rng(args.seed)
    states = [sample_approach_state(reset(sample_scenario(args.seed + i)), rng)[0] for i in range(min(args.n, 20))]
    renderer = Renderer()
    renderer.render(states[0])  # warm the per-camera cache: the benchmark times steady-state frames
    wall_ms, cpu_ms = [], []
    for i in range(args.n):
        t0, c0 = time.perf_counter(), time.process_time()
        renderer.render(states[i % len(states)])
        wall_ms.append(1000 * (time.perf_counter() - t0))
        cpu_ms.append(1000 * (time.process_time() - c0))
    h, w = states[0].scene.camera.height_px, states[0].scene.camera.width_px
    # Wall time suffers when other processes share the core; process CPU time (all threads) is what one frame costs.
    print(f"render {w}x{h}, {args.n} frames, 1 thread: median {np.median(wall_ms):.1f} ms, "
          f"p95 {np.percentile(wall_ms, 95):.1f} ms wall; median {np.median(cpu_ms):.1f} ms, "
          f"p95 {np.percentile(cpu_ms, 95):.1f} ms CPU (load average {os.getloadavg()[0]:.1f})")
    return 0
