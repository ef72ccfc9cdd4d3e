"""Box and mask metrics of YOLO weights on a fresh held-out set (Ultralytics' own validator)."""

from __future__ import annotations

import tempfile
from collections.abc import Iterable, Iterator
from pathlib import Path

from app.perception.segmentation import SEG_CLASSES
from app.perception.yolo_env import PROJECT_ROOT, set_cpu_threads, ultralytics
from app.sim.dataset import Sample, label_lines, write_dataset
from app.sim.heldout import HeldOut

METRIC_NAMES = ("P", "R", "mAP50", "mAP50-95")


def _samples(heldout: Iterable[HeldOut]) -> Iterator[Sample]:
    for i, h in enumerate(heldout):
        yield Sample(i, h.seed, "val", h.phase, h.frame.image, label_lines(h.frame.masks))


def write_heldout(heldout: Iterable[HeldOut], out_dir: Path) -> Path:
    """Write held-out frames as an Ultralytics dataset (val split only); returns its data.yaml."""
    write_dataset(out_dir, _samples(heldout))
    return Path(out_dir) / "data.yaml"


def yolo_metrics(weights: Path, heldout: Iterable[HeldOut], imgsz: int | None = None,
                 threads: int = 1) -> dict[str, dict[str, dict[str, float]]]:
    """``{"box"|"mask": {class|"all": {P, R, mAP50, mAP50-95}}}`` on the held-out frames."""
    import torch

    ul = ultralytics()
    set_cpu_threads(threads)
    model = ul.YOLO(str(weights), task="segment")
    size = int(imgsz or (model.ckpt or {}).get("train_args", {}).get("imgsz", 320))
    with tempfile.TemporaryDirectory(dir=PROJECT_ROOT / "runs") as tmp:
        data = write_heldout(heldout, Path(tmp) / "heldout")
        m = model.val(data=str(data), split="val", imgsz=size, batch=8, plots=False, verbose=False,
                      device="0" if torch.cuda.is_available() else "cpu", project=str(Path(tmp) / "val"),
                      workers=1)
    out: dict[str, dict[str, dict[str, float]]] = {}
    for key, res in (("box", m.box), ("mask", m.seg)):
        table = {"all": dict(zip(METRIC_NAMES, (res.mp, res.mr, res.map50, res.map), strict=True))}
        for j, cls in enumerate(res.ap_class_index):
            name = model.names[int(cls)]
            table[name] = dict(zip(METRIC_NAMES, (res.p[j], res.r[j], res.ap50[j], res.ap[j]), strict=True))
        for name in SEG_CLASSES:
            table.setdefault(name, dict.fromkeys(METRIC_NAMES, float("nan")))
        out[key] = {k: {n: float(v) for n, v in t.items()} for k, t in table.items()}
    return out


def format_metrics(metrics: dict[str, dict[str, dict[str, float]]]) -> str:
    rows = [f"{'':6} {'class':<14} " + " ".join(f"{n:>9}" for n in METRIC_NAMES)]
    for key in ("box", "mask"):
        for cls in ("all", *SEG_CLASSES):
            vals = metrics[key][cls]
            rows.append(f"{key:6} {cls:<14} " + " ".join(f"{vals[n]:9.3f}" for n in METRIC_NAMES))
    return "\n".join(rows)
