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

from app.perception.glare import GlareParams, ProbeEnd, glow_centre, probe_cut, probe_end
from app.perception.occluded import JoinParams, extend_under_probe, join_across_probe
from app.perception.segmentation import Segmentation
from app.perception.window import bright_hull, scaled_hull

WORK_PX = 512  # processing width
TINY_DIV = 4  # the illumination and the window are estimated at WORK_PX / TINY_DIV


@dataclass(frozen=True)
class ClassicalParams:
    max_needle_chroma: float = 0.35  # (max - min) / max of a grey pixel
    min_needle_value: float = 30.0  # 8-bit; the dark light probe stays below
    min_needle_blue: float = 0.88  # blue / max(red, green) of steel
    min_needle_blue_green: float = 0.96  # blue / green of steel
    max_shadow_ratio: float = 0.45  # shadowed / local illumination
    min_lit_value: float = 22.0  # the local illumination must be at least this to see a shadow
    min_shadow_chroma: float = 0.4  # a shadow is darkened red fundus; the light probe is dark grey
    min_elongation: float = 2.0
    min_shadow_half_width_px: float = 12.0  # full-resolution px (the needle's own is ~22)


def _kernel(px: int) -> np.ndarray:
    return cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (px, px))


def _best_component(mask: np.ndarray, min_elongation: float, min_area: int,
                    min_half_width_px: float = 0.0) -> tuple[np.ndarray, float]:
    """The largest elongated blob (a bar), filled, with a 0..1 shape confidence; with
    ``min_half_width_px``, only a blob at least that thick somewhere (its inscribed radius).

    Outer contours rather than connected-component labelling: several times faster here.
    """
    contours, _ = cv2.findContours(mask.astype(np.uint8), cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
    out = np.zeros(mask.shape, np.uint8)
    for c in sorted(contours, key=cv2.contourArea, reverse=True):
        if cv2.contourArea(c) < min_area:
            break
        (_, _), (w, h), _ = cv2.minAreaRect(c)
        elong = max(w, h) / max(min(w, h), 1.0)
        if elong < min_elongation:
            continue
        cv2.drawContours(out, [c], -1, 1, cv2.FILLED)
        if min_half_width_px > 0.0 and _inscribed_radius(out, c) < min_half_width_px:
            out[:] = 0
            continue
        return out.astype(bool), float(np.clip(0.5 + 0.1 * elong, 0.0, 0.95))
    return out.astype(bool), 0.0


def _any_near(mask: np.ndarray, centre_px: np.ndarray, reach_px: float) -> bool:
    """Whether ``mask`` has a pixel in the square of half-side ``reach_px`` around a point."""
    x, y, r = int(centre_px[0]), int(centre_px[1]), int(reach_px)
    return bool(mask[max(y - r, 0): y + r + 1, max(x - r, 0): x + r + 1].any())


def _inscribed_radius(filled: np.ndarray, contour: np.ndarray) -> float:
    """The largest disc inside a filled blob (px), from the distance transform in its box."""
    x, y, w, h = cv2.boundingRect(contour)
    roi = np.pad(filled[y: y + h, x: x + w], 1)
    return float(cv2.distanceTransform(roi, cv2.DIST_L2, 3).max())


class ClassicalSegmenter:
    name = "classical"
    # p95 of the near-retina gap excess with the shadow tip in view: 2.81 px (n 349;
    # `eyels feat-eval --n 1000 --seed 9003 --phase near_shadow --segmenter classical`).
    gap_excess_px = 3.0

    def __init__(self, params: ClassicalParams = ClassicalParams(), glare: GlareParams | None = None,
                 join: JoinParams | None = None) -> None:
        self.p, self.glare, self.join = params, glare or GlareParams(), join or JoinParams()
        self.probe: ProbeEnd | None = None  # the last frame's, in work px (for inspection)

    def _needle(self, r: np.ndarray, g: np.ndarray, b: np.ndarray, value: np.ndarray, chroma: np.ndarray,
                min_area_px: int) -> tuple[np.ndarray, float]:
        """The needle at work scale: the grey bar, less the light probe's glowing end, joined
        across the probe where the probe's shaft crosses it."""
        p = self.p
        low_chroma = chroma < p.max_needle_chroma * value
        bright = low_chroma & (value > p.min_needle_value)
        # Steel is neutral to bluish; the pale target and its mark are yellowish (blue-poor), and
        # steel is bluer than green (b/g ≥ ~1.02) where a pale mark next to the tip is not (≲ 0.95).
        b32 = b.astype(np.float32)
        steel = (b32 >= p.min_needle_blue * cv2.max(r, g).astype(np.float32)) & (b32 >= p.min_needle_blue_green * g)
        grey = bright & steel
        grey = cv2.morphologyEx(grey.astype(np.uint8), cv2.MORPH_OPEN, _kernel(3))
        grey = cv2.morphologyEx(grey, cv2.MORPH_CLOSE, _kernel(7))
        # The probe is unlit: dark grey, below the lit needle, except where its own glow lifts it.
        unlit = low_chroma & (value >= self.glare.probe_min_value) & (value <= self.glare.probe_max_value)
        centre = glow_centre(cv2.min(cv2.min(r, g), b), self.glare)
        self.probe = None
        if centre is not None and _any_near(grey, centre, self.glare.cut_length_px + 2 * self.glare.max_half_width_px):
            self.probe = probe_end(centre, unlit, self.glare)  # only where its end can touch the needle
        # What may hide part of the needle: the unlit probe, and a pale target floating in front.
        covered = unlit | (bright & ~steel)
        if self.probe is not None:
            cut = probe_cut(grey.shape, self.probe, self.glare) > 0
            grey[cut] = 0
            covered = covered | cut
        needle, conf = _best_component(grey, p.min_elongation, min_area_px)
        if needle.any():
            bar = join_across_probe(needle.astype(np.uint8), grey, covered, self.join)
            if self.probe is not None:
                bar = extend_under_probe(bar, cut, value, self.probe.tip_px)
            needle = bar > 0
        return needle, conf

    def segment(self, image: np.ndarray, truth: Mapping[str, np.ndarray] | None = None) -> Segmentation:
        p = self.p
        h, w = image.shape[:2]
        scale = WORK_PX / w
        small = cv2.resize(image, (WORK_PX, round(h * scale)), interpolation=cv2.INTER_AREA)
        r, g, b = cv2.split(small)  # channel-wise cv2 max/min: numpy's axis=2 reduce is slow
        value = cv2.max(cv2.max(r, g), b).astype(np.float32)
        chroma = value - cv2.min(cv2.min(r, g), b).astype(np.float32)
        needle, needle_conf = self._needle(r, g, b, value, chroma, int(150 * scale**2))

        # Local illumination: a grey closing at 1/8 scale with the needle painted out (8-bit:
        # cv2's uint8 morphology and resizing are several times faster than float32).
        v8 = value.astype(np.uint8)
        v8[needle] = 0
        tiny_hw = (round(h * scale) // TINY_DIV, WORK_PX // TINY_DIV)
        tiny = cv2.resize(v8, tiny_hw[::-1], interpolation=cv2.INTER_AREA)
        lit_tiny = cv2.GaussianBlur(cv2.morphologyEx(tiny, cv2.MORPH_CLOSE, _kernel(31)), (0, 0), 2.0)
        lit = cv2.resize(lit_tiny, value.shape[::-1], interpolation=cv2.INTER_LINEAR).astype(np.float32)
        window, hull = self._window(tiny, value.shape)
        dark = (value < p.max_shadow_ratio * lit) & (lit > p.min_lit_value) & window
        dark &= chroma >= p.min_shadow_chroma * value
        dark &= ~needle
        dark = cv2.morphologyEx(dark.astype(np.uint8), cv2.MORPH_OPEN, _kernel(5))
        dark = cv2.morphologyEx(dark, cv2.MORPH_CLOSE, _kernel(5))
        # A shadow is at least as wide as the needle; the window's dark rim is a thin crescent.
        shadow, shadow_conf = _best_component(dark, 1.5, int(800 * scale**2), p.min_shadow_half_width_px * scale)
        up = {"needle": _upscale(needle, (h, w)), "needle_shadow": _upscale(shadow, (h, w))}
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
        return cv2.erode(window, _kernel(9)).astype(bool), hull


def _upscale(mask: np.ndarray, shape_hw: tuple[int, int]) -> np.ndarray:
    """A work-scale mask at full resolution, resampled only inside its bounding box."""
    out = np.zeros(shape_hw, bool)
    x, y, w, h = cv2.boundingRect(mask.astype(np.uint8))
    if w == 0 or h == 0:
        return out
    f = shape_hw[1] / mask.shape[1]
    x0, y0, x1, y1 = max(x - 1, 0), max(y - 1, 0), min(x + w + 1, mask.shape[1]), min(y + h + 1, mask.shape[0])
    crop = mask[y0:y1, x0:x1].astype(np.uint8)
    # Pixel centres: work pixel i covers full pixels [f·i, f·(i+1)), so the crop maps onto them exactly.
    X0, Y0 = round(x0 * f), round(y0 * f)
    X1, Y1 = min(round(x1 * f), shape_hw[1]), min(round(y1 * f), shape_hw[0])
    out[Y0:Y1, X0:X1] = cv2.resize(crop, (X1 - X0, Y1 - Y0), interpolation=cv2.INTER_LINEAR) > 0
    return out
