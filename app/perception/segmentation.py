"""One interface for the three segmenters: ``segment(image) -> Segmentation``.

``yolo`` (the trained model), ``classical`` (OpenCV thresholds, no weights) and ``oracle`` (the
renderer's ground-truth masks, which it needs passed as ``truth``). :func:`make_segmenter` picks
one; asked for ``yolo`` without weights it falls back to ``classical`` with a warning.
"""

from __future__ import annotations

import warnings
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Protocol

import numpy as np

from app.errors import UserError

SEG_CLASSES = ("needle", "needle_shadow")
SEGMENTERS = ("yolo", "classical", "oracle")
DEFAULT_WEIGHTS = Path(__file__).resolve().parents[2] / "models" / "eyels-seg-p.pt"


@dataclass(frozen=True)
class Segmentation:
    """Per class of :data:`SEG_CLASSES`: a (H, W) bool mask (all False = not found) and a confidence."""

    masks: dict[str, np.ndarray]
    confidence: dict[str, float]
    # Image px per mask px where the masks were made (1: at full resolution); None: unknown. Shape
    # details such as a shadow's round end cap are only read from masks at full resolution.
    mask_step_px: float | None = None
    # Edges redrawn on the image's pixels from coarser masks (app.perception.refine): an end cap's
    # shape is measured, but one that is not round does not prove the shadow cut by the light cone.
    refined: bool = False
    # The microscope window's rim (app.perception.window.window_hull) where the segmenter found it.
    window_hull: np.ndarray | None = None

    @staticmethod
    def empty(shape_hw: tuple[int, int]) -> Segmentation:
        return Segmentation({c: np.zeros(shape_hw, bool) for c in SEG_CLASSES}, {c: 0.0 for c in SEG_CLASSES})


class Segmenter(Protocol):
    name: str
    # How much longer than the truth the tip–shadow gap from its masks may read near the retina
    # (px, calibrated: ``eyels feat-eval --phase near_shadow``); see Features.gap_excess_px.
    gap_excess_px: float

    def segment(self, image: np.ndarray, truth: Mapping[str, np.ndarray] | None = None) -> Segmentation:
        """``image``: (H, W, 3) uint8 RGB. ``truth``: ground-truth masks (read by the oracle only)."""
        ...


class OracleSegmenter:
    """The renderer's own masks: an upper bound for the mask → feature step."""

    name = "oracle"
    # Its masks are the truth, but the features taken from them are not. `eyels feat-eval --n 1000
    # --seed 9003 --phase near_shadow --segmenter oracle`: in view, p95 1.79 px (n 358, median -1.17);
    # hidden under the needle, 10 of 525 reported tips read unflagged beyond σ_app at 4.0 px (14 at 3.0),
    # so 4.0, by the rule of YoloSegmenter.gap_excess_px. For the ``oracle-masks`` perception's loop.
    gap_excess_px = 4.0

    def segment(self, image: np.ndarray, truth: Mapping[str, np.ndarray] | None = None) -> Segmentation:
        if truth is None:
            raise ValueError("the oracle segmenter needs the frame's ground-truth masks")
        masks = {c: np.asarray(truth[c], bool) for c in SEG_CLASSES}
        return Segmentation(masks, {c: 1.0 if masks[c].any() else 0.0 for c in SEG_CLASSES}, mask_step_px=1.0)


def make_segmenter(kind: str, weights: str | Path | None = None) -> Segmenter:
    """The segmenter of ``kind``; for ``yolo``, ``weights`` defaults to the shipped model."""
    if kind not in SEGMENTERS:
        raise UserError(f"segmenter: unknown kind {kind!r} (allowed: {', '.join(SEGMENTERS)})")
    if kind == "oracle":
        return OracleSegmenter()
    if kind == "yolo":
        path = Path(weights) if weights is not None else DEFAULT_WEIGHTS
        if path.is_file():
            from app.perception.yolo_seg import YoloSegmenter

            try:
                return YoloSegmenter(path)
            except Exception as e:  # corrupt, truncated or foreign files fail in many ways inside ultralytics
                why = (str(e).strip().splitlines() or [type(e).__name__])[0][:160]
                raise UserError(f"weights: {path} is not a usable YOLO segmentation model ({why})") from None
        if weights is not None:
            raise UserError(f"--weights: no weights file {path}")
        warnings.warn(f"no YOLO weights at {path}; falling back to the classical segmenter", stacklevel=2)
    from app.perception.classical import ClassicalSegmenter

    return ClassicalSegmenter()
