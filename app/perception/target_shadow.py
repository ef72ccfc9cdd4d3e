"""A floating target's shadow is no part of the needle's.

A floating target casts a small dark disk on the retina, which the operator marks. As the needle's
shadow closes in on it, YOLO's shadow mask takes the disk in too, with the paler penumbra between
(traced on yolo seeds 299455047, 503606822, 651105937 and 1720723810, where the mask's end lay on
the disk 40-70 px short of the needle shadow's true end). The shadow's tip then reads at the
target's shadow and "paper" hands off 1.5-2 mm above the target. So near the marked point the mask
is re-decided on the image: shadow only where it is darker than half-way between the shadow and
the lit fundus beside it. A piece that then holds the marked point, apart from the needle's
shadow, is the target's shadow and is dropped. Where the two stay one dark blob, the needle's
shadow does reach the target's, and the mask is left as it was.
"""

from __future__ import annotations

import cv2
import numpy as np

from app.perception.refine import RefineConfig, split_band

WINDOW_PX = 90  # half-size of the square around the marked point that is re-decided
LIT_PX = 10  # how far around the mask the lit fundus is sampled for the split
NEAR_PX = 4  # a piece within this of the marked point holds it


def _window(shape_hw: tuple[int, ...], centre_px: np.ndarray) -> tuple[slice, slice] | None:
    h, w = shape_hw[:2]
    cu, cv = int(round(float(centre_px[0]))), int(round(float(centre_px[1])))
    u0, u1, v0, v1 = max(cu - WINDOW_PX, 0), min(cu + WINDOW_PX + 1, w), max(cv - WINDOW_PX, 0), min(cv + WINDOW_PX + 1, h)
    return None if u0 >= u1 or v0 >= v1 else (slice(v0, v1), slice(u0, u1))


def apart_from_target_shadow(shadow: np.ndarray, needle: np.ndarray, image: np.ndarray,
                             target_shadow_px: np.ndarray | None) -> np.ndarray:
    """``shadow`` (bool mask) without the target's shadow where the image shows the two apart."""
    if target_shadow_px is None or not np.all(np.isfinite(target_shadow_px)):
        return shadow
    box = _window(shadow.shape, target_shadow_px)
    if box is None or not shadow[box].any():
        return shadow
    coarse = shadow[box]
    band = cv2.dilate(coarse.astype(np.uint8), cv2.getStructuringElement(
        cv2.MORPH_ELLIPSE, (2 * LIT_PX + 1, 2 * LIT_PX + 1))).astype(bool) & ~needle[box]
    dark = split_band(255 - image[box].max(axis=2), band, RefineConfig())
    if dark is None:
        return shadow
    out = shadow.copy()
    out[box] = coarse & dark
    n, labels = cv2.connectedComponents(out.astype(np.uint8), connectivity=8)
    if n <= 2:  # one piece (or none): nothing to tell apart
        return shadow
    v0, u0 = box[0].start, box[1].start
    cu, cv = float(target_shadow_px[0]) - u0, float(target_shadow_px[1]) - v0
    vv, uu = np.mgrid[0:coarse.shape[0], 0:coarse.shape[1]]
    near = (uu - cu) ** 2 + (vv - cv) ** 2 <= NEAR_PX**2
    held = np.unique(labels[box][near & out[box]])
    held = held[held > 0]
    if held.size != 1:
        return shadow
    sizes = np.bincount(labels.ravel())
    sizes[0] = 0
    if int(np.argmax(sizes)) == int(held[0]):  # the target's piece is the biggest: not a disk apart
        return shadow
    out[labels == held[0]] = False
    return out
