"""Train the YOLO needle/shadow segmentation model, from a model yaml or from earlier weights.

CPU by default (threads set explicitly: ultralytics would use cpu_count - 1), the GPU when there
is one; ``amp=False`` because the AMP check downloads weights. A ``hours`` budget makes the run
end on time whatever the epoch count (ultralytics then fits the LR schedule to the time).
"""

from __future__ import annotations

import shutil
import time
from dataclasses import dataclass
from pathlib import Path

from app.errors import UserError
from app.perception.yolo_env import PROJECT_ROOT, set_cpu_threads, ultralytics

RUNS_DIR = PROJECT_ROOT / "runs" / "seg"
MODEL_YAMLS = ("yolov8n-seg.yaml", "yolov8s-seg.yaml", "yolo11n-seg.yaml", "yolo11s-seg.yaml")


@dataclass(frozen=True)
class TrainResult:
    weights: Path
    run_dir: Path
    wall_s: float
    epochs_done: int


def find_data_yaml(data: Path) -> Path:
    """``data`` is a dataset folder holding one ``*.yaml`` (as ``eyels dataset`` writes) or the yaml."""
    data = Path(data)
    if data.is_file() and data.suffix in (".yaml", ".yml"):
        return data
    if not data.is_dir():
        raise UserError(f"--data: {data} is neither a dataset folder nor a .yaml file")
    found = sorted(data.glob("*.yaml")) + sorted(data.glob("*.yml"))
    if not found:
        raise UserError(f"--data: no dataset .yaml in {data} (make one with `eyels dataset`)")
    return found[0]


def _device() -> str:
    import torch

    return "0" if torch.cuda.is_available() else "cpu"


def train_seg(data: Path, out: Path, epochs: int, imgsz: int, *, model: str = "yolov8n-seg.yaml",
              init: Path | None = None, hours: float | None = None, batch: int = 8,
              threads: int = 1, name: str = "train", workers: int = 1, close_mosaic: int = 2) -> TrainResult:
    """Train and copy the best weights to ``out``; returns where everything went."""
    if epochs < 1:
        raise UserError("--epochs: must be >= 1")
    if imgsz < 64 or imgsz % 32:
        raise UserError("--imgsz: must be a multiple of 32 and >= 64")
    if close_mosaic < 0:
        raise UserError("--close-mosaic: must be >= 0")
    if hours is not None and hours <= 0:
        raise UserError("--hours: must be > 0")
    if init is None and model not in MODEL_YAMLS and not Path(model).is_file():
        raise UserError(f"--model: {model!r} is not a file nor one of {', '.join(MODEL_YAMLS)}")
    if init is not None and not Path(init).is_file():
        raise UserError(f"--init: no weights file {init}")  # a missing .pt name would be downloaded
    data_yaml = find_data_yaml(data)
    ul = ultralytics()
    set_cpu_threads(threads)
    yolo = ul.YOLO(str(init) if init is not None else model, task="segment")
    t0 = time.perf_counter()
    extra = {"time": hours} if hours is not None else {}
    yolo.train(data=str(data_yaml), epochs=epochs, imgsz=imgsz, batch=batch, device=_device(),
               amp=False, workers=workers, project=str(RUNS_DIR), name=name, exist_ok=True,
               plots=False, cache="ram", flipud=0.5, scale=0.25, patience=1000, seed=0, deterministic=False,
               # Few epochs fit on a CPU: short warm-up, mosaic off for the last few (the model then
               # sees whole frames, as at run time), and validation only at the end (`eyels
               # seg-eval` is the real held-out measure).
               warmup_epochs=1, close_mosaic=close_mosaic, val=False, verbose=True, **extra)
    wall_s = time.perf_counter() - t0
    run_dir = Path(yolo.trainer.save_dir)
    best = run_dir / "weights" / "best.pt"
    if not best.is_file():
        best = run_dir / "weights" / "last.pt"
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    shutil.copyfile(best, out)
    return TrainResult(out, run_dir, wall_s, int(yolo.trainer.epoch) + 1)
