"""One interface for the three segmenters: ``segment(image) -> Segmentation``.

``yolo`` (the trained model), ``classical`` (OpenCV thresholds, no weights) and ``oracle`` (the
renderer's ground-truth masks, which it needs passed as ``truth``). :func:`make_segmenter` picks
one; asked for ``yolo`` without weights it falls back to ``classical`` with a warning.
"""

from __future__ import annotations

import os
import warnings
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Protocol

import numpy as np

from app.errors import UserError

SEG_CLASSES = ("needle", "needle_shadow")
SEGMENTERS = ("yolo", "classical", "oracle")
MODELS_DIR = Path(__file__).resolve().parents[2] / "models"
DEFAULT_WEIGHTS = MODELS_DIR / "eyels-seg-p.pt"
# The fine pass's model (two-stage YOLO); absent, the YOLO segmenter runs single-stage. The
# environment variable names another file, or "off" for single stage.
DEFAULT_FINE_WEIGHTS = MODELS_DIR / "eyels-seg-fine.pt"
FINE_ENV = "EYELS_SEG_FINE"
# "on" (the default): the fine pass on the tracked crop runs beside the coarse pass (yolo_seg's
# docstring); "off": it waits for the crop the coarse masks place.
FINE_BESIDE_ENV = "EYELS_SEG_FINE_BESIDE"


@dataclass(frozen=True)
class Focus:
    """Where in a frame a segmenter may look closer (the YOLO segmenter's fine pass): the marked
    light tip, and the last frame's tracked needle tip, needle direction (trocar → tip) and
    shadow tip, where the track is good (None: not tracked)."""

    light_px: np.ndarray | None
    needle_tip_px: np.ndarray | None = None
    needle_dir: np.ndarray | None = None
    shadow_tip_px: np.ndarray | None = None

    def key(self) -> bytes:
        """The focus as bytes, rounded to 1/8 px: what a memo of segmentations must key on too."""
        parts = (self.light_px, self.needle_tip_px, self.needle_dir, self.shadow_tip_px)
        return b"|".join(b"-" if p is None else np.round(np.asarray(p, float) * 8).astype(np.int64).tobytes()
                         for p in parts)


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

    def segment(self, image: np.ndarray, truth: Mapping[str, np.ndarray] | None = None,
                focus: Focus | None = None) -> Segmentation:
        """``image``: (H, W, 3) uint8 RGB. ``truth``: ground-truth masks (read by the oracle only).
        ``focus``: where to look closer (read by a two-stage YOLO segmenter only)."""
        ...


class OracleSegmenter:
    """The renderer's own masks: an upper bound for the mask → feature step."""

    name = "oracle"
    # Its masks are the truth, but the features taken from them are not. `eyels feat-eval --n 1000
    # --seed 9003 --phase near_shadow --segmenter oracle`: in view, p95 1.79 px (n 358, median -1.17);
    # hidden under the needle, 10 of 525 reported tips read unflagged beyond σ_app at 4.0 px (14 at 3.0),
    # so 4.0, by the rule of YoloSegmenter.gap_excess_px. For the ``oracle-masks`` perception's loop.
    gap_excess_px = 4.0

    def segment(self, image: np.ndarray, truth: Mapping[str, np.ndarray] | None = None,
                focus: Focus | None = None) -> Segmentation:
        if truth is None:
            raise ValueError("the oracle segmenter needs the frame's ground-truth masks")
        masks = {c: np.asarray(truth[c], bool) for c in SEG_CLASSES}
        return Segmentation(masks, {c: 1.0 if masks[c].any() else 0.0 for c in SEG_CLASSES}, mask_step_px=1.0)


def fine_weights(choice: str | Path | None = None) -> Path | None:
    """The fine pass's weights: ``choice`` (a path, or "off"), else $EYELS_SEG_FINE, else the
    shipped file where there is one. None: single stage. A named file that is missing is an error."""
    choice = choice if choice is not None else os.environ.get(FINE_ENV)
    if choice is None:
        return DEFAULT_FINE_WEIGHTS if DEFAULT_FINE_WEIGHTS.exists() else None
    if str(choice) == "off":
        return None
    if not Path(choice).exists():
        raise UserError(f"fine weights: no file {choice} (allowed: a weights file, or 'off')")
    return Path(choice)


def fine_beside() -> bool:
    """Whether the fine pass runs beside the coarse one: $EYELS_SEG_FINE_BESIDE, "on" (the default) or "off"."""
    value = os.environ.get(FINE_BESIDE_ENV, "on")
    if value not in ("on", "off"):
        raise UserError(f"{FINE_BESIDE_ENV}: {value!r} (allowed: on, off)")
    return value == "on"


def make_segmenter(kind: str, weights: str | Path | None = None, fine: str | Path | None = None,
                   off: frozenset[str] = frozenset()) -> Segmenter:
    """The segmenter of ``kind``; for ``yolo``, ``weights`` defaults to the shipped model and
    ``fine`` (the fine pass's weights, or "off") to :func:`fine_weights`'s choice; ``off``: the
    YOLO segmenter's stages switched off (:mod:`app.perception.stages`: redraw, probe_cut, needle_fallback)."""
    if kind not in SEGMENTERS:
        raise UserError(f"segmenter: unknown kind {kind!r} (allowed: {', '.join(SEGMENTERS)})")
    if kind == "oracle":
        return OracleSegmenter()
    if kind == "yolo":
        path = Path(weights) if weights is not None else DEFAULT_WEIGHTS
        if path.is_file():
            from app.perception.yolo_seg import YoloSegmenter

            fine_path, beside = fine_weights(fine), fine_beside()
            try:
                return YoloSegmenter(path, fine_weights=fine_path, fine_beside=beside,
                                     refine_edges="redraw" not in off,
                                     cut_probe="probe_cut" not in off, needle_fallback="needle_fallback" not in off)
            except Exception as e:  # corrupt, truncated or foreign files fail in many ways inside ultralytics
                why = (str(e).strip().splitlines() or [type(e).__name__])[0][:160]
                raise UserError(f"weights: {path} (fine: {fine_path}) is not a usable YOLO segmentation "
                                f"model ({why})") from None
        if weights is not None:
            raise UserError(f"--weights: no weights file {path}")
        warnings.warn(f"no YOLO weights at {path}; falling back to the classical segmenter", stacklevel=2)
    from app.perception.classical import ClassicalSegmenter

    return ClassicalSegmenter()
