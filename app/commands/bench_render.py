"""``eyels bench-render``: time the renderer on one core (median and p95 ms per 1024² frame)."""

from __future__ import annotations

import argparse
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
    times_ms = []
    for i in range(args.n):
        t0 = time.perf_counter()
        renderer.render(states[i % len(states)])
        times_ms.append(1000 * (time.perf_counter() - t0))
    h, w = states[0].scene.camera.height_px, states[0].scene.camera.width_px
    print(f"render {w}x{h}, {args.n} frames, 1 thread: median {np.median(times_ms):.1f} ms, "
          f"p95 {np.percentile(times_ms, 95):.1f} ms")
    return 0
