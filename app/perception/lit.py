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

    def bright(region: np.ndarray) -> np.ndarray:  # read only where needed: a whole frame costs ms
        return region.max(axis=2) if region.ndim == 3 else region

    spot = max(float(np.percentile(bright(image[::GRID_PX, ::GRID_PX]), SPOT_PERCENTILE)), 1.0)
    h, w = image.shape[:2]
    side = half_width_px + SIDE_PX
    values = []
    for t in np.arange(0.0, REACH_PX + 1e-9, STEP_PX):
        for s in (-side, side):
            x, y = (int(round(c)) for c in np.asarray(tip_px, float) + t * u + s * v)
            if not (0 <= x < w and 0 <= y < h):
                values.append(0.0)
                continue
            if needle_mask is not None and needle_mask[y, x]:
                continue
            k = PATCH_HALF_PX
            values.append(float(np.median(bright(image[max(0, y - k):y + k + 1, max(0, x - k):x + k + 1]))))
    if not values:  # every sample on the needle: nothing beside the ray to read
        return None
    return float(np.median(values)) / spot
