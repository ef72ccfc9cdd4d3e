"""A classical OpenCV segmenter: colour and darkness thresholds, morphology, connected components.

No weights, so it is also the fallback when no YOLO weights are present. The fundus is strongly
red and the steel needle grey, so the needle is the large elongated blob of bright low-chroma
pixels; the shadow is what is much darker than the local illumination (a grey closing of the
image at 1/8 scale, which fills in anything thinner than ~120 px), inside the lit window.
Work is done at half resolution for speed and the masks are scaled back up.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import cv2
import numpy as np

from app.perception.segmentation import Segmentation

WORK_PX = 512  # processing width


@dataclass(frozen=True)
class ClassicalParams:
    max_needle_chroma: float = 0.35  # (max - min) / max of a grey pixel
    min_needle_value: float = 30.0  # 8-bit; the dark light probe stays below
    min_needle_blue: float = 0.88  # blue / max(red, green) of steel
    max_shadow_ratio: float = 0.45  # shadowed / local illumination
    min_lit_value: float = 22.0  # the local illumination must be at least this to see a shadow
    min_shadow_chroma: float = 0.4  # a shadow is darkened red fundus; the light probe is dark grey
    min_elongation: float = 2.0


def _kernel(px: int) -> np.ndarray:
    return cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (px, px))


def _best_component(mask: np.ndarray, min_elongation: float, min_area: int) -> tuple[np.ndarray, float]:
    """The largest elongated blob (a bar), filled, with a 0..1 shape confidence.

    Outer contours rather than connected-component labelling: several times faster here.
    """
    contours, _ = cv2.findContours(mask.astype(np.uint8), cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
    out = np.zeros(mask.shape, np.uint8)
    for c in sorted(contours, key=cv2.contourArea, reverse=True):
        if cv2.contourArea(c) < min_area:
            break
        (_, _), (w, h), _ = cv2.minAreaRect(c)
        elong = max(w, h) / max(min(w, h), 1.0)
        if elong >= min_elongation:
            cv2.drawContours(out, [c], -1, 1, cv2.FILLED)
            return out.astype(bool), float(np.clip(0.5 + 0.1 * elong, 0.0, 0.95))
    return out.astype(bool), 0.0


class ClassicalSegmenter:
    name = "classical"

    def __init__(self, params: ClassicalParams = ClassicalParams()) -> None:
        self.p = params

    def segment(self, image: np.ndarray, truth: Mapping[str, np.ndarray] | None = None) -> Segmentation:
        p = self.p
        h, w = image.shape[:2]
        scale = WORK_PX / w
        small = cv2.resize(image, (WORK_PX, round(h * scale)), interpolation=cv2.INTER_AREA)
        r, g, b = cv2.split(small)  # channel-wise cv2 max/min: numpy's axis=2 reduce is slow
        value = cv2.max(cv2.max(r, g), b).astype(np.float32)
        chroma = value - cv2.min(cv2.min(r, g), b).astype(np.float32)
        grey = (chroma < p.max_needle_chroma * value) & (value > p.min_needle_value)
        # Steel is neutral to bluish; the pale target and its mark are yellowish (blue-poor).
        grey &= b.astype(np.float32) >= p.min_needle_blue * cv2.max(r, g).astype(np.float32)
        grey = cv2.morphologyEx(grey.astype(np.uint8), cv2.MORPH_OPEN, _kernel(3))
        grey = cv2.morphologyEx(grey, cv2.MORPH_CLOSE, _kernel(7))
        needle, needle_conf = _best_component(grey, p.min_elongation, int(150 * scale**2))

        # Local illumination: a grey closing at 1/8 scale with the needle painted out.
        v = value.copy()
        v[needle] = 0
        tiny = cv2.resize(v, (WORK_PX // 4, round(h * scale) // 4), interpolation=cv2.INTER_AREA)
        lit_tiny = cv2.morphologyEx(tiny, cv2.MORPH_CLOSE, _kernel(31))
        lit_tiny = cv2.GaussianBlur(lit_tiny, (0, 0), 2.0)
        lit = cv2.resize(lit_tiny, value.shape[::-1], interpolation=cv2.INTER_LINEAR)
        window = self._window(value)
        dark = (value < p.max_shadow_ratio * lit) & (lit > p.min_lit_value) & window
        dark &= chroma >= p.min_shadow_chroma * value
        dark &= ~needle
        dark = cv2.morphologyEx(dark.astype(np.uint8), cv2.MORPH_OPEN, _kernel(5))
        dark = cv2.morphologyEx(dark, cv2.MORPH_CLOSE, _kernel(5))
        shadow, shadow_conf = _best_component(dark, 1.5, int(800 * scale**2))
        up = {name: cv2.resize(m.astype(np.uint8), (w, h), interpolation=cv2.INTER_LINEAR) > 0
              for name, m in (("needle", needle), ("needle_shadow", shadow))}
        return Segmentation(up, {"needle": needle_conf, "needle_shadow": shadow_conf})

    @staticmethod
    def _window(value: np.ndarray) -> np.ndarray:
        """The microscope's round window: the convex hull of what is not black, a little eroded."""
        bright = (cv2.GaussianBlur(value, (0, 0), 3.0) > 12).astype(np.uint8)
        contours, _ = cv2.findContours(bright, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
        window = np.zeros_like(bright)
        if contours:
            hull = cv2.convexHull(np.concatenate(contours))
            cv2.fillConvexPoly(window, hull, 1)
            window = cv2.erode(window, _kernel(9))
        return window.astype(bool)
