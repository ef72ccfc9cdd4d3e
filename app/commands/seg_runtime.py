"""``eyels seg-runtime``: export the YOLO weights for onnxruntime and OpenVINO, and time the runtimes."""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from app.errors import UserError
from app.geometry.crop import crop, downscale, fine_crop_box
from app.perception.runtime import RUNTIMES, export, exported_path, time_runtimes
from app.perception.segmentation import DEFAULT_WEIGHTS
from app.sim.heldout import heldout_frames


def add_parser(sub) -> argparse.ArgumentParser:
    p = sub.add_parser("seg-runtime", help="export the YOLO weights (ONNX, OpenVINO) and time each CPU runtime")
    p.add_argument("--weights", type=Path, default=DEFAULT_WEIGHTS, help=f"a .pt (default {DEFAULT_WEIGHTS.name})")
    p.add_argument("--export", action="store_true", help="export onnx and openvino beside the weights first")
    p.add_argument("--imgsz", type=int, default=320, help="input size in px (default 320)")
    p.add_argument("--n", type=int, default=40, help="timed inferences per runtime (default 40)")
    p.add_argument("--seed", type=int, default=4242, help="seed of the rendered frames timed on")
    p.add_argument("--threads", type=int, default=1, help="CPU threads per runtime (default 1)")
    p.add_argument("--crop", action="store_true", help="time on 1:1 crops round the tip (a fine model's input)")
    return p


def run(args: argparse.Namespace) -> int:
    if args.weights.suffix != ".pt" or not args.weights.is_file():
        raise UserError(f"--weights: {args.weights} is not a .pt file")
    if args.n < 1 or args.threads < 1:
        raise UserError("--n, --threads: at least 1")
    if args.imgsz < 64 or args.imgsz % 32:
        raise UserError(f"--imgsz: {args.imgsz} (allowed: a multiple of 32, at least 64)")
    if args.export:
        for rt in ("onnx", "openvino"):
            print(f"exported {export(args.weights, rt, args.imgsz)}")
    runtimes = [rt for rt in RUNTIMES if exported_path(args.weights, rt).exists()]
    images = []
    for h in heldout_frames(6, args.seed):
        if args.crop:
            kp = h.frame.keypoints
            box = fine_crop_box(kp["needle_tip"].px, kp["light_tip"].px, h.frame.image.shape[:2], args.imgsz)
            images.append(crop(h.frame.image, box))
        else:
            images.append(downscale(h.frame.image, args.imgsz))
    times = time_runtimes(args.weights, runtimes, images, args.imgsz, args.threads, args.n)
    print(f"seg-runtime: {args.weights}, {args.imgsz} px, {args.threads} thread(s), {args.n} inferences each "
          f"(Ultralytics predict: pre-processing, model, NMS and masks)")
    for rt, ts in times.items():
        ms = np.array(ts) * 1e3
        print(f"  {rt:<9} median {np.median(ms):7.1f} ms   p10 {np.percentile(ms, 10):7.1f}   p90 {np.percentile(ms, 90):7.1f}")
    return 0
