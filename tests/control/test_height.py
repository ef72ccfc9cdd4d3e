"""Tip-height pieces: the gap reading and its noise, the gain fit with its error, the descent rate."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from app.control.gap import GapNoise, read_gap
from app.control.height import GainFit, GapFilter, descent_rate, height_bounds, trusted
from tests.control.test_guard import frame


@given(st.floats(1.0, 200.0), st.floats(-50.0, 50.0))
def test_gap_reading_splits_along_and_across_the_light_ray(gap, across):
    r = read_gap(frame(gap, across_px=across))
    assert r.gap_px == pytest.approx(math.hypot(gap, across))
    assert r.across_px == pytest.approx(abs(across), abs=1e-6)  # the ray runs along +x here


def test_noise_estimate_is_zero_on_clean_frames_and_follows_jitter():
    clean, noisy = GapNoise(), GapNoise()
    rng = np.random.default_rng(1)
    for _ in range(200):
        clean.update(read_gap(frame(20.0)))
        noisy.update(read_gap(frame(20.0, across_px=float(rng.normal(0.0, 3.0)))))
    assert clean.sigma_px == 0.0
    assert 2.0 < noisy.sigma_px < 4.0


def _run(q_px_per_mm: float, moves: list[float], noise_px: float, rng) -> GainFit:
    fit, x, g = GainFit(), 0.0, 30.0
    for dr in moves:
        x += dr
        g_new = 30.0 - q_px_per_mm * x + rng.normal(0.0, noise_px)
        fit.add_move(dr, g, g_new)
        g = g_new
    return fit


def test_gain_fit_recovers_the_slope_and_its_error_grows_with_noise():
    rng = np.random.default_rng(2)
    legs = [-0.167] * 3 + [0.167] * 3
    exact = _run(20.0, legs, 0.0, rng).fit(30.0, 0.0, 2.0)
    assert exact[0] == pytest.approx(20.0) and exact[1] == pytest.approx(0.0, abs=1e-9)
    assert trusted(exact)
    noisy = _run(20.0, legs * 2, 1.5, rng).fit(30.0, 1.5, 5.0)
    assert abs(noisy[0] - 20.0) < 4 * noisy[1]
    assert noisy[1] > 0.5  # never below what the image noise implies
    one_move = _run(20.0, [-0.167], 0.0, rng).fit(30.0, 0.0, 2.0)
    assert not trusted(one_move)  # one move cannot show the robot's step error


def test_fit_far_from_the_present_gap_is_not_used():
    fit = _run(20.0, [-0.167, 0.167], 0.0, np.random.default_rng(3))
    assert fit.fit(30.0, 0.0, 2.0) is not None
    assert fit.fit(90.0, 0.0, 2.0) is None


def test_descent_rate_includes_the_rising_retina():
    # Over the eye centre a needle 45° down loses sin 45° per mm; moving outward over the bowl it
    # loses more (the retina comes up to meet it), moving inward less.
    c, s, r = math.cos(math.radians(45.0)), 53.5, 12.0
    centre = (512.0, 512.0)
    at_centre = descent_rate(c, centre, (1.0, 0.0), centre, s, r)
    assert at_centre == pytest.approx(math.sin(math.radians(45.0)), rel=1e-6)
    outward = descent_rate(c, (512.0 + 4 * s, 512.0), (1.0, 0.0), centre, s, r)
    inward = descent_rate(c, (512.0 + 4 * s, 512.0), (-1.0, 0.0), centre, s, r)
    assert inward < at_centre < outward


def test_height_bounds_bracket_the_estimate_and_widen_with_robot_error():
    gap = GapFilter()
    gap.update(10.0, 0.0)
    fit = (18.0, 0.5, 4)
    rate = (0.8, 0.75, 0.85)
    b = height_bounds(gap, 0.0, fit, rate)
    assert b.h_low_mm < b.h_mm < b.h_high_mm
    wide = height_bounds(gap, 0.0, fit, rate, motion_rel_sd=0.2)
    assert wide.h_low_mm < b.h_low_mm and wide.h_high_mm > b.h_high_mm
