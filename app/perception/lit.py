"""How brightly the retina is lit where the needle tip's shadow must fall, from the image alone.

A shadow is seen only where the retina is lit (DESIGN.md). The tip's shadow lies on the image ray
light tip → needle tip, beyond the tip; when the retina there is in the dark rim of the light's
cone, or beyond it, no segmenter sees a shadow, however near the retina the tip comes (yolo seed
319577159 touched the retina that way: "no shadow yet", rotating down, until contact). So the
retina beside that ray (beside it, so that the shadow itself does not darken the reading) is
compared with the light spot's level; the controllers then ask for the light instead of
descending blind.
"""

from __future__ import annotations

import numpy as np

from app.perception.pixels import max_channel

REACH_PX = 60.0  # how far beyond the tip the ray is sampled: where the shadow is when the tip is near
STEP_PX = 6.0
SIDE_PX = 8.0  # beyond the needle's half width, off the ray on both sides
SPOT_PERCENTILE = 95.0  # the spot's level: this percentile of the frame's brightness
GRID_PX = 8  # the frame is read on this grid for the spot's level (a few ms at most)
PATCH_HALF_PX = 2


def tip_light_share(image: np.ndarray, tip_px: np.ndarray, light_px: np.ndarray, half_width_px: float,
                    needle_mask: np.ndarray | None = None) -> float | None:
    """The retina's brightness beside the light ray just beyond the tip, as a share of the light
    spot's (0: dark, about 1: the spot's centre); None when the light is over the tip (no ray).

    Brightness is the brightest colour channel, a patch median at each sample; samples on the
    needle are skipped, samples outside the frame count as dark (no shadow is seen there either).
    """
    ray = np.asarray(tip_px, float) - np.asarray(light_px, float)
    length = float(np.hypot(*ray))
    if not np.isfinite(length) or length < 1e-6:
        return None
    u = ray / length
    v = np.array([-u[1], u[0]])

    spot = max(float(np.percentile(max_channel(np.ascontiguousarray(image[::GRID_PX, ::GRID_PX])), SPOT_PERCENTILE)), 1.0)
    h, w = image.shape[:2]
    side = half_width_px + SIDE_PX
    k = PATCH_HALF_PX
    along = np.arange(0.0, REACH_PX + 1e-9, STEP_PX)[:, None, None]
    across = np.array([-side, side])[None, :, None]
    xy = np.rint(np.asarray(tip_px, float) + along * u + across * v).reshape(-1, 2).astype(np.int64)
    in_frame = (xy[:, 0] >= 0) & (xy[:, 0] < w) & (xy[:, 1] >= 0) & (xy[:, 1] < h)
    read = in_frame.copy()  # samples outside the frame count as dark; on the needle, not at all
    if needle_mask is not None:
        read[in_frame] = ~needle_mask[xy[in_frame, 1], xy[in_frame, 0]]
    counted = read | ~in_frame
    if not counted.any():  # every sample on the needle: nothing beside the ray to read
        return None
    values = np.zeros(len(xy))
    if read.any():  # brightness read once, over the box of every patch (a whole frame costs ms)
        x, y = xy[read, 0], xy[read, 1]
        x0, y0 = max(0, int(x.min()) - k), max(0, int(y.min()) - k)
        bright = max_channel(image[y0:int(y.max()) + k + 1, x0:int(x.max()) + k + 1])
        values[read] = patch_medians(bright, x - x0, y - y0, k)
    return float(np.median(values[counted])) / spot


def patch_medians(bright: np.ndarray, x: np.ndarray, y: np.ndarray, k: int) -> np.ndarray:
    """Median of the ``2k + 1`` square round each (x, y) of ``bright``, cut where it passes the
    array's edge (the whole squares at once, the cut ones one by one)."""
    h, w = bright.shape
    whole = (x >= k) & (y >= k) & (x < w - k) & (y < h - k)
    out = np.empty(len(x))
    if whole.any():
        squares = np.lib.stride_tricks.sliding_window_view(bright, (2 * k + 1, 2 * k + 1))
        out[whole] = np.median(squares[y[whole] - k, x[whole] - k].reshape(int(whole.sum()), -1), axis=1)
    for i in np.flatnonzero(~whole):
        out[i] = np.median(bright[max(0, y[i] - k):y[i] + k + 1, max(0, x[i] - k):x[i] + k + 1])
    return out
