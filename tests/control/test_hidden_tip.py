"""A needle tip that stops moving in the image while the needle is inserted is hidden (behind a
floating target): the retina guard lets no descent through until it is seen moving again."""

from __future__ import annotations

import numpy as np

from app.control.base import Decision
from app.control.config import ControllerConfig
from app.control.guard import RetinaGuard
from app.control.hidden_tip import HIDDEN_AFTER_MM
from app.perception.features import Features, line_through
from app.sim.state import NeedleCommand

CFG = ControllerConfig()
STEP_MM = CFG.step_r_mm
RATE_PX_PER_MM = 30.0


def frame(tip_x: float, target_type: str = "floating") -> Features:
    """A needle pointing +x with its tip at ``tip_x``; its shadow 60 px beyond, far from the retina."""
    tip = np.array([tip_x, 500.0])
    shadow = tip + [60.0, 0.0]
    return Features(np.array([900.0, 500.0]), np.array([200.0, 500.0]), np.array([960.0, 500.0]),
                    needle_tip_px=tip, needle_line=line_through(tip - [100.0, 0.0], tip),
                    needle_shadow_tip_px=shadow, needle_shadow_line=line_through(shadow - [100.0, 0.0], shadow),
                    needle_trocar_px=tip - [400.0, 0.0], target_type=target_type)


class Inserting:
    name = "inserting"

    def reset(self) -> None:
        pass

    def decide(self, f: Features) -> Decision:
        return Decision("insertion", "d", NeedleCommand(STEP_MM, 0.0, 0.0), {}, "Inserting.")


def _run(xs: list[float], target_type: str = "floating") -> list[Decision]:
    guard = RetinaGuard(Inserting(), CFG)
    return [guard.decide(frame(x, target_type)) for x in xs]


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
