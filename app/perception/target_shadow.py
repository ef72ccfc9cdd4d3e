"""A floating target's shadow is no part of the needle's.

A floating target casts a small dark disk on the retina, which the operator marks. As the needle's
shadow closes in on it, YOLO's shadow mask takes the disk in too, with the paler penumbra between
(traced on yolo seeds 299455047, 503606822, 651105937 and 1720723810, where the mask's end lay on
the disk 40-70 px short of the needle shadow's true end). The shadow's tip then reads at the
target's shadow and "paper" handed off 1.4-2.0 mm above the target. So near the marked point the mask
is re-decided on the image: shadow only where it is darker than half-way between the shadow and
the lit fundus beside it. A piece that then holds the marked point, apart from the needle's
shadow, is the target's shadow and is dropped. Where the two stay one dark blob, the needle's
shadow does reach the target's, and the mask is left as it was. A neck paler than the two
shadows between them is penumbra where their blurred edges meet, not a reach (traced on yolo seeds
1380032418, 503606822 and 1155699143: the half-way split kept a ~10 px wide neck, the shadow's tip
read on the target's shadow 35-40 px short of its true end, and "paper" handed off 1.2-1.4 mm above
the target).
"""

from __future__ import annotations

import cv2
import numpy as np

from app.perception.blobs import disc, square_around
from app.perception.pixels import max_channel
from app.perception.refine import RefineConfig, split_band

WINDOW_PX = 90  # half-size of the square around the marked point that is re-decided
LIT_PX = 10  # how far around the mask the lit fundus is sampled for the split
NEAR_PX = 4  # a piece within this of the marked point holds it
# Where the half-way split leaves the two shadows one blob, the window is split again this far
# toward the shadows' darkness: a neck of penumbra between two blurred edges is paler than that,
# while a needle shadow whose end lies over the target's is darker still where they overlap.
NECK_LEVEL = 0.85


def _piece_at(mask: np.ndarray, point_px: np.ndarray) -> tuple[np.ndarray, int, bool] | None:
    """``mask``'s 8-connected pieces, the one piece within :data:`NEAR_PX` of a point (in the
    mask's pixels), and whether it is the biggest (None where no piece or two are that near)."""
    _, labels, stats, _ = cv2.connectedComponentsWithStats(mask.astype(np.uint8), connectivity=8)
    box = square_around(mask.shape, point_px, NEAR_PX)
    if box is None:
        return None
    vv, uu = np.mgrid[box]
    near = (uu - point_px[0]) ** 2 + (vv - point_px[1]) ** 2 <= NEAR_PX**2
    held = np.unique(labels[box][near & mask[box]])
    held = held[held > 0]
    if held.size != 1:
        return None
    area = stats[:, cv2.CC_STAT_AREA].copy()
    area[0] = 0
    return labels, int(held[0]), int(np.argmax(area)) == int(held[0])


def apart_from_target_shadow(shadow: np.ndarray, needle: np.ndarray, image: np.ndarray,
                             target_shadow_px: np.ndarray | None) -> np.ndarray:
    """``shadow`` (bool mask) without the target's shadow where the mask joins it to the needle's
    shadow and the image shows the two apart."""
    if target_shadow_px is None or not np.all(np.isfinite(target_shadow_px)):
        return shadow
    x, y, w, h = cv2.boundingRect(shadow.astype(np.uint8))
    cu, cv = float(target_shadow_px[0]), float(target_shadow_px[1])
    if w == 0 or not (x - NEAR_PX <= cu <= x + w + NEAR_PX and y - NEAR_PX <= cv <= y + h + NEAR_PX):
        return shadow
    # Every piece of the mask lies in its bounding box: the pieces are found there (a tenth of the frame).
    box = (slice(y, y + h), slice(x, x + w))
    point = np.array([cu - x, cv - y])  # the marked point in the box's pixels
    joined = _piece_at(shadow[box], point)
    if joined is None or not joined[2]:  # the target's shadow is a piece of its own: the needle's is chosen without it
        return shadow
    win = square_around(shadow.shape, target_shadow_px, WINDOW_PX)
    if win is None:
        return shadow
    coarse = shadow[win]
    band = cv2.dilate(coarse.astype(np.uint8), disc(LIT_PX)).astype(bool) & ~needle[win]
    score = 255 - max_channel(image[win])
    dark = split_band(score, band, RefineConfig())
    if dark is None:
        return shadow
    redone = shadow.copy()
    redone[win] = coarse & dark
    apart = _piece_at(redone[box], point)
    if apart is None:
        return shadow
    if not apart[2]:
        redone[box][apart[0] == apart[1]] = False
        return redone
    darker = split_band(score, band, RefineConfig(), NECK_LEVEL)
    corner = np.array([win[1].start, win[0].start])  # the window's top left, in the frame's pixels
    cut = None if darker is None else _apart_at_neck(redone[win], coarse & darker, target_shadow_px - corner)
    if cut is None:
        return shadow
    redone[win] = cut
    return redone


def _apart_at_neck(redone: np.ndarray, darker: np.ndarray, point: np.ndarray) -> np.ndarray | None:
    """The window's ``redone`` mask without the target's shadow where its ``darker`` split holds
    the target's shadow apart from the needle's (the neck between them paler than the shadows);
    None where it does not."""
    apart = _piece_at(darker, point)
    if apart is None or apart[2]:
        return None
    labels, held, _ = apart
    to_target = cv2.distanceTransform((labels != held).astype(np.uint8), cv2.DIST_L2, 3)
    to_other = cv2.distanceTransform(((labels == 0) | (labels == held)).astype(np.uint8), cv2.DIST_L2, 3)
    own = redone & (to_other <= to_target)
    # The needle shadow's half-way edge lies about this far out of its darker core all round; the
    # neck's half nearer to it reaches farther, and would read as the shadow's end.
    outline = own & ~cv2.erode(own.astype(np.uint8), disc(1)).astype(bool)
    reach_px = float(np.median(to_other[outline])) + 1.0
    return own & (to_other <= reach_px)
