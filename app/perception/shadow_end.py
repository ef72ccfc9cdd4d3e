"""Is a shadow blob's end the needle tip's shadow, or where the light stops?

A shadow ends in two ways. At the tip's shadow the fundus just beyond the end is lit, as bright
as beside the shadow. Where the light's cone or the microscope's window cuts the shadow short,
what lies beyond the end is as dark as the shadow itself: that end says nothing about the tip.
The image tells the two apart wherever a segmenter's mask ends.
"""

from __future__ import annotations

import numpy as np

from app.perception.blobs import square_around
from app.perception.mask_features import MaskFeature
from app.perception.pixels import max_channel

MIN_WIDTH_PX = 6.0  # sample spacing floor for thin (far) shadows
PATCH = 0.25  # sample radius, in shadow widths
MIN_PIXELS = 6  # a sample with fewer usable pixels says nothing
CUT_SHARE = 0.35  # beyond the end, less than this share of the way from shadow to lit: a cut
# The target's shadow, dark and no cut, within this many shadow widths of the sample beyond the
# end: the image cannot say (a floating target is 0.78 needle widths across, and its shadow's
# penumbra grows like the needle's). The light is aimed at the target, so no cone's edge is there.
TARGET_SHADOW_REACH = 1.0


def _mean_value(image: np.ndarray, centre_px: np.ndarray, radius_px: float, exclude: np.ndarray) -> float | None:
    """Mean brightness (max over RGB) in a disk, leaving out ``exclude``d pixels; None if too few."""
    box = square_around(exclude.shape, centre_px, max(int(np.ceil(radius_px)), 1))
    if box is None:
        return None
    vv, uu = np.mgrid[box]
    keep = ((uu - centre_px[0]) ** 2 + (vv - centre_px[1]) ** 2 <= radius_px**2) & ~exclude[box]
    if np.count_nonzero(keep) < MIN_PIXELS:
        return None
    return float(max_channel(image[box])[keep].mean())


def light_beyond_end(image: np.ndarray, shadow: MaskFeature, occupied: np.ndarray,
                     target_shadow_px: np.ndarray | None = None) -> bool:
    """False when the fundus beyond the shadow's end is nearer the shadow's darkness than the lit
    fundus beside it (the end is a cut); True otherwise, including when the image cannot say.

    ``occupied``: pixels that are neither lit fundus nor informative (needle and shadow masks).
    ``target_shadow_px``: the operator-marked target shadow. As the needle's shadow closes in on it,
    the dark spot beyond the end is the target's shadow, not the end of the light (traced on yolo
    seed 1168105262: the shadow, in plain view 47 px from the tip, refused frame after frame, and
    the safety rule took it as under the tip, 2.4 mm above a floating target, for 1300 steps).
    """
    w = max(float(shadow.width_px), MIN_WIDTH_PX)
    d = shadow.line.direction
    n = np.array([-d[1], d[0]])
    tip = np.asarray(shadow.tip_px, float)
    radius = PATCH * w
    beyond_px = tip + 0.9 * w * d
    if target_shadow_px is not None and np.hypot(*(beyond_px - target_shadow_px)) <= TARGET_SHADOW_REACH * w + radius:
        return True
    # Samples close to the end (the light falls off across the field): in the shadow behind it,
    # just past its cap and its penumbra, and beside it.
    inside = _mean_value(image, tip - 0.5 * w * d, radius, ~occupied)
    beyond = _mean_value(image, beyond_px, radius, occupied)
    sides = [_mean_value(image, tip - 0.5 * w * d + s * 1.2 * w * n, radius, occupied) for s in (-1.0, 1.0)]
    lit = max((v for v in sides if v is not None), default=None)
    if inside is None or beyond is None or lit is None or lit - inside < 10.0:
        return True
    return beyond >= inside + CUT_SHARE * (lit - inside)

