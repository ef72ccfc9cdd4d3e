"""The light probe's glowing end taken out of a needle mask, and the needle carried past it.

Both image segmenters take the glow and the stub of probe shaft it lights for needle where the
needle tip comes near the light: classical because they are grey, YOLO because it learned grey
bars (held-out `--seed 9001`: 8 of its 15 worst needle tips, 18–134 px off, had the light within
35 px). The probe's end is found from the image (app.perception.glare), cut out as a capsule, and
the needle joined across it or carried under it (app.perception.occluded). All at work scale.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import cv2
import numpy as np

from app.perception.blobs import any_near, best_bar, upscale_mask
from app.perception.glare import GlareParams, ProbeEnd, glow_centre, probe_cut, probe_end
from app.perception.occluded import JoinParams, extend_under_probe, join_across_probe
from app.perception.pixels import min_max_channel
from app.perception.segmentation import Segmentation

WORK_PX = 512  # processing width
MAX_GREY_CHROMA = 0.35  # (max - min) / max of a grey pixel (steel, or the unlit probe)
# A YOLO needle mask's pieces: an elongated blob of at least this area (work px²) is a bar.
YOLO_MIN_ELONGATION, YOLO_MIN_AREA_PX = 2.0, 40
DEFAULT_GLARE, DEFAULT_JOIN = GlareParams(), JoinParams()


@dataclass(frozen=True)
class WorkImage:
    """An RGB image at work scale, split into what the segmenters threshold."""

    r: np.ndarray
    g: np.ndarray
    b: np.ndarray
    value: np.ndarray  # float32 max channel
    chroma: np.ndarray  # float32 max - min
    min_rgb: np.ndarray  # uint8 min channel (the glow's saturated core)
    # unlit() per (probe_min_value, probe_max_value): finding the probe and cutting it both need it
    _unlit: dict[tuple[float, float], np.ndarray] = field(default_factory=dict, compare=False, repr=False)
    _glow: dict[GlareParams, np.ndarray | None] = field(default_factory=dict, compare=False, repr=False)

    @staticmethod
    def of(image: np.ndarray) -> WorkImage:
        h, w = image.shape[:2]
        small = cv2.resize(image, (WORK_PX, round(h * WORK_PX / w)), interpolation=cv2.INTER_AREA)
        r, g, b, lo, hi = min_max_channel(small)
        value = hi.astype(np.float32)
        return WorkImage(r, g, b, value, value - lo.astype(np.float32), lo)

    def low_chroma(self) -> np.ndarray:
        return self.chroma < MAX_GREY_CHROMA * self.value

    def unlit(self, glare: GlareParams) -> np.ndarray:
        """Dark grey, unlit pixels: the probe's shaft (the lit needle is brighter)."""
        key = (glare.probe_min_value, glare.probe_max_value)
        if key not in self._unlit:
            self._unlit[key] = self.low_chroma() & (self.value >= key[0]) & (self.value <= key[1])
        return self._unlit[key]

    def glow(self, glare: GlareParams) -> np.ndarray | None:
        """The light tip's glow centre in work px (:func:`app.perception.glare.glow_centre`), or None."""
        if glare not in self._glow:
            self._glow[glare] = glow_centre(self.min_rgb, glare)
        return self._glow[glare]


def find_probe(grey: np.ndarray, work: WorkImage, glare: GlareParams = DEFAULT_GLARE) -> ProbeEnd | None:
    """The probe's glowing end, looked for only where it can touch the needle-like ``grey``."""
    centre = work.glow(glare)
    if centre is None or not any_near(grey, centre, glare.cut_length_px + 2 * glare.max_half_width_px):
        return None
    return probe_end(centre, work.unlit(glare), glare)


def needle_past_probe(grey: np.ndarray, work: WorkImage, probe: ProbeEnd | None,
                      pick: Callable[[np.ndarray], tuple[np.ndarray, float]],
                      glare: GlareParams = DEFAULT_GLARE, join: JoinParams = DEFAULT_JOIN,
                      covered: np.ndarray | None = None) -> tuple[np.ndarray, float]:
    """The needle (bool, work scale) and its confidence from ``grey`` (uint8 needle-like pixels)
    less the ``probe``'s end: ``pick`` chooses the needle's blob, which is then joined across the
    probe and carried under it; ``covered``: what else may hide part of the needle."""
    unlit = work.unlit(glare)
    covered = unlit if covered is None else unlit | covered
    cut = None
    if probe is not None:
        cut = probe_cut(grey.shape, probe, glare) > 0
        grey = grey.copy()
        grey[cut] = 0
        covered = covered | cut
    needle, conf = pick(grey)
    if needle.any():
        bar = join_across_probe(needle.astype(np.uint8), grey, covered, join)
        if probe is not None:
            bar = extend_under_probe(bar, cut, work.value, probe.tip_px)
        needle = bar > 0
    return needle, conf


def _yolo_bar(mask: np.ndarray) -> tuple[np.ndarray, float]:
    return best_bar(mask, YOLO_MIN_ELONGATION, YOLO_MIN_AREA_PX)


def cut_probe_from_needle(seg: Segmentation, image: np.ndarray, glare: GlareParams = DEFAULT_GLARE,
                          join: JoinParams = DEFAULT_JOIN, work: WorkImage | None = None) -> Segmentation:
    """``seg`` (full resolution) with the probe's end out of its needle mask and the needle carried
    past it; unchanged when the mask does not reach into the probe's end (~4 ms to find that out:
    the image at work scale, the glow's blob filter and, with a glow near the mask, its axis).
    ``work``: ``image`` at work scale, where it is made already."""
    full = seg.masks["needle"]
    if not full.any():
        return seg
    work = WorkImage.of(image) if work is None else work
    h, w = full.shape
    grey = (cv2.resize(full.astype(np.uint8) * 255, work.value.shape[::-1], interpolation=cv2.INTER_AREA) > 127)
    grey = grey.astype(np.uint8)
    probe = find_probe(grey, work, glare)
    if probe is None:
        return seg
    cut = probe_cut(grey.shape, probe, glare)
    if not (cut & grey).any():  # the probe's end is near, but the mask does not reach into it
        return seg
    needle, _ = needle_past_probe(grey, work, probe, _yolo_bar, glare, join)
    if not needle.any():  # no needle bar left: the model's mask beats none
        return seg
    # Keep the model's own full-resolution edges wherever it saw the needle clear of the probe;
    # inside the probe's end, and where joining or carrying under it added to the mask, the needle
    # is the work-scale bar.
    cut_full = upscale_mask(cut, (h, w))
    near_bar = upscale_mask(cv2.dilate(needle.astype(np.uint8), np.ones((3, 3), np.uint8)), (h, w))
    added = upscale_mask(needle & ~(grey > 0), (h, w))
    needle_full = (full & near_bar & ~cut_full) | (upscale_mask(needle, (h, w)) & cut_full) | added
    masks = {**seg.masks, "needle": needle_full}
    return Segmentation(masks, dict(seg.confidence), seg.mask_step_px, seg.refined, seg.window_hull)
