"""Blob helpers shared by the segmenters: the best bar-shaped blob of a mask, and nearness tests."""

from __future__ import annotations

from functools import lru_cache

import cv2
import numpy as np


def best_bar(mask: np.ndarray, min_elongation: float, min_area: int,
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
        if min_half_width_px > 0.0 and inscribed_radius(out, c) < min_half_width_px:
            out[:] = 0
            continue
        return out.astype(bool), float(np.clip(0.5 + 0.1 * elong, 0.0, 0.95))
    return out.astype(bool), 0.0


def any_near(mask: np.ndarray, centre_px: np.ndarray, reach_px: float) -> bool:
    """Whether ``mask`` has a pixel in the square of half-side ``reach_px`` around a point."""
    x, y, r = int(centre_px[0]), int(centre_px[1]), int(reach_px)
    return bool(mask[max(y - r, 0): y + r + 1, max(x - r, 0): x + r + 1].any())


@lru_cache(maxsize=16)
def disc(radius_px: int) -> np.ndarray:
    """The elliptic structuring element 2·``radius_px`` + 1 wide (one per radius: do not write to it)."""
    return cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * radius_px + 1, 2 * radius_px + 1))


def square_around(shape_hw: tuple[int, ...], centre_px: np.ndarray, half_px: int) -> tuple[slice, slice] | None:
    """Rows and columns of the square of half-side ``half_px`` around a point (rounded to a pixel),
    clipped to the frame; None where none of it is in the frame."""
    h, w = shape_hw[:2]
    cu, cv = int(round(float(centre_px[0]))), int(round(float(centre_px[1])))
    u0, u1, v0, v1 = max(cu - half_px, 0), min(cu + half_px + 1, w), max(cv - half_px, 0), min(cv + half_px + 1, h)
    return None if u0 >= u1 or v0 >= v1 else (slice(v0, v1), slice(u0, u1))


def inscribed_radius(filled: np.ndarray, contour: np.ndarray) -> float:
    """The largest disc inside a filled blob (px), from the distance transform in its box."""
    x, y, w, h = cv2.boundingRect(contour)
    roi = np.pad(filled[y: y + h, x: x + w], 1)
    return float(cv2.distanceTransform(roi, cv2.DIST_L2, 3).max())


def upscale_mask(mask: np.ndarray, shape_hw: tuple[int, int]) -> np.ndarray:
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
