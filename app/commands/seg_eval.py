"""``eyels seg-eval``: box and mask P, R, mAP50, mAP50-95 of the YOLO model on fresh held-out renders,
plus the errors of the features taken from its masks."""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from app.commands.feat_eval import add_heldout_args, heldout_from_args, heldout_renders
from app.errors import UserError
from app.eval.cluster import Cluster
from app.eval.feat_eval import FeatureEvaluator
from app.eval.seg_eval import format_metrics, yolo_metrics
from app.perception.segmentation import DEFAULT_WEIGHTS, make_segmenter


def add_parser(sub) -> argparse.ArgumentParser:
    p = sub.add_parser("seg-eval", help="YOLO box/mask metrics and feature errors on held-out renders")
    add_heldout_args(p)
    return p


def run(args: argparse.Namespace) -> int:
    weights = Path(args.weights) if args.weights else DEFAULT_WEIGHTS
    if not weights.is_file():
        raise UserError(f"--weights: no weights file {weights} (train one with `eyels train-seg`)")
    ev = FeatureEvaluator(make_segmenter("yolo", weights))
    tasks = heldout_from_args(args)  # a bad --n, --phase or --fundus is refused before a cluster starts
    t0 = time.perf_counter()

    def frames(cluster: Cluster):
        for smp in heldout_renders(args, tasks, cluster):  # rendered there, judged here in order
            ev.add(smp)
            yield smp

    with Cluster(args.workers, args.scheduler) as cluster:
        metrics = yolo_metrics(weights, frames(cluster))
    print(f"seg-eval: {weights}, {args.n} held-out renders (seed {args.seed}"
          f"{', fundus ' + args.fundus if args.fundus else ''}) in {time.perf_counter() - t0:.0f} s")
    print(format_metrics(metrics))
    print(ev.report())
    return 0
