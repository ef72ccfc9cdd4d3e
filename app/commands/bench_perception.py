"""``eyels bench-perception``: closed-loop episodes on rendered images, per perception kind, with
outcomes against the oracle on the same seeds and per-step latency medians (render, perceive, decide)."""

from __future__ import annotations

import argparse
import os
import sys
import time
from collections import Counter
from dataclasses import dataclass

import numpy as np

from app.commands.common import add_parts_arg, chosen_parts
from app.control.parts import ordered
from app.errors import UserError
from app.eval.bench import OutcomeBar, episode_seeds
from app.eval.cluster import Cluster, add_cluster_args, check_workers
from app.eval.episode import scenario_for
from app.eval.perceive import PERCEPTIONS
from app.eval.session import Session


def add_parser(sub) -> argparse.ArgumentParser:
    p = sub.add_parser("bench-perception", help="closed loop on rendered images: outcomes and per-step latency")
    p.add_argument("--n", type=int, default=10, help="episodes per perception kind (default 10)")
    p.add_argument("--seed", type=int, default=0, help="bench seed, as `eyels bench` (default 0)")
    p.add_argument("--split", default="dev", choices=("dev", "test"), help="episode seed stream (as eyels bench)")
    p.add_argument("--perception", default="classical,yolo", help="comma-separated kinds (oracle is always run)")
    p.add_argument("--controller", default="paper", help="controller (default paper)")
    add_parts_arg(p)  # resolved for image perception, and the oracle's episodes run with the same parts
    p.add_argument("--max-steps", type=int, default=1500, help="steps before an episode counts as stuck")
    p.add_argument("--weights", metavar="FILE", help="YOLO weights (default models/eyels-seg-p.pt)")
    add_cluster_args(p, workers_default=1)  # one: latency is timed on a core of its own
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    return p


LATENCIES = ("render", "segment", "features", "perceive", "decide")


class _Timed:
    """Times every call of a function into ``samples_ms``."""

    def __init__(self, fn, samples_ms: list[float]) -> None:
        self.fn, self.samples_ms = fn, samples_ms

    def __call__(self, *a, **k):
        t0 = time.perf_counter()
        out = self.fn(*a, **k)
        self.samples_ms.append((time.perf_counter() - t0) * 1e3)
        return out


@dataclass(frozen=True)
class PerceptionTask:
    kind: str
    seed: int
    controller: str
    weights: str | None
    parts: tuple[str, ...] = ()  # the parts of "paper", the same for every kind (app.control.parts)


def run_perception_episode(task: PerceptionTask) -> dict:
    """One closed-loop episode of ``task.kind`` in a worker: its outcome, errors and latency samples."""
    lat: dict[str, list[float]] = {k: [] for k in LATENCIES}
    reused = 0
    t0 = time.perf_counter()
    # (The step limit is the Session's own: --max-steps has never reached it here.)
    s = Session(scenario_for(task.seed), task.controller, "oracle" if task.kind == "oracle" else task.kind,
                parts=task.parts)
    if task.weights and task.kind == "yolo":
        from app.eval.perceive import ScenePerceiver

        s.perceiver = ScenePerceiver("yolo", task.weights)
    s.controller.decide = _Timed(s.controller.decide, lat["decide"])
    s.perceiver.perceive = _Timed(s.perceiver.perceive, lat["perceive"] if task.kind == "oracle" else [])
    while not s.done:
        s.step()
        img = s.perceiver.image
        if img is not None and img.reused:
            reused += 1  # a frame seen before (a limit cycle) is not segmented again: no model latency
        elif img is not None:
            lat["render"].append(s.camera.render_ms)  # the camera renders the frame perception reads
            for k in ("segment", "features", "perceive"):
                lat[k].append(img.timings_ms[k])
    landed = s.outcome == "landed"
    tip, tgt = s.state.needle_tip_mm, s.state.target_mm
    return {"outcome": s.outcome, "contact": bool(s.state.contact), "steps": len(s.history), "reused": reused,
            "depth_mm": abs(float(tip[2] - tgt[2])) if landed else None,
            "xy_mm": float(np.hypot(*(tip[:2] - tgt[:2]))) if landed else None,
            "latency_ms": lat, "wall_s": time.perf_counter() - t0}


def kind_result(kind: str, episodes: list[dict]) -> dict:
    """One kind's episodes (in seed order) summed up: outcomes, errors, median latencies per step."""
    lat = {k: [v for e in episodes for v in e["latency_ms"][k]] for k in LATENCIES}
    return {"kind": kind, "outcomes": Counter(e["outcome"] for e in episodes),
            "contacts": sum(e["contact"] for e in episodes), "steps": sum(e["steps"] for e in episodes),
            "reused": sum(e["reused"] for e in episodes), "wall_s": sum(e["wall_s"] for e in episodes),
            "depth_mm": [e["depth_mm"] for e in episodes if e["depth_mm"] is not None],
            "xy_mm": [e["xy_mm"] for e in episodes if e["xy_mm"] is not None],
            "latency_ms": {k: float(np.median(v)) if v else float("nan") for k, v in lat.items()}}


def _row(r: dict, oracle: dict) -> str:
    o, lat = r["outcomes"], r["latency_ms"]
    landed_vs = o["landed"] / max(oracle["outcomes"]["landed"], 1)
    med = lambda v: float(np.mean(v)) if v else float("nan")  # noqa: E731
    return (f"{r['kind']:<10} {o['landed']:>6} {o['failed']:>6} {o['stuck']:>5} {r['contacts']:>7} "
            f"{landed_vs:8.1%} {med(r['depth_mm']):9.3f} {med(r['xy_mm']):7.3f} "
            f"{lat['render']:7.1f} {lat['perceive']:8.1f} {lat['segment']:7.1f} {lat['decide']:6.2f} "
            f"{r['steps']:>6} {r['wall_s']:6.0f}")


def run(args: argparse.Namespace) -> int:
    kinds = [k.strip() for k in args.perception.split(",") if k.strip() and k.strip() != "oracle"]
    bad = [k for k in kinds if k not in PERCEPTIONS]
    if bad:
        raise UserError(f"--perception: unknown {', '.join(bad)} (allowed: {', '.join(PERCEPTIONS)})")
    if args.n < 1 or args.max_steps < 1:
        raise UserError("--n and --max-steps: must be at least 1")
    check_workers(args.workers)
    seeds = episode_seeds(args.seed, args.n, args.split)
    kinds = ["oracle", *kinds]
    parts = tuple(ordered(chosen_parts(args, "yolo")))  # one choice for all kinds: only perception differs
    tasks = [PerceptionTask(k, s, args.controller, args.weights, parts) for k in kinds for s in seeds]
    episodes: list[dict | None] = [None] * len(tasks)
    try:
        with Cluster(args.workers, args.scheduler) as cluster, \
                OutcomeBar(len(tasks), "bench-perception", not args.no_progress) as bar:
            for i, out in cluster.map(run_perception_episode, tasks):
                episodes[i] = out
                bar.add(out["outcome"])
    except KeyboardInterrupt:  # no folder: the table needs every kind's episodes, none is written
        print(f"\nstopped: {sum(e is not None for e in episodes)} of {len(tasks)} episodes had finished; "
              "bench-perception keeps none (it writes only its table)", file=sys.stderr, flush=True)
        return 130
    results = [kind_result(k, episodes[j * len(seeds):(j + 1) * len(seeds)]) for j, k in enumerate(kinds)]
    print(f"bench-perception: {args.n} episodes per kind, seed {args.seed}, controller {args.controller}, "
          f"{os.cpu_count()} CPUs, load {os.getloadavg()[0]:.1f}")
    print(f"{'perception':<10} {'landed':>6} {'failed':>6} {'stuck':>5} {'contact':>7} {'vs oracle':>8} "
          f"{'depth mm':>9} {'xy mm':>7} {'render':>7} {'perceive':>8} {'segment':>7} {'decide':>6} "
          f"{'steps':>6} {'wall s':>6}")
    for r in results:
        print(_row(r, results[0]))
    print("(depth/xy: mean absolute error of landed episodes; latency: median ms per step; perceive = "
          "segment + masks to features, render apart; wall s: the episodes' seconds summed, over all workers)")
    for r in results[1:]:
        if r["reused"]:
            print(f"({r['kind']}: {r['reused']} of {r['steps']} frames were ones seen before, byte for byte, and "
                  "reused their segmentation; the latency is of the others)")
    return 0
