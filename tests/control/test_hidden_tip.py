"""A needle tip that stops moving in the image while the needle is inserted is hidden (behind a
floating target): the retina guard lets no descent through until it is seen moving again."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from app.control.config import ControllerConfig
from app.control.hidden_tip import HIDDEN_AFTER_MM
from app.sim.state import NeedleCommand
from tests.control.test_guard import frame, guarded

STEP_MM = ControllerConfig().step_r_mm
RATE_PX_PER_MM = 30.0


def _run(xs: list[float], target_type: str = "floating") -> list:
    """The guard's decisions on an inserting controller, the tip read at ``xs`` (px) in turn, its
    shadow 60 px beyond it (far from the retina)."""
    guard = guarded(NeedleCommand(STEP_MM, 0.0, 0.0))
    return [guard.decide(replace(frame(60.0, tip=(x, 500.0)), target_type=target_type)) for x in xs]


def _advancing(n: int, x0: float = 300.0) -> list[float]:
    return [x0 + k * RATE_PX_PER_MM * STEP_MM for k in range(n)]


def test_a_tip_that_moves_with_each_insertion_is_let_through() -> None:
    assert all(d.command.dr_mm > 0 for d in _run(_advancing(12)))


def test_a_tip_standing_still_under_insertion_at_a_floating_target_backs_off() -> None:
    seen = _advancing(6)
    stands = [seen[-1] + 0.3 * (k % 2) for k in range(6)]  # the read tip jitters in place
    decisions = _run(seen + stands)
    still_after = int(np.ceil(HIDDEN_AFTER_MM / STEP_MM))
    assert all(d.command.dr_mm > 0 for d in decisions[:len(seen) + still_after - 1])
    held = decisions[len(seen) + still_after]
    assert held.phase == "safety" and held.command.dr_mm < 0 and held.command.dv_deg > 0
    assert "hardly moved in the image" in held.explanation and "floating target" in held.explanation


def test_the_tip_seen_moving_again_ends_the_hold() -> None:
    seen = _advancing(6)
    stands = [seen[-1]] * 5
    back = [seen[-1] - 20.0]  # the retreat shows the tip again, clearly moved
    decisions = _run(seen + stands + back + _advancing(3, seen[-1] - 20.0 + RATE_PX_PER_MM * STEP_MM))
    assert decisions[len(seen) + len(stands) - 1].phase == "safety"
    assert all(d.command.dr_mm > 0 for d in decisions[len(seen) + len(stands):])


def test_a_retinal_target_hides_nothing() -> None:
    seen = _advancing(6)
    decisions = _run(seen + [seen[-1]] * 6, "retinal")
    assert all(d.command.dr_mm > 0 for d in decisions)


def test_a_slow_retreat_that_shows_the_tip_moving_ends_the_hold_too() -> None:
    # Traced on yolo seed 708093468: retreats at 1/5 of the step moved the tip 3-5 px a frame, under
    # what one frame must show, and the hold went on until the needle left the view.
    seen = _advancing(6)
    stands = [seen[-1]] * 5
    per_frame_px = 0.5 * 0.1 * RATE_PX_PER_MM  # under SEEN_MOVING_MM of the rate, a frame
    back = [seen[-1] - per_frame_px * (k + 1) for k in range(6)]
    decisions = _run(seen + stands + back)
    assert decisions[len(seen) + len(stands) - 1].phase == "safety"
    after = decisions[len(seen) + len(stands):]
    assert after[0].phase == "safety"  # moved too little yet
    assert any(d.command.dr_mm > 0 for d in after)  # moved enough in all: seen again
