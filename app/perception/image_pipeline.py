"""Image-based perception of one frame: segment → masks to features → smoothing.

Used by :class:`app.perception.pipeline.Perceiver` for the ``classical``, ``yolo`` and ``oracle-masks``
kinds (the last segments with the frame's true masks, given by the simulation: what a perfect
segmentation model would give through the same features, smoothing and controller — the ceiling of
any model) and for a segmenter of your own. The static points (target, its shadow, the light tip)
are the operator's marks (:mod:`app.perception.marks`); needle and shadow come only from the image.
"""

from __future__ import annotations

import time
from collections.abc import Iterable
from dataclasses import replace
from functools import lru_cache
from pathlib import Path

import numpy as np

from app.perception.extract import ExtractConfig, frame_features
from app.perception.features import Features, Line2D
from app.perception.marks import Marks
from app.perception.memo import MemoSegmenter
from app.perception.pipeline import MASKS_KIND
from app.perception.segmentation import Focus, Segmenter, make_segmenter
from app.perception.smoothing import DirectionSmoother, PointSmoother
from app.perception.stages import extract_config, stages_off


@lru_cache(maxsize=4)
def cached_segmenter(kind: str, weights: str | None, off: frozenset[str] = frozenset()) -> Segmenter:
    """Loading YOLO weights takes a while; every episode of a benchmark shares one model."""
    return make_segmenter(kind, weights, off=off)


class _Track:
    """Smoothing of one stream (needle or shadow): its tip and its line direction."""

    def __init__(self) -> None:
        self.tip, self.direction = PointSmoother(), DirectionSmoother()
        self.last: Line2D | None = None  # the last frame's output: the prior for the next one

    def reset(self) -> None:
        self.tip.reset()
        self.direction.reset()
        self.last = None

    def update(self, tip_px: np.ndarray | None, line: Line2D | None) -> tuple[np.ndarray | None, Line2D | None]:
        tip = self.tip.update(tip_px)
        d = self.direction.update(None if line is None else line.direction)
        if tip is not None and d is not None:
            self.last = Line2D(tip, d)
            return tip, self.last
        if not self.tip.tracking:  # kept over a few missed frames, like the smoother's own track
            self.last = None
        return None, None


class ImagePerception:
    """Per-frame image perception with smoothing across frames; ``timings_ms`` of the last frame."""

    def __init__(self, kind: str, weights: str | Path | None = None, smooth: bool = True,
                 cfg: ExtractConfig | None = None, segmenter: Segmenter | None = None,
                 off: Iterable[str] | str | None = None) -> None:
        # ``off``: the corrective stages switched off (app.perception.stages; default: $EYELS_PERCEPTION_OFF)
        off = stages_off(off)
        # The model is shared by every episode; the frames it has just segmented are this one's.
        # The oracle segmenter reads the frame's truth masks, not only its image: it is not memoised.
        if segmenter is not None:  # your own (app.perception.segmentation.Segmenter), as it is
            self.segmenter = segmenter
            self.kind = segmenter.name
        elif kind == MASKS_KIND:
            self.segmenter: Segmenter | MemoSegmenter = cached_segmenter("oracle", None)
            self.kind = MASKS_KIND
        else:
            self.segmenter = MemoSegmenter(cached_segmenter(kind, None if weights is None else str(weights), off))
            self.kind = self.segmenter.name  # "classical" when yolo fell back for lack of weights
        self.smooth = smooth and "smoothing" not in off
        self.cfg = extract_config(off, cfg)
        self.needle, self.shadow = _Track(), _Track()
        self.timings_ms: dict[str, float] = {}
        self.last_image: np.ndarray | None = None  # the last frame's image, for the dashboard
        self.last_masks: dict[str, np.ndarray] | None = None  # the segmenter's, for the dashboard
        self.free_needle_line: Line2D | None = None  # this frame's, unsmoothed and unconstrained

    @property
    def reused(self) -> bool:
        """Whether the last frame's segmentation was kept from a frame identical to it."""
        return isinstance(self.segmenter, MemoSegmenter) and self.segmenter.reused

    def reset(self) -> None:
        self.needle.reset()
        self.shadow.reset()

    def _focus(self, marks: Marks) -> Focus:
        """Where the two-stage segmenter's fine pass may look: the marked light tip, and the last
        frame's smoothed needle and shadow tips while they are tracked."""
        light = marks.points["light_tip"]
        n, s = self.needle.last, self.shadow.last
        return Focus(light.px if light.visible else None, None if n is None else n.point_px,
                     None if n is None else n.direction, None if s is None else s.point_px)

    def perceive(self, image: np.ndarray, marks: Marks, trocar_px: np.ndarray | None = None,
                 masks: dict[str, np.ndarray] | None = None) -> Features:
        """One frame's features: ``image`` (H, W, 3) uint8 RGB, the operator's ``marks``, the trocar
        estimate so far; ``masks``: the frame's true masks (read by the ``oracle-masks`` kind only)."""
        t1 = time.perf_counter()
        seg = self.segmenter.segment(image, masks, self._focus(marks))
        t2 = time.perf_counter()
        needle, f = frame_features(seg, marks.points, marks.target_type, trocar_px, self.cfg, self.needle.last,
                                   image, self.segmenter.gap_excess_px)
        # The trocar estimator must see the line as the mask gives it, not one already forced
        # through its own estimate.
        self.free_needle_line = None if needle is None else needle.free_line or needle.line
        if self.smooth:
            n_tip, n_line = self.needle.update(f.needle_tip_px, f.needle_line)
            s_tip, s_line = self.shadow.update(f.needle_shadow_tip_px, f.needle_shadow_line)
            f = replace(f, needle_tip_px=n_tip, needle_line=n_line,
                        needle_shadow_tip_px=s_tip, needle_shadow_line=s_line)
        else:
            self.needle.last = f.needle_line
        t3 = time.perf_counter()
        self.last_image = image
        self.last_masks = seg.masks
        self.timings_ms = {"segment": (t2 - t1) * 1e3, "features": (t3 - t2) * 1e3, "perceive": (t3 - t1) * 1e3}
        return f
