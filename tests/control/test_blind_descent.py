"""Guard rule 7: with no shadow seen near the target, a descent (an insertion or a turn down) while
the needle covers so much of the light ray past its tip that the tip's shadow would stay under it
until near the retina is a blind descent: the guard stops and asks for the light instead."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from app.control.base import LIGHT_NEEDED
from app.control.config import ControllerConfig
from app.control.overlap import HIDDEN_COVER_SHARE, hidden_cover_share
from app.sim.state import NeedleCommand
from tests.control.test_guard import frame, guarded

STEP_MM = ControllerConfig().step_r_mm
TIP = np.array([500.0, 500.0])  # the needle points +x, its trocar to the left
COVER_PX = 40.0
INSERT = NeedleCommand(STEP_MM, 0.0, 0.0)


def _frame(light_px: np.ndarray, cover_px: float | None = COVER_PX, gap_px: float | None = None):
    return replace(frame(gap_px, tip=tuple(TIP)), light_tip_px=np.asarray(light_px, float), needle_cover_px=cover_px)


def _decide(f, cmd: NeedleCommand = INSERT):
    return guarded(cmd).decide(f)


def test_the_share_is_the_cover_over_the_light_to_tip_distance() -> None:
    assert hidden_cover_share(_frame(TIP + [0.0, 80.0])) == COVER_PX / 80.0
    assert hidden_cover_share(_frame(TIP + [0.0, 80.0], cover_px=None)) is None  # the oracle: not measured


def test_an_insertion_with_the_shadow_under_the_needle_stops_for_the_light() -> None:
    light = TIP + [0.0, 0.9 * COVER_PX / HIDDEN_COVER_SHARE]  # the light a little too near the tip
    d = _decide(_frame(light))
    assert d.phase == LIGHT_NEEDED and d.command.is_zero() and not d.done
    assert d.numbers["guard_cover_share"] > HIDDEN_COVER_SHARE
    assert "would stay under the needle" in d.explanation and "Move the light" in d.explanation
    assert "Inserting." in d.explanation  # what it stopped instead of


def test_a_light_far_enough_from_the_tip_lets_the_insertion_through() -> None:
    d = _decide(_frame(TIP + [0.0, 1.1 * COVER_PX / HIDDEN_COVER_SHARE]))
    assert d.phase == "insertion" and d.command.dr_mm > 0


def test_only_descents_without_a_shadow_reading_are_stopped() -> None:
    near = TIP + [0.0, 60.0]
    assert _decide(_frame(near), NeedleCommand(0.0, 0.2, 0.0)).command.dh_deg > 0  # a turn passes
    assert _decide(_frame(near), NeedleCommand(0.0, 0.0, 0.2)).command.dv_deg > 0  # so does one up
    assert _decide(_frame(near), NeedleCommand(0.0, 0.0, -0.2)).phase == LIGHT_NEEDED  # one down does not
    assert _decide(_frame(near), NeedleCommand(-STEP_MM, 0.0, 0.0)).command.dr_mm < 0  # a retreat passes
    assert _decide(_frame(near, cover_px=None)).command.dr_mm > 0  # the oracle sees under the needle
    # With a shadow seen, the gap rules judge (rule 4 there: a shadow so near may be the shaft's).
    assert _decide(_frame(near, gap_px=300.0)).phase == "insertion"


def test_far_from_the_target_the_light_says_too_little_to_stop() -> None:
    # The light is aimed at the target; far from it the tip may even be above the light tip.
    far = replace(_frame(TIP + [0.0, 60.0]), target_px=TIP + [ControllerConfig().sigma_close_px + 50.0, 0.0])
    assert _decide(far).command.dr_mm > 0


def test_a_light_over_the_tip_stops_for_the_light() -> None:
    d = _decide(_frame(TIP.copy()))
    assert d.phase == LIGHT_NEEDED and "within 100 %" in d.explanation
