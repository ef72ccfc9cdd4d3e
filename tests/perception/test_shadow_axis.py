"""The shadow tip where the shadow's axis crosses the light ray, when that is nearer the needle tip.

The tip's shadow lies on the light ray through the tip and on the cast of the needle's axis, so the
two cross there; near the retina the needle covers half the shadow's end cap and a fit to the rest
reads long (from true masks: p95 4.1 px; from the shipped model's: 6.8 px).
"""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from app.perception.extract import ExtractConfig, extract_needle_and_shadow, on_light_ray
from app.perception.features import Line2D
from app.perception.segmentation import Segmentation

NEEDLE_TIP = np.array([100.0, 100.0])
LIGHT = np.array([0.0, 100.0])  # the ray runs along +x beyond the tip
ESTIMATE = NEEDLE_TIP + np.array([30.0, 2.0])  # the cap's fit: 30 px along the ray


def _axis_through(along_px: float, angle_deg: float) -> Line2D:
    """A shadow axis crossing the ray ``along_px`` beyond the tip at ``angle_deg`` to it."""
    a = np.radians(angle_deg)
    return Line2D(NEEDLE_TIP + np.array([along_px, 0.0]), np.array([np.cos(a), np.sin(a)]))


def _tip(axis: Line2D | None, max_shift_px: float = 20.0) -> np.ndarray:
    return on_light_ray(ESTIMATE, LIGHT, NEEDLE_TIP, 60.0, axis=axis, max_shift_px=max_shift_px)


@pytest.mark.parametrize(("axis", "along_px"), [
    (None, 30.0),  # no axis: the estimate, put on the ray
    (_axis_through(22.0, 60.0), 22.0),  # nearer, at a clear angle: the crossing
    (_axis_through(36.0, 60.0), 30.0),  # farther: the estimate (the safe side)
    (_axis_through(22.0, 20.0), 30.0),  # too shallow a crossing to place the tip
    (_axis_through(5.0, 60.0), 30.0),  # beyond the shift allowed (20 px here): a stray axis
])
def test_the_shadow_tip_is_the_nearer_of_the_estimate_and_the_axis_crossing(axis, along_px) -> None:
    assert _tip(axis) == pytest.approx(NEEDLE_TIP + np.array([along_px, 0.0]))


def _bar(shape_hw: tuple[int, int], p0: tuple[float, float], p1: tuple[float, float], width_px: int) -> np.ndarray:
    m = np.zeros(shape_hw, np.uint8)
    cv2.line(m, tuple(map(int, p0)), tuple(map(int, p1)), 1, width_px)
    return m.astype(bool)


@pytest.mark.parametrize(("mask_step_px", "has_axis"), [(1.0, True), (2.0, False)])
def test_the_axis_is_read_from_full_resolution_masks_only(mask_step_px, has_axis) -> None:
    shape = (400, 600)
    needle = _bar(shape, (40, 200), (300, 200), 20)
    shadow = _bar(shape, (60, 320), (330, 240), 30) & ~needle
    seg = Segmentation({"needle": needle, "needle_shadow": shadow}, {"needle": 0.9, "needle_shadow": 0.9},
                       mask_step_px=mask_step_px)
    _, feature = extract_needle_and_shadow(seg, None, ExtractConfig(check_light_beyond=False),
                                           np.array([250.0, 20.0]), None, None, None)
    assert feature is not None
    assert (feature.axis is not None) is has_axis
    if has_axis:  # the shadow's own centre line, near its end
        assert abs(feature.axis.direction @ feature.line.direction) > 0.99
