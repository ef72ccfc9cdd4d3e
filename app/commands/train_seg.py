"""``eyels train-seg``: train the needle/shadow segmentation model on an ``eyels dataset`` folder."""

from __future__ import annotations

import argparse
from pathlib import Path

from app.perception.train import MODEL_YAMLS, train_seg


def add_parser(sub) -> argparse.ArgumentParser:
    p = sub.add_parser("train-seg", help="train the YOLO segmentation model (CPU, or a GPU when present)")
    p.add_argument("--data", type=Path, required=True, help="dataset folder from `eyels dataset` (or its .yaml)")
    p.add_argument("--epochs", type=int, default=100, help="epochs (default 100; --hours may end it earlier)")
    p.add_argument("--imgsz", type=int, default=320, help="training image size in px (default 320)")
    p.add_argument("--out", type=Path, required=True, help="where to copy the best weights, e.g. models/NAME.pt")
    p.add_argument("--model", default="yolov8n-seg.yaml", help=f"architecture yaml ({', '.join(MODEL_YAMLS)})")
    p.add_argument("--init", type=Path, help="start from these weights instead of random (fine-tuning)")
    p.add_argument("--hours", type=float, help="wall-time budget in hours (training stops on time)")
    p.add_argument("--batch", type=int, default=8, help="batch size (default 8)")
    p.add_argument("--threads", type=int, default=1,
                   help="CPU threads for torch (default 1: more stall on a shared machine)")
    p.add_argument("--close-mosaic", type=int, default=2,
                   help="train the last N epochs without mosaic, on whole frames (default 2)")
    p.add_argument("--name", default="train", help="run name under runs/seg/ (default train)")
    return p


def run(args: argparse.Namespace) -> int:
    r = train_seg(args.data, args.out, args.epochs, args.imgsz, model=args.model, init=args.init,
                  hours=args.hours, batch=args.batch, threads=args.threads, name=args.name,
                  close_mosaic=args.close_mosaic)
    print(f"trained {r.epochs_done} epochs in {r.wall_s / 60:.1f} min; weights {r.weights} (run {r.run_dir})")
    return 0
