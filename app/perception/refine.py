"""Coarse segmentation masks redrawn on the image's own pixels, at full resolution.

YOLO's masks are built from prototypes at 1/4 of its 320-px input: one mask cell is ~13 px of
the 1024-px frame, which is the size of the tip-to-shadow gap in the last millimetre above the
retina (a coarse mask there reads ~22 px where the truth is 7 px). The model is good at *which*
pixels are needle or shadow near enough; the image says exactly *where* their edges are. So in a
band around each coarse mask the pixels are split in two by a threshold fitted to that band: the
needle is what is grey (steel) rather than red (fundus), the shadow what is dark.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import cv2
import numpy as np

from app.perception.pixels import max_channel
from app.perception.segmentation import Segmentation
from app.perception.window import hull_mask, window_hull

BLUE_SHARE = 0.88  # blue / max(red, green) at or above which a pixel may be steel


@dataclass(frozen=True)
class RefineConfig:
    band_px: int = 8  # how far (full-resolution px) an edge may lie outside the coarse mask
    core_px: int = 6  # and inside it: deeper than this, the coarse mask is kept as it is
    min_band_pixels: int = 200  # fewer than this: too little to fit a threshold, keep the mask
    min_split: float = 25.0  # 8-bit: the two classes' medians must differ this much to trust the split
    # A shadow's redrawn mask is opened with a square of this radius (px): the dark edge of the steel
    # beside it reads as shadow in a 1-2 px sliver, and one that touches the shadow's end moves
    # that end along the needle (traced on yolo seed 1457523177: the shadow tip flipped by 22 px
    # between two frames 0.01 mm apart, so the safety rule and the approach took turns until the
    # step limit). A needle shadow is about the needle's width, 0.64 mm: tens of px.
    shadow_open_radius_px: int = 1


def _crop(mask: np.ndarray, pad: int) -> tuple[slice, slice] | None:
    x, y, w, h = cv2.boundingRect(mask.astype(np.uint8))
    if w == 0 or h == 0:
        return None
    H, W = mask.shape
    return slice(max(y - pad, 0), min(y + h + pad, H)), slice(max(x - pad, 0), min(x + w + pad, W))


def _kernel(radius_px: int) -> np.ndarray:
    return cv2.getStructuringElement(cv2.MORPH_RECT, (2 * radius_px + 1, 2 * radius_px + 1))


def split_band(score: np.ndarray, band: np.ndarray, cfg: RefineConfig, level: float = 0.5) -> np.ndarray | None:
    """Pixels of ``band`` whose uint8 ``score`` is above ``level`` of the way from the median of the
    lower of the two classes Otsu splits the band into to the higher's (default half-way); None if
    they are not clearly different."""
    values = score[band]
    if values.size < cfg.min_band_pixels:
        return None
    thr, _ = cv2.threshold(values.reshape(-1, 1), 0, 255, cv2.THRESH_BINARY + cv2.THRESH_OTSU)
    hi, lo = values[values > thr], values[values <= thr]
    if hi.size == 0 or lo.size == 0:
        return None
    hi_mid, lo_mid = float(np.median(hi)), float(np.median(lo))
    if hi_mid - lo_mid < cfg.min_split:
        return None
    # The edge of a blurred boundary is where it is half-way between its two sides (the middle of
    # a shadow's penumbra); Otsu's threshold leans toward the wider class.
    return band & (score > lo_mid + level * (hi_mid - lo_mid))


def _redraw(coarse: np.ndarray, score: np.ndarray, cfg: RefineConfig, outside: np.ndarray,
            exclude: np.ndarray | None = None, open_radius_px: int = 0) -> np.ndarray:
    """``coarse`` with its edge band re-decided on ``score`` (high = this class), in its crop;
    nothing ``outside`` the window, nothing ``exclude``d added, nothing thinner than ``2 open_radius_px + 1``."""
    coarse = coarse & ~outside  # a coarse cell reaching past the window's rim
    core = cv2.erode(coarse.astype(np.uint8), _kernel(cfg.core_px)).astype(bool)
    band = cv2.dilate(coarse.astype(np.uint8), _kernel(cfg.band_px)).astype(bool) & ~core & ~outside
    if exclude is not None:
        band &= ~exclude
    edge = split_band(score, band, cfg)
    if edge is None:
        return coarse
    out = core | edge
    if open_radius_px > 0:
        out = cv2.morphologyEx(out.astype(np.uint8), cv2.MORPH_OPEN, _kernel(open_radius_px)).astype(bool)
    # Keep what touches the coarse mask: a band pixel alone beyond it (a vessel, the window's
    # rim) is not this class.
    _, labels = cv2.connectedComponents(out.astype(np.uint8), connectivity=8)
    keep = np.unique(labels[coarse & out])
    return np.isin(labels, keep[keep > 0])


def _greyness(rgb: np.ndarray) -> np.ndarray:
    """uint8: 255 for neutral steel, low for the red fundus and for anything yellowish (the pale
    target and its mark are blue-poor, steel is neutral to bluish)."""
    r, g, b = cv2.split(rgb)
    hi = cv2.max(r, g)
    value, low = cv2.max(hi, b), cv2.min(cv2.min(r, g), b)
    grey = 255.0 - cv2.divide(cv2.subtract(value, low), value, scale=255.0, dtype=cv2.CV_32F)
    grey[b.astype(np.float32) < BLUE_SHARE * hi] = 0.0
    return grey.astype(np.uint8)


def refine(seg: Segmentation, image: np.ndarray, cfg: RefineConfig = RefineConfig(),
           hull: Callable[[], np.ndarray | None] | None = None) -> Segmentation:
    """``seg`` with needle and shadow masks redrawn on ``image``'s pixels (full resolution).
    ``hull``: gives ``image``'s :func:`window_hull`, where it is being found already."""
    masks = dict(seg.masks)
    if not any(m.any() for m in masks.values()):
        return seg
    hull = window_hull(image) if hull is None else hull()
    outside = ~hull_mask(hull, image.shape[:2])  # the masks end at the window's rim
    pad = cfg.band_px + 1
    needle = masks["needle"]
    box = _crop(needle, pad)
    if box is not None:
        crop = image[box]
        out = np.zeros_like(needle)
        out[box] = _redraw(needle[box], _greyness(crop), cfg, outside[box])
        masks["needle"] = out
    shadow = masks["needle_shadow"]
    box = _crop(shadow, pad)
    if box is not None:
        crop = image[box]
        darkness = 255 - max_channel(crop)
        out = np.zeros_like(shadow)
        out[box] = _redraw(shadow[box], darkness, cfg, outside[box], exclude=masks["needle"][box],
                           open_radius_px=cfg.shadow_open_radius_px)
        masks["needle_shadow"] = out
    return Segmentation(masks, dict(seg.confidence), mask_step_px=1.0, refined=True, window_hull=hull)
