"""Smoothing over frames: jitter is damped, real motion is followed without lag, outliers wait."""

from __future__ import annotations

import numpy as np

from app.perception.smoothing import DirectionSmoother, PointSmoother


def test_jitter_is_damped() -> None:
    rng = np.random.default_rng(0)
    truth = np.array([400.0, 300.0])
    sm = PointSmoother()
    raw = truth + rng.normal(0, 1.0, (200, 2))
    out = np.array([sm.update(z) for z in raw])
    assert np.std(out[20:] - truth) < 0.75 * np.std(raw[20:] - truth)


def test_steady_motion_is_followed_without_lag() -> None:
    sm = PointSmoother()
    out = None
    for k in range(40):  # 6 px a frame, well above the jitter level
        z = np.array([100.0 + 6.0 * k, 200.0])
        out = sm.update(z)
    assert np.linalg.norm(out - z) < 0.5


def test_a_real_jump_is_followed_at_once() -> None:
    sm = PointSmoother()
    for _ in range(5):
        sm.update(np.array([100.0, 100.0]))
    assert np.allclose(sm.update(np.array([110.0, 100.0])), [110.0, 100.0], atol=1e-6)


def test_single_outlier_is_held_back_until_confirmed() -> None:
    sm = PointSmoother(outlier_px=60.0)
    for _ in range(5):
        sm.update(np.array([100.0, 100.0]))
    assert np.allclose(sm.update(np.array([400.0, 100.0])), [100.0, 100.0])  # one wild frame: ignored
    assert np.allclose(sm.update(np.array([100.5, 100.0])), [100.5, 100.0], atol=0.5)
    sm.update(np.array([400.0, 100.0]))
    assert np.allclose(sm.update(np.array([401.0, 100.0])), [401.0, 100.0])  # confirmed: followed


def test_lost_track_restarts_at_the_next_detection() -> None:
    sm = PointSmoother(max_missing=1)
    sm.update(np.array([10.0, 10.0]))
    assert sm.update(None) is None
    assert sm.update(None) is None
    assert np.allclose(sm.update(np.array([500.0, 500.0])), [500.0, 500.0])


def test_direction_wobble_damped_rotation_followed() -> None:
    sm = DirectionSmoother(jitter_deg=0.5)
    sm.update(np.array([1.0, 0.0]))
    a = np.radians(0.1)
    wobble = sm.update(np.array([np.cos(a), np.sin(a)]))
    assert 0.0 < np.degrees(np.arctan2(wobble[1], wobble[0])) < 0.1
    b = np.radians(5.0)
    turned = sm.update(np.array([np.cos(b), np.sin(b)]))
    assert abs(np.degrees(np.arctan2(turned[1], turned[0])) - 5.0) < 1e-6
