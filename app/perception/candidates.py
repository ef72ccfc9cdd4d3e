"""Which needle-class blob is the needle: a segmenter may give the light probe that class too.

The probe is told apart by what the operator and the image say, never by 3D truth: its blob
ends at the operator-marked light tip, and it is dark (it carries the light, so nothing lights
it, while the steel needle shines). Once the trocar is estimated every needle line passes
through it; between frames the needle continues its track (it moves a few px per step).
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from app.perception.features import Line2D
from app.perception.mask_features import MaskFeature
from app.perception.pixels import max_channel


@dataclass(frozen=True)
class Candidate:
    feature: MaskFeature
    contour: np.ndarray  # (N, 2) px


@dataclass(frozen=True)
class ChoiceConfig:
    probe_margin_px: float = 12.0  # a blob end this close (beyond its width) to the light tip: the probe's end
    probe_max_value: float = 50.0  # 8-bit median brightness below which a blob is unlit (needle ≥ ~68 here)
    max_trocar_offset_px: float = 40.0  # every needle line passes through the trocar (once estimated)
    track_jump_px: float = 60.0  # the needle tip moves less than this between frames
    track_turn_deg: float = 8.0  # and its line turns less than this


def angle_deg(a: Line2D, b: Line2D) -> float:
    """Unsigned angle between two directed lines, degrees in [0, 180]."""
    c = float(np.clip(a.direction @ b.direction, -1.0, 1.0))
    return float(np.degrees(np.arccos(c)))


def median_value(image: np.ndarray, contour: np.ndarray) -> float:
    """Median brightness (max over RGB, 8-bit) inside a contour, computed in its bounding box."""
    x, y, w, h = cv2.boundingRect(np.round(contour).astype(np.int32))
    roi = image[y: y + h, x: x + w]
    inside = np.zeros((h, w), np.uint8)
    cv2.fillPoly(inside, [np.round(contour - [x, y]).astype(np.int32)], 1)
    values = max_channel(roi)[inside > 0]
    return float(np.median(values)) if values.size else 0.0


def ends_at(f: MaskFeature, point_px: np.ndarray, margin_px: float) -> bool:
    p = np.asarray(point_px, float)
    return bool(min(np.linalg.norm(f.tip_px - p), np.linalg.norm(f.back_px - p)) < f.width_px + margin_px)


def is_light_probe(c: Candidate, light_tip_px: np.ndarray | None, image: np.ndarray | None,
                   cfg: ChoiceConfig) -> bool:
    """A blob ending at the light tip is the probe, unless the image shows it lit (the needle's
    tip under the light tip); without an image, any blob ending there is taken for the probe."""
    if light_tip_px is None or not ends_at(c.feature, light_tip_px, cfg.probe_margin_px):
        return False
    return image is None or median_value(image, c.contour) < cfg.probe_max_value


def follows(f: MaskFeature, prior: Line2D, cfg: ChoiceConfig) -> float | None:
    """How far the blob's tip is from the previous frame's needle tip, if it continues that track."""
    jump = float(np.linalg.norm(f.tip_px - prior.point_px))
    if jump > cfg.track_jump_px or angle_deg(f.line, prior) > cfg.track_turn_deg:
        return None
    return jump


def choose_needle(cands: list[Candidate], trocar_px: np.ndarray | None, light_tip_px: np.ndarray | None,
                  prior: Line2D | None, image: np.ndarray | None,
                  cfg: ChoiceConfig = ChoiceConfig()) -> Candidate | None:
    """The needle among needle-class blobs (largest first), or None when none is plausibly it.

    Through the trocar once it is estimated; then what continues the previous frame's needle;
    failing that the largest blob that is not the light probe. Nothing plausible: not visible.
    """
    if trocar_px is not None:
        cands = [c for c in cands if c.feature.line.distance_px(trocar_px) <= cfg.max_trocar_offset_px]
    if prior is not None:
        tracked = [(j, i) for i, c in enumerate(cands) if (j := follows(c.feature, prior, cfg)) is not None]
        if tracked:
            return cands[min(tracked)[1]]
    for c in cands:
        if not is_light_probe(c, light_tip_px, image, cfg):
            return c
    return None
