"""A retinal target's dark rim is no part of the needle's shadow.

A retinal target is drawn as a pale spot ringed by a darker rim (``compose._draw_mark``), and as the
needle's shadow reaches it, the segmenters take in the arc of the rim that touches the shadow's
end: YOLO's mask grows a lobe over it, and the redraw on the image's darkness
(:mod:`app.perception.refine`) keeps the dark arc, 2-4 px wide. The shadow's end then bends along
the rim, and its tip reads toward the needle tip (traced on yolo seed 1826701614: 23 px read where
the gap was 33, 9.5 px off). Such a short reading is flagged as maybe under the needle
(``Features.needle_shadow_maybe_hidden``), the safety rule retreats on it, and the needle cycles
above the target until the hand-off widens.

So around the marked target the shadow mask is opened by a disc wider than the rim: a thin arc
goes, a shadow's body and its round end cap (as wide as the needle, ~17 px) stay. Where the
needle's shadow itself lies over the mark, it is a thick blob there and is kept.
"""

from __future__ import annotations

import cv2
import numpy as np

from app.perception.blobs import disc, square_around

# Half-size of the square around the marked target that is opened: the default mark (0.25 mm) is
# ~12 px in radius, its rim and blur reach ~16 px, and the shadow's end beside it a few px more.
WINDOW_PX = 40
# The opening disc's radius (px): 7 px across, wider than the rim's arc (2-4 px), much narrower than a shadow.
OPEN_RADIUS_PX = 3
# Of what the opening takes, only pieces this big (px) go: it also nibbles 1-3 px corners off a
# ragged outline, and those alone moved a shadow tip read beside a hidden mark by 7 px, the gap then
# longer than the truth (held-out frame 220 of seed 9001). The rim's arc is ~100 px (1826701614).
MIN_PIECE_PX = 20


def apart_from_target_rim(shadow: np.ndarray, target_px: np.ndarray | None) -> np.ndarray:
    """``shadow`` (bool mask) without the thin parts it has around the marked retinal target."""
    if target_px is None or not np.all(np.isfinite(target_px)):
        return shadow
    win = square_around(shadow.shape, target_px, WINDOW_PX)
    if win is None or not shadow[win].any():
        return shadow
    coarse = shadow[win]
    opened = cv2.morphologyEx(coarse.astype(np.uint8), cv2.MORPH_OPEN, disc(OPEN_RADIUS_PX)).astype(bool)
    _, labels, stats, _ = cv2.connectedComponentsWithStats((coarse & ~opened).astype(np.uint8), connectivity=8)
    big = np.flatnonzero(stats[:, cv2.CC_STAT_AREA] >= MIN_PIECE_PX)
    big = big[big > 0]
    if big.size == 0:
        return shadow
    out = shadow.copy()
    out[win] = coarse & ~np.isin(labels, big)
    return out
