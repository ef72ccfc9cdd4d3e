"""The YOLO segmenter: trained weights → needle and shadow masks at the image's full resolution."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import replace
from pathlib import Path

import cv2
import numpy as np

from app.perception.classical import ClassicalParams, ClassicalSegmenter
from app.perception.past_probe import WorkImage, cut_probe_from_needle
from app.perception.refine import refine
from app.perception.segmentation import SEG_CLASSES, Segmentation
from app.perception.yolo_env import set_cpu_threads, ultralytics
from app.sim.dataset import downscale

MIN_CONF = 0.25


def _device() -> str:
    import torch

    return "0" if torch.cuda.is_available() else "cpu"


class YoloSegmenter:
    name = "yolo"
    # Shipped weights, `eyels feat-eval --n 600 --seed 9003 --phase near_shadow --segmenter yolo`: the
    # near-retina gap excess with the shadow tip in view reads p95 3.12 px (n 212, median -1.67), but a
    # shadow tip hidden under the needle needs more: at 6.0 px, 7 of the 314 reported read unflagged
    # beyond σ_app (9 at 5.5 px; 8 at 7.3 px with the tip estimate before the shadow's axis,
    # app.perception.extract.on_light_ray, whose in-view p95 was 7.28 px). The figure is the larger of
    # the two (models/README.md); other weights need their own.
    gap_excess_px = 6.0

    def __init__(self, weights: str | Path, imgsz: int | None = None, conf: float = MIN_CONF,
                 threads: int = 1, refine_edges: bool = True, needle_fallback: bool = True) -> None:
        ul = ultralytics()
        set_cpu_threads(threads)
        self.weights = Path(weights)
        self.model = ul.YOLO(str(self.weights), task="segment")
        train_args = getattr(self.model, "ckpt", {}).get("train_args", {}) if self.model.ckpt else {}
        self.imgsz = int(imgsz or train_args.get("imgsz", 320))
        self.conf = conf
        self.refine_edges = refine_edges
        # Where the model sees no needle at all, the thresholds are asked for one: the model misses
        # a stub seen end-on at the window's rim (yolo seed 483628757, lost from its first frame),
        # which the grey-steel test finds (IoU 0.94). A frame with any needle pixels is the model's.
        # Failing that, a stubbier grey blob will do (281451238: a ring round the dark bore, 1.6
        # times as long as wide); the needle's own shape limits then want it on the window's rim.
        self.needle_fallbacks = (ClassicalSegmenter(), ClassicalSegmenter(ClassicalParams(min_elongation=1.2))
                                 ) if needle_fallback else ()
        self.device = _device()
        names = self.model.names
        self._class_of = {int(i): str(n) for i, n in names.items()}
        missing = [c for c in SEG_CLASSES if c not in self._class_of.values()]
        if missing:
            raise ValueError(f"weights {weights} lack classes {missing} (have {sorted(self._class_of.values())})")

    def segment(self, image: np.ndarray, truth: Mapping[str, np.ndarray] | None = None) -> Segmentation:
        seg = self._model_masks(image)
        work = None  # built once, for the first fallback that is asked
        for fallback in self.needle_fallbacks:
            if seg.masks["needle"].any():
                break
            work = WorkImage.of(image) if work is None else work
            needle, conf = fallback.needle_mask(image, work)
            seg = replace(seg, masks={**seg.masks, "needle": needle}, confidence={**seg.confidence, "needle": conf})
        return seg

    def _model_masks(self, image: np.ndarray) -> Segmentation:
        h, w = image.shape[:2]
        # Downscale as the training images were made (INTER_AREA), predict at that size, and
        # scale the masks back: thin needles alias less, and the model sees fewer pixels.
        small = downscale(image, self.imgsz)
        bgr = np.ascontiguousarray(small[..., ::-1])  # ultralytics reads numpy images as BGR
        r = self.model.predict(bgr, imgsz=self.imgsz, conf=self.conf, retina_masks=True, verbose=False,
                               device=self.device)[0]
        out = Segmentation.empty((h, w))
        if r.masks is None or r.boxes is None or len(r.boxes) == 0:
            return out
        soft = r.masks.data.cpu().numpy().astype(np.float32)
        masks = np.stack([cv2.resize(m, (w, h), interpolation=cv2.INTER_LINEAR) for m in soft]) > 0.5
        cls = r.boxes.cls.cpu().numpy().astype(int)
        conf = r.boxes.conf.cpu().numpy()
        for i in np.argsort(-conf):  # union of the instances of a class; confidence of the best
            name = self._class_of.get(int(cls[i]))
            if name in out.masks and masks[i].shape == (h, w):
                out.masks[name] |= masks[i]
                out.confidence[name] = max(out.confidence[name], float(conf[i]))
        # The masks come from prototypes at 1/4 of the model's input (~13 px cells here): their
        # edges are redrawn on the image's pixels (app.perception.refine). Then the probe's glowing
        # end, which the model takes in with a needle tip beside it, is cut out (after the redraw,
        # which would grow the needle back into the grey glow).
        return cut_probe_from_needle(refine(out, image), image) if self.refine_edges else out
