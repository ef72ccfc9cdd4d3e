"""The microscope's round window: where the image can show anything at all.

Beyond the limbus the image is black; inside it a deep shadow can be as black. The window is
convex, so it is the convex hull of what is not black (found on a small copy, where it costs
little): a shadow inside it is inside the hull.
"""

from __future__ import annotations

import cv2
import numpy as np

SMALL_PX = 256  # width of the copy the window is found on
BLACK = 12  # 8-bit value (averaged over a small-copy pixel) below which a pixel shows nothing


def bright_hull(small_value: np.ndarray, blur_sigma_px: float = 0.0) -> np.ndarray | None:
    """The window on a small brightness image: the convex hull (int points, its px) of what is
    brighter than ``BLACK``, after an optional blur; None if nothing is."""
    if blur_sigma_px > 0.0:
        small_value = cv2.GaussianBlur(small_value, (0, 0), blur_sigma_px)
    contours, _ = cv2.findContours((small_value > BLACK).astype(np.uint8), cv2.RETR_EXTERNAL,
                                   cv2.CHAIN_APPROX_SIMPLE)
    return cv2.convexHull(np.concatenate(contours)) if contours else None


def window_mask(image: np.ndarray, erode_px: int = 0) -> np.ndarray:
    """(H, W) bool: inside the window, ``erode_px`` in from its rim (all True if nothing is black)."""
    h, w = image.shape[:2]
    small_hw = (max(round(h * SMALL_PX / w), 1), SMALL_PX)
    small = cv2.resize(image, small_hw[::-1], interpolation=cv2.INTER_AREA)  # then the channel max: cheap
    if small.ndim == 3:
        small = small.max(axis=2)
    found = bright_hull(small)  # no blur: INTER_AREA has averaged the sensor noise away
    if found is None:
        return np.zeros((h, w), bool)
    f = w / SMALL_PX
    hull = (found.astype(np.float64) + 0.5) * f - 0.5  # pixel centres
    out = np.zeros((h, w), np.uint8)
    cv2.fillConvexPoly(out, np.round(hull).astype(np.int32), 1)
    if erode_px > 0:
        k = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * erode_px + 1, 2 * erode_px + 1))
        out = cv2.erode(out, k)
    return out.astype(bool)
