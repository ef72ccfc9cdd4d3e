"""``eyels feat-eval``: masks → features against ground truth on fresh held-out renders."""

from __future__ import annotations

import argparse
import time
import warnings
from collections.abc import Iterator

from tqdm import tqdm

from app.eval.cluster import Cluster, add_cluster_args
from app.eval.feat_eval import FeatureEvaluator
from app.perception.segmentation import SEGMENTERS, make_segmenter
from app.perception.stages import extract_config, stages_off
from app.sim.approach import PHASES
from app.sim.heldout import (
    HeldOut,
    HeldOutTask,
    default_training_sets,
    heldout_tasks,
    manifest_seeds,
    render_heldout,
)


def add_heldout_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--n", type=int, default=300, help="held-out images to render (default 300)")
    p.add_argument("--seed", type=int, default=9001, help="held-out set seed (default 9001)")
    p.add_argument("--fundus", metavar="PATH", help="fundus photograph for every held-out image")
    p.add_argument("--weights", metavar="FILE", help="YOLO weights (default models/eyels-seg-p.pt)")
    p.add_argument("--phase", choices=PHASES, help="place every needle for this approach phase (default: all, mixed)")
    add_cluster_args(p, workers_default=1)  # workers render; this process segments and scores
    p.add_argument("--no-progress", action="store_true", help="no progress bar")


def add_parser(sub) -> argparse.ArgumentParser:
    p = sub.add_parser("feat-eval", help="tip and line errors of masks → features on held-out renders")
    add_heldout_args(p)
    p.add_argument("--segmenter", default="classical", choices=SEGMENTERS, help="segmenter (default classical)")
    return p


def heldout_from_args(args: argparse.Namespace) -> list[HeldOutTask]:
    """The renders of a held-out set whose scenario seeds never occur in any dataset under datasets/."""
    exclude = manifest_seeds(default_training_sets())
    return heldout_tasks(args.n, args.seed, args.fundus, exclude, phase=args.phase)


def heldout_renders(args: argparse.Namespace, tasks: list[HeldOutTask], cluster: Cluster) -> Iterator[HeldOut]:
    """``tasks`` rendered on ``cluster``'s workers, here in their order, with a bar (as ``args`` say)."""
    yield from tqdm(cluster.map_ordered(render_heldout, tasks), total=len(tasks), desc=args.command,
                    unit="img", disable=args.no_progress)


def run(args: argparse.Namespace) -> int:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the yolo → classical fallback is reported below instead
        off = stages_off()  # as in the closed loop: $EYELS_PERCEPTION_OFF's stages left out
        seg = make_segmenter(args.segmenter, args.weights, off=off)
    tasks = heldout_from_args(args)  # a bad --n, --phase or --fundus is refused before a cluster starts
    t0 = time.perf_counter()
    ev = FeatureEvaluator(seg, extract_config(off))
    with Cluster(args.workers, args.scheduler) as cluster:  # frames rendered there, judged here in order
        for smp in heldout_renders(args, tasks, cluster):
            ev.add(smp)
    where = "".join(f", {k} {v}" for k, v in (("fundus", args.fundus), ("phase", args.phase)) if v)
    where += f", stages off: {','.join(sorted(off))}" if off else ""
    print(f"feat-eval: segmenter {seg.name}, {args.n} held-out renders (seed {args.seed}{where})"
          f" in {time.perf_counter() - t0:.0f} s")
    print(ev.report())
    return 0
