"""The descent test: a tip's shadow gap shrinks with the height; a shadow end that stands still while
the needle comes down is refused."""

import numpy as np
import pytest

from app.control.descent import (
    MEMORY_CLEARANCE_MM,
    MIN_APART_MM,
    NEAR_XY_MM,
    PROOF_BAND_MM,
    DescentCheck,
    DescentReading,
)

SHAFT_MM, TOL_MM, SLACK = 0.32, 1.0, 0.045
LIGHT_HEIGHT_MM = 9.0


def _check() -> DescentCheck:
    return DescentCheck(SHAFT_MM, TOL_MM, SLACK)


def _true_reading(clearance_mm: float, light_run_px: float, x_mm: float = 0.0, sigma_px: float = 0.5,
                  light_height_mm: float = LIGHT_HEIGHT_MM) -> DescentReading:
    """A tip's own shadow: gap / (LP + gap) = h / H for a point light at height H."""
    share = (clearance_mm + SHAFT_MM) / light_height_mm
    gap = share * light_run_px / (1.0 - share)
    return DescentReading(np.array([x_mm, 0.0, -10.0 + clearance_mm]), clearance_mm, gap, light_run_px, sigma_px, 0.0)


def test_a_tips_shadow_follows_a_long_descent_under_the_light():
    check = _check()
    # 3 mm to 0.05 mm, the tip drifting sideways and under the light (LP 140 → 90 px), the light's
    # effective height 5 % lower at the bottom than at the top (as between nearby tips).
    for i, c in enumerate(np.linspace(3.0, 0.05, 120)):
        height = LIGHT_HEIGHT_MM * (1.0 - 0.05 * i / 119)
        assert check.follows(_true_reading(c, 140.0 - 50.0 * i / 119, x_mm=0.004 * i, light_height_mm=height)), c
    assert check.refused == 0


def test_a_shadow_end_standing_still_while_the_needle_comes_down_is_refused():
    check = _check()
    for c in np.linspace(2.0, 1.2, 20):
        assert check.follows(_true_reading(c, 105.0))
    standing = _true_reading(1.2, 105.0).gap_px
    refused_at = None
    for c in np.linspace(1.2, 0.0, 40):
        r = DescentReading(np.array([0.0, 0.0, -10.0 + c]), c, standing, 105.0, 0.5, 0.0)
        if not check.follows(r):
            refused_at = c
            break
    assert refused_at is not None and refused_at > 0.3, refused_at
    assert check.refused == 1


@pytest.mark.parametrize("x_mm, low_mm, gap_factor, compared", [
    (0.0, 0.1, 1.0, True),  # the same gap 1.4 mm lower: a standing shadow end
    (NEAR_XY_MM + 0.2, 0.1, 1.0, False),  # too far sideways: the light's height may differ
    (0.0, 1.5 - MIN_APART_MM + 0.05, 0.3, False),  # a third of the gap, too little lower: noise would rule
    (0.0, 1.5 - MIN_APART_MM - 0.1, 0.3, True),
])
def test_only_readings_near_sideways_and_apart_in_height_are_compared(x_mm, low_mm, gap_factor, compared):
    check = _check()
    high = _true_reading(1.5, 105.0, sigma_px=0.0)
    assert check.follows(high)
    low = DescentReading(np.array([x_mm, 0.0, -10.0 + low_mm]), low_mm, gap_factor * high.gap_px, 105.0, 0.0, 0.0)
    assert check.follows(low) is not compared


def test_a_descent_pins_the_registration_offset():
    check = _check()
    for c in np.linspace(3.0, 0.8, 60):
        assert check.follows(_true_reading(c, 110.0, sigma_px=0.5))
    lo, hi = check.offsets_mm(np.array([0.0, 0.0, -9.2]))
    assert -TOL_MM < lo <= 0.0 <= hi < TOL_MM  # the true offset (0) stays in, the tolerance narrows
    assert hi - lo < 1.0


def test_a_moved_light_forgets_the_readings_but_keeps_the_offsets_they_allowed():
    check = _check()
    assert check.follows(_true_reading(2.0, 105.0))
    check.light_moved()
    standing = DescentReading(np.array([0.0, 0.0, -9.5]), 0.5, _true_reading(2.0, 105.0).gap_px, 105.0, 0.5, 0.0)
    # One reading of the new light: nothing to compare it with, so not refused; remembered, and not
    # trusted until a reading near it shows the gap shrinking.
    assert not check.follows(standing) and check.refused == 0 and check.remembered == 1

    check = _check()
    for c in np.linspace(3.0, 1.0, 40):
        assert check.follows(_true_reading(c, 110.0))
    pinned = check.offsets_mm(np.array([0.0, 0.0, -9.0]))
    check.light_moved()
    assert check.offsets_mm(np.array([0.0, 0.0, -9.0])) == pinned
    # Under the new light the shadow end stands still from 1 mm down: it needs an offset above the
    # pinned ones (and their allowed miss) before the needle is 0.2 mm from the retina.
    gap = _true_reading(1.0, 90.0, light_height_mm=12.0).gap_px
    refused_at = None
    for c in np.linspace(1.0, 0.0, 41):
        check.follows(DescentReading(np.array([0.0, 0.0, -10.0 + c]), c, gap, 90.0, 0.5, 0.0))
        if check.refused:
            refused_at = c
            break
    assert refused_at is not None and refused_at > 0.2, refused_at

    check.reset()  # a new approach: the offsets too
    assert check.offsets_mm(np.array([0.0, 0.0, -9.0])) == (-TOL_MM, TOL_MM)


@pytest.mark.parametrize("sigma_px", [0.5, 2.0])
def test_noise_within_its_allowance_passes(sigma_px):
    check = _check()
    rng = np.random.default_rng(3)
    for c in np.linspace(2.5, 0.05, 100):
        r = _true_reading(c, 120.0, sigma_px=sigma_px)
        noisy = DescentReading(r.tip_mm, r.clearance_reg_mm, r.gap_px + rng.normal(0.0, sigma_px), r.light_run_px,
                               sigma_px, 0.0)
        assert check.follows(noisy), c


def test_readings_above_where_the_allowance_was_measured_are_neither_tested_nor_kept():
    check = _check()
    assert check.follows(_true_reading(MEMORY_CLEARANCE_MM + 0.5, 105.0, sigma_px=0.0))
    far = _true_reading(MEMORY_CLEARANCE_MM + 1.5, 105.0, sigma_px=0.0)
    assert check.follows(DescentReading(far.tip_mm, far.clearance_reg_mm, 0.2 * far.gap_px, 105.0, 0.0, 0.0))
    low = _true_reading(0.5, 105.0, sigma_px=0.0)
    standing = DescentReading(low.tip_mm, low.clearance_reg_mm, _true_reading(2.5, 105.0).gap_px, 105.0, 0.0, 0.0)
    assert check.follows(standing)  # nothing remembered to compare it with


def _caught_check() -> tuple[DescentCheck, float]:
    """A check whose shadow end stood still from 1.2 mm down until refused, and where it was (mm)."""
    check = _check()
    for c in np.linspace(2.0, 1.2, 20):
        assert check.follows(_true_reading(c, 105.0))
    standing = _true_reading(1.2, 105.0).gap_px
    c = 1.2
    while check.follows(DescentReading(np.array([0.0, 0.0, -10.0 + c]), c, standing, 105.0, 0.5, 0.0)):
        c -= 0.03
    assert check.caught and check.doubted
    return check, c


def test_once_a_reading_is_refused_none_of_the_same_light_is_trusted_until_it_moves():
    check, c = _caught_check()
    # The tip's own shadow 0.2 mm higher would pass on its own (a fresh check takes it) ...
    higher = _true_reading(c + 0.2, 105.0)
    fresh = _check()
    for c_mm in np.linspace(2.0, 1.2, 20):
        fresh.follows(_true_reading(c_mm, 105.0))
    assert fresh.follows(higher)
    # ... but not after the light's shadow end was caught, until the light moves.
    assert not check.follows(higher)
    assert check.refused == 1  # the later readings are not tested, so not counted
    check.light_moved()
    assert not check.caught
    assert check.remembered == 0


def test_after_a_refusal_a_moved_lights_readings_wait_until_the_gap_is_seen_shrinking():
    check, c = _caught_check()
    check.light_moved()
    # The standing end under the new light, read from where it was caught down to the retina: its
    # first readings have nothing below them to be refused by, and none is trusted.
    standing = _true_reading(c, 90.0).gap_px
    for c_mm in np.linspace(c, 0.0, 30):
        assert not check.follows(DescentReading(np.array([0.0, 0.0, -10.0 + c_mm]), c_mm, standing, 90.0, 0.5, 0.0))
    check.light_moved()
    # The tip's own shadow under the next light: trusted from the first reading whose gap has shrunk
    # below a higher one's (at most PROOF_BAND_MM above it) by more than both readings' noise, and
    # from then on, each reading having such a pair.
    trusted = [check.follows(_true_reading(c_mm, 90.0)) for c_mm in np.linspace(1.5, 0.9, 25)]
    assert not trusted[0] and trusted[-1]
    first = trusted.index(True)
    assert all(trusted[first:]) and first < 10, trusted
    assert check.refused == 1
    check.reset()  # a new approach: no doubt carried
    assert not check.doubted and check.follows(_true_reading(1.0, 90.0))


def test_in_doubt_a_standing_end_below_where_the_gap_was_seen_shrinking_is_not_trusted(monkeypatch):
    def standing_trusted() -> list[float]:
        check, c = _caught_check()
        check.light_moved()
        # Under the next light the needle comes down from 1.5 mm seeing its own shadow shrink ...
        for c_mm in np.linspace(1.5, 0.9, 25):
            check.follows(_true_reading(c_mm, 90.0))
        # ... then the end stands where it was at 0.9 mm, down to the retina.
        standing = _true_reading(0.9, 90.0).gap_px
        return [c_mm for c_mm in np.linspace(0.88, 0.0, 45)
                if check.follows(DescentReading(np.array([0.0, 0.0, -10.0 + c_mm]), c_mm, standing, 90.0, 0.5, 0.0))]

    # Trusted only while a reading at most PROOF_BAND_MM above shows a longer gap.
    assert min(standing_trusted(), default=0.9) >= 0.9 - PROOF_BAND_MM
    # The first shrinking pair as the proof for all later readings: trusted far below it.
    monkeypatch.setattr("app.control.descent.PROOF_BAND_MM", float("inf"))
    assert min(standing_trusted()) < 0.9 - 2 * PROOF_BAND_MM


def test_without_a_refusal_a_moved_lights_readings_are_trusted_once_the_gap_shrinks_near_them():
    check = _check()
    for c in np.linspace(2.0, 1.2, 20):
        assert check.follows(_true_reading(c, 105.0))
    check.light_moved()
    # The new light's first readings have none below them to be refused by: they wait for a pair.
    trusted = [check.follows(_true_reading(c_mm, 90.0)) for c_mm in np.linspace(1.15, 0.6, 23)]
    assert not trusted[0] and all(trusted[trusted.index(True):]) and trusted.index(True) < 10, trusted
    assert not check.doubted and check.refused == 0
    check.reset()  # a new approach's first light: trusted from its first reading
    assert check.follows(_true_reading(1.0, 90.0))
