"""Masks → features on synthetic masks whose line and tip are known exactly."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from app.perception.extract import ExtractConfig, extract_needle_and_shadow, line_angle_deg
from app.perception.features import Line2D
from app.perception.mask_features import feature_from_mask
from app.perception.segmentation import Segmentation

SIZE = 1024


def bar_mask(back_px, tip_px, width_px: float, round_cap: bool = False) -> np.ndarray:
    """A filled bar from back to tip (flat ends, or a round cap of radius width/2 at the tip)."""
    back, tip = np.asarray(back_px, float), np.asarray(tip_px, float)
    d = (tip - back) / np.linalg.norm(tip - back)
    n = np.array([-d[1], d[0]]) * width_px / 2
    poly = np.array([back + n, tip + n, tip - n, back - n])
    m = np.zeros((SIZE, SIZE), np.uint8)
    cv2.fillConvexPoly(m, np.round(poly * 16).astype(np.int32), 1, cv2.LINE_8, 4)
    if round_cap:
        cv2.circle(m, tuple(int(round(v * 16)) for v in tip), int(round(width_px / 2 * 16)), 1, -1, cv2.LINE_8, 4)
    return m.astype(bool)


@pytest.mark.parametrize("angle_deg", [-170.0, -125.0, -60.0, -15.0, 20.0, 95.0, 150.0])
def test_flat_bar_line_and_tip(angle_deg: float) -> None:
    a = np.radians(angle_deg)
    d = np.array([np.cos(a), np.sin(a)])
    tip = np.array([512.0, 512.0]) + 37.3 * d
    back = tip - 420.0 * d
    f = feature_from_mask(bar_mask(back, tip, 36.0), back_hint_px=back)
    assert f is not None
    assert np.linalg.norm(f.tip_px - tip) < 1.5
    assert line_angle_deg(f.line, Line2D(tip, d)) < 0.3
    assert abs(f.width_px - 36.0) < 2.0


def test_round_cap_is_corrected_by_end_offset() -> None:
    back, tip = np.array([950.0, 150.0]), np.array([430.0, 560.0])
    mask = bar_mask(back, tip, 40.0, round_cap=True)
    raw = feature_from_mask(mask, back_hint_px=back)
    fixed = feature_from_mask(mask, back_hint_px=back, end_offset=1.0)
    assert raw is not None and fixed is not None
    assert 17.0 < np.linalg.norm(raw.tip_px - tip) < 23.0  # the cap reaches one radius past the axis end
    assert np.linalg.norm(fixed.tip_px - tip) < 2.0


def test_tip_is_the_end_away_from_the_hint() -> None:
    a, b = np.array([200.0, 300.0]), np.array([700.0, 650.0])
    mask = bar_mask(a, b, 30.0)
    assert np.linalg.norm(feature_from_mask(mask, back_hint_px=a).tip_px - b) < 2
    assert np.linalg.norm(feature_from_mask(mask, back_hint_px=b).tip_px - a) < 2
    # Without a hint the back is the end farther from the image centre (the needle enters at the rim).
    rim, inner = np.array([1000.0, 300.0]), np.array([560.0, 540.0])
    assert np.linalg.norm(feature_from_mask(bar_mask(rim, inner, 30.0)).tip_px - inner) < 2


def test_tip_is_the_end_on_the_light_ray_before_the_hint() -> None:
    # Seed 161576974 (classical), step 1300: the needle's shadow, cut by the window's edge, runs away
    # from the trocar estimate, so its tip end is the nearer one and was taken for the back; the cut
    # end, taken for the tip, was rejected, and the needle crept on without a shadow to the retina.
    tip, cut_end = np.array([804.0, 305.0]), np.array([1058.0, 527.0])
    mask = bar_mask(tip, cut_end, 44.0)
    trocar = np.array([1111.0, 167.0])  # 337 px from the tip, 364 px from the cut end
    assert np.linalg.norm(feature_from_mask(mask, back_hint_px=trocar).tip_px - tip) > 200  # the cut end
    needle_tip, light_tip = np.array([781.0, 311.0]), np.array([603.0, 86.5])
    u = (needle_tip - light_tip) / np.linalg.norm(needle_tip - light_tip)
    f = feature_from_mask(mask, back_hint_px=trocar, tip_ray=(needle_tip, u))
    assert np.linalg.norm(f.tip_px - tip) < 3
    # A shadow along the ray (both ends near it) is left to the hint.
    along = bar_mask(needle_tip + 40 * u, needle_tip + 400 * u, 30.0)
    g = feature_from_mask(along, back_hint_px=needle_tip + 400 * u, tip_ray=(needle_tip, u))
    assert np.linalg.norm(g.tip_px - (needle_tip + 40 * u)) < 3


def test_implausible_blobs_are_rejected() -> None:
    blob = np.zeros((SIZE, SIZE), bool)
    cv2.circle(blob.view(np.uint8), (500, 500), 40, 1, -1)
    assert feature_from_mask(blob) is None  # round: not a bar
    speck = np.zeros((SIZE, SIZE), bool)
    speck[500:503, 500:520] = True
    assert feature_from_mask(speck) is None  # too small
    assert feature_from_mask(np.zeros((SIZE, SIZE), bool)) is None


def test_shadow_beside_the_needle_and_confidence_floor() -> None:
    """A shadow partly under the needle still gives its tip; detections below the floor do not count."""
    needle = bar_mask([1000, 200], [500, 500], 40.0, round_cap=True)
    shadow = bar_mask([1000, 800], [520, 560], 40.0, round_cap=True) & ~needle
    cfg = ExtractConfig(needle_end_offset=1.0, shadow_end_offset=1.0)
    conf = {"needle": 0.9, "needle_shadow": 0.9}
    n, s = extract_needle_and_shadow(Segmentation({"needle": needle, "needle_shadow": shadow}, conf), None, cfg)
    assert n is not None and np.linalg.norm(n.tip_px - [500, 500]) < 3
    assert s is not None and np.linalg.norm(s.tip_px - [520, 560]) < 4
    truth_dir = np.array([520 - 1000, 560 - 800]) / np.hypot(480, 240)
    assert np.degrees(np.arccos(s.line.direction @ truth_dir)) < 1.0
    low = Segmentation({"needle": needle, "needle_shadow": shadow}, {"needle": 0.1, "needle_shadow": 0.9})
    assert extract_needle_and_shadow(low, None, cfg)[0] is None
