"""The microscope's round window: where the image can show anything at all.

Beyond the limbus the image is black; inside it a deep shadow can be as black. The window is
convex, so it is the convex hull of what is not black (found on a small copy, where it costs
little): a shadow inside it is inside the hull.
"""

from __future__ import annotations

import cv2
import numpy as np

from app.perception.blobs import disc
from app.perception.pixels import max_channel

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


def scaled_hull(hull_small: np.ndarray, factor: float) -> np.ndarray:
    """A hull found on a copy ``factor`` times smaller, as (K, 2) float px of the full image
    (pixel centres)."""
    return (hull_small.reshape(-1, 2).astype(np.float64) + 0.5) * factor - 0.5


def window_hull(image: np.ndarray) -> np.ndarray | None:
    """The window's rim: a convex polygon (K, 2), float px of ``image``; None if all is black."""
    w = image.shape[1]
    small_hw = (max(round(image.shape[0] * SMALL_PX / w), 1), SMALL_PX)
    small = cv2.resize(image, small_hw[::-1], interpolation=cv2.INTER_AREA)
    found = bright_hull(max_channel(small))  # no blur: INTER_AREA has averaged the sensor noise away
    return None if found is None else scaled_hull(found, w / SMALL_PX)


def hull_mask(hull: np.ndarray | None, shape_hw: tuple[int, int], erode_px: int = 0) -> np.ndarray:
    """(H, W) bool: inside ``hull`` (:func:`window_hull`), ``erode_px`` in from its rim."""
    h, w = shape_hw
    if hull is None:
        return np.zeros((h, w), bool)
    out = np.zeros((h, w), np.uint8)
    cv2.fillConvexPoly(out, np.round(hull).astype(np.int32), 1)
    if erode_px > 0:
        out = cv2.erode(out, disc(erode_px))
    return out.astype(bool)


def window_mask(image: np.ndarray, erode_px: int = 0) -> np.ndarray:
    """(H, W) bool: inside the window, ``erode_px`` in from its rim (all False if all is black)."""
    return hull_mask(window_hull(image), image.shape[:2], erode_px)


def depth_in_hull_px(points_px: np.ndarray, hull: np.ndarray) -> np.ndarray:
    """How far inside the convex polygon ``hull`` each of ``points_px`` (N, 2) lies (negative
    outside): the distance to its nearest edge's line."""
    a = np.asarray(hull, float).reshape(-1, 2)
    e = np.roll(a, -1, axis=0) - a
    length = np.hypot(e[:, 0], e[:, 1])
    keep = length > 1e-9
    a, e, length = a[keep], e[keep], length[keep]
    normal = np.stack([-e[:, 1], e[:, 0]], axis=1) / length[:, None]
    inward = np.sign(((a.mean(axis=0) - a) * normal).sum(axis=1, keepdims=True))
    normal *= np.where(inward == 0, 1.0, inward)
    rel = np.asarray(points_px, float)[:, None, :] - a[None]
    return (rel * normal[None]).sum(axis=2).min(axis=1)


def rim_span_share(contour_px: np.ndarray, direction: np.ndarray, hull: np.ndarray, rim_px: float) -> float:
    """The share of a blob's length, along ``direction``, over which its outline (N, 2) runs on
    the window's rim (within ``rim_px`` inside ``hull``): near 1 when the rim cut the blob along
    its length, so that its long side is the cut and not the blob's own shape."""
    pts = np.asarray(contour_px, float).reshape(-1, 2)
    t = pts @ np.asarray(direction, float)
    length = float(t.max() - t.min())
    # A point nearer the hull's centroid than its inner radius less rim_px is off the rim, so only
    # the others are measured (an edge's line is at most as much nearer a point as the centroid
    # is): a blob inside the window costs no (points x edges) product, ~1 ms a frame.
    a = np.asarray(hull, float).reshape(-1, 2)
    c = a.mean(axis=0)
    inner_px = float(depth_in_hull_px(c[None], a)[0])
    on_rim = np.zeros(len(pts), bool)
    near = np.hypot(*(pts - c).T) >= inner_px - rim_px
    if near.any():
        on_rim[near] = depth_in_hull_px(pts[near], a) <= rim_px
    if length <= 0.0 or np.count_nonzero(on_rim) < 2:
        return 0.0
    return float(t[on_rim].max() - t[on_rim].min()) / length
