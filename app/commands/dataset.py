"""``eyels dataset``: an Ultralytics segmentation dataset (needle, needle shadow) of randomised renders."""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from tqdm import tqdm

from app.commands.common import make_out_dir
from app.errors import UserError
from app.eval.cluster import Cluster, add_cluster_args, check_workers
from app.sim.dataset import generate, photos_in, write_dataset


def add_parser(sub) -> argparse.ArgumentParser:
    p = sub.add_parser("dataset", help="write a YOLO segmentation training set of rendered frames")
    p.add_argument("--n", type=int, default=2000, help="number of images (default 2000)")
    p.add_argument("--seed", type=int, default=0, help="dataset seed; per-image scenario seeds derive from it")
    p.add_argument("--out", required=True, metavar="DIR", help="output directory")
    p.add_argument("--fundus-dir", metavar="DIR", help="fundus photographs to mix with procedural fundi")
    p.add_argument("--imgsz", type=int, metavar="PX", help="render images this many px wide (the same view; saves time and disk for CPU training)")
    p.add_argument("--crop", type=int, metavar="PX", help="write PX-square crops of the full frame, 1:1, round the needle tip and the light ray beyond it (the fine model's data; default off)")
    add_cluster_args(p, workers_default=1)
    return p


def run(args: argparse.Namespace) -> int:
    if args.n < 1:
        raise UserError(f"--n: {args.n} (allowed: at least 1)")
    if args.imgsz is not None and not 64 <= args.imgsz <= 4096:
        raise UserError(f"--imgsz: {args.imgsz} (allowed: 64 to 4096)")
    if args.crop is not None and not 64 <= args.crop <= 1024:
        raise UserError(f"--crop: {args.crop} (allowed: 64 to 1024, the frame's size)")
    if args.crop is not None and args.imgsz is not None:
        raise UserError("--crop: crops are 1:1 at the frame's resolution; leave out --imgsz")
    photos_in(args.fundus_dir)  # refuse a bad directory before starting
    check_workers(args.workers)
    held = [f for f in ("manifest.jsonl", "data.yaml") if (Path(args.out) / f).exists()]
    if held:  # a set's images are never overwritten by another's
        raise UserError(f"--out: {args.out} already holds a dataset ({held[0]}; give another folder)")
    t0 = time.perf_counter()
    with Cluster(args.workers, args.scheduler) as cluster:  # frames rendered there, written here in order
        make_out_dir(args.out, "directory")  # once the cluster is reached: a bad --scheduler makes nothing
        samples = tqdm(generate(args.n, args.seed, args.imgsz, args.fundus_dir, args.crop, cluster),
                       total=args.n, unit="img")
        counts = write_dataset(args.out, samples)
    print(f"wrote {counts['train']} train + {counts['val']} val images to {args.out} "
          f"in {time.perf_counter() - t0:.1f} s ({args.out}/data.yaml)")
    return 0
