"""A classical OpenCV segmenter: colour and darkness thresholds, morphology, connected components.

No weights, so it is also the fallback when no YOLO weights are present. The fundus is strongly
red and the steel needle grey, so the needle is the large elongated blob of bright low-chroma
pixels; the shadow is what is much darker than the local illumination (a grey closing of the
image at 1/8 scale, which fills in anything thinner than ~240 px), inside the lit window.
The light probe's glowing end and the stub of shaft it lights are grey too: they are found and
cut (app.perception.glare), and a needle the probe (or a pale floating target) crosses is joined
across it or carried under it to its tip (app.perception.occluded).
Work is done at half resolution for speed and the masks are scaled back up.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import cv2
import numpy as np

from app.perception.blobs import best_bar, disc, upscale_mask
from app.perception.glare import GlareParams, ProbeEnd
from app.perception.occluded import JoinParams
from app.perception.past_probe import (
    MAX_GREY_CHROMA,
    WORK_PX,
    WorkImage,
    find_probe,
    needle_past_probe,
)
from app.perception.segmentation import Focus, Segmentation
from app.perception.window import bright_hull, scaled_hull

TINY_DIV = 4  # the illumination and the window are estimated at WORK_PX / TINY_DIV


@dataclass(frozen=True)
class ClassicalParams:
    max_needle_chroma: float = MAX_GREY_CHROMA  # (max - min) / max of a grey pixel
    min_needle_value: float = 30.0  # 8-bit; the dark light probe stays below
    min_needle_blue: float = 0.88  # blue / max(red, green) of steel
    min_needle_blue_green: float = 0.96  # blue / green of steel
    max_shadow_ratio: float = 0.45  # shadowed / local illumination
    min_lit_value: float = 22.0  # the local illumination must be at least this to see a shadow
    min_shadow_chroma: float = 0.4  # a shadow is darkened red fundus; the light probe is dark grey
    min_elongation: float = 2.0
    min_shadow_half_width_px: float = 12.0  # full-resolution px (the needle's own is ~22)


def _min_needle_area(width_px: int) -> int:
    """The least needle area (150 px at full resolution) in work px, for an image this wide."""
    return int(150 * (WORK_PX / width_px) ** 2)


class ClassicalSegmenter:
    name = "classical"
    # p95 of the near-retina gap excess with the shadow tip in view: 2.81 px (n 349;
    # `eyels feat-eval --n 1000 --seed 9003 --phase near_shadow --segmenter classical`).
    gap_excess_px = 3.0

    def __init__(self, params: ClassicalParams = ClassicalParams(), glare: GlareParams | None = None,
                 join: JoinParams | None = None) -> None:
        self.p, self.glare, self.join = params, glare or GlareParams(), join or JoinParams()
        self.probe: ProbeEnd | None = None  # the last frame's, in work px (for inspection)

    def _needle(self, work: WorkImage, min_area_px: int) -> tuple[np.ndarray, float]:
        """The needle at work scale: the grey bar, less the light probe's glowing end, joined
        across the probe where the probe's shaft crosses it."""
        p = self.p
        r, g, b, value = work.r, work.g, work.b, work.value
        low_chroma = work.chroma < p.max_needle_chroma * value
        bright = low_chroma & (value > p.min_needle_value)
        # Steel is neutral to bluish; the pale target and its mark are yellowish (blue-poor), and
        # steel is bluer than green (b/g ≥ ~1.02) where a pale mark next to the tip is not (≲ 0.95).
        b32 = b.astype(np.float32)
        steel = (b32 >= p.min_needle_blue * cv2.max(r, g).astype(np.float32)) & (b32 >= p.min_needle_blue_green * g)
        grey = bright & steel
        grey = cv2.morphologyEx(grey.astype(np.uint8), cv2.MORPH_OPEN, disc(1))
        grey = cv2.morphologyEx(grey, cv2.MORPH_CLOSE, disc(3))
        self.probe = find_probe(grey, work, self.glare)
        # What may hide part of the needle besides the probe: a pale target floating in front.
        return needle_past_probe(grey, work, self.probe, lambda m: best_bar(m, p.min_elongation, min_area_px),
                                 self.glare, self.join, covered=bright & ~steel)

    def needle_mask(self, image: np.ndarray, work: WorkImage | None = None) -> tuple[np.ndarray, float]:
        """The needle alone, at full resolution, and its confidence: what a segmenter that found
        no needle asks for (app.perception.yolo_seg), without the shadow's work. ``work``: the
        image's :class:`WorkImage` where the caller already has it (several fallbacks, one frame)."""
        h, w = image.shape[:2]
        needle, conf = self._needle(WorkImage.of(image) if work is None else work, _min_needle_area(w))
        return upscale_mask(needle, (h, w)), conf

    def segment(self, image: np.ndarray, truth: Mapping[str, np.ndarray] | None = None,
                focus: Focus | None = None) -> Segmentation:
        p = self.p
        h, w = image.shape[:2]
        scale = WORK_PX / w
        work = WorkImage.of(image)
        value, chroma = work.value, work.chroma
        needle, needle_conf = self._needle(work, _min_needle_area(w))

        # Local illumination: a grey closing at 1/8 scale with the needle painted out (8-bit:
        # cv2's uint8 morphology and resizing are several times faster than float32).
        v8 = value.astype(np.uint8)
        v8[needle] = 0
        tiny_hw = (round(h * scale) // TINY_DIV, WORK_PX // TINY_DIV)
        tiny = cv2.resize(v8, tiny_hw[::-1], interpolation=cv2.INTER_AREA)
        lit_tiny = cv2.GaussianBlur(cv2.morphologyEx(tiny, cv2.MORPH_CLOSE, disc(15)), (0, 0), 2.0)
        lit = cv2.resize(lit_tiny, value.shape[::-1], interpolation=cv2.INTER_LINEAR).astype(np.float32)
        window, hull = self._window(tiny, value.shape)
        dark = (value < p.max_shadow_ratio * lit) & (lit > p.min_lit_value) & window
        dark &= chroma >= p.min_shadow_chroma * value
        dark &= ~needle
        dark = cv2.morphologyEx(dark.astype(np.uint8), cv2.MORPH_OPEN, disc(2))
        dark = cv2.morphologyEx(dark, cv2.MORPH_CLOSE, disc(2))
        # A shadow is at least as wide as the needle; the window's dark rim is a thin crescent.
        shadow, shadow_conf = best_bar(dark, 1.5, int(800 * scale**2), p.min_shadow_half_width_px * scale)
        up = {"needle": upscale_mask(needle, (h, w)), "needle_shadow": upscale_mask(shadow, (h, w))}
        return Segmentation(up, {"needle": needle_conf, "needle_shadow": shadow_conf}, mask_step_px=1.0 / scale,
                            window_hull=None if hull is None else scaled_hull(hull, w / tiny.shape[1]))

    @staticmethod
    def _window(tiny: np.ndarray, shape_hw: tuple[int, int]) -> tuple[np.ndarray, np.ndarray | None]:
        """The microscope's round window, a little eroded, at ``shape_hw``, and its rim on
        ``tiny``: the convex hull of what is not black (found on the 1/8-scale image, where it
        costs little)."""
        window = np.zeros(tiny.shape, np.uint8)
        hull = bright_hull(tiny, blur_sigma_px=1.5)
        if hull is not None:
            cv2.fillConvexPoly(window, hull, 1)
        window = cv2.resize(window, shape_hw[::-1], interpolation=cv2.INTER_NEAREST)
        return cv2.erode(window, disc(4)).astype(bool), hull

