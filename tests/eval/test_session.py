"""The shared session loop, the simulated robot and the operator's actions."""

from __future__ import annotations

import numpy as np
import pytest

from app.config import ScenarioError, TargetConfig
from app.errors import UserError
from app.eval.session import Session
from app.sim.robot import SimRobot
from app.sim.sampling import sample_scenario
from app.sim.state import NeedleCommand, reset


def test_sim_robot_returns_what_was_applied_after_clipping():
    state = reset(sample_scenario(2))
    robot = SimRobot(state)
    assert robot.send_command(NeedleCommand(0.1, 0.5, -0.2)) == NeedleCommand(0.1, 0.5, -0.2)
    applied = robot.send_command(NeedleCommand(dr_mm=50.0))  # far past r_max and the retina
    assert applied.dr_mm < 50.0 and robot.last.clipped is not None
    assert robot.world.state.needle.r_mm == pytest.approx(state.needle.r_mm + 0.1 + applied.dr_mm)


def test_session_steps_are_deterministic_and_recorded():
    a, b = Session(sample_scenario(4), "paper"), Session(sample_scenario(4), "paper")
    for _ in range(30):
        ra, rb = a.step(), b.step()
        assert ra.state.needle == rb.state.needle and ra.decision == rb.decision
    assert [r.step_index for r in a.history] == list(range(30))
    j = a.history[-1].to_json()
    assert {"needle_pose", "features", "decision", "applied", "clearance_mm"} <= set(j)


def test_session_stops_once_done():
    s = Session(sample_scenario(0), "eyels+")
    assert s.run() == "landed" and s.done
    n, pose = len(s.history), s.state.needle
    s.step()
    assert len(s.history) == n and s.state.needle == pose


def test_stuck_after_max_steps():
    s = Session(sample_scenario(0), "paper", max_steps=5)
    assert s.run() == "stuck" and len(s.history) == 5


def test_bad_names_are_user_errors():
    with pytest.raises(UserError, match="controller"):
        Session(sample_scenario(0), "pid")
    s = Session(sample_scenario(0))
    with pytest.raises(UserError, match="perception"):
        s.set_perception("telepathy")
    with pytest.raises(UserError, match="controller"):
        s.set_controller("pid")
    assert s.controller.name == "paper"


def test_light_never_goes_below_the_target():
    s = Session(sample_scenario(3))
    s.set_target(TargetConfig(type="floating", position_mm=(0.0, 0.0, -1.0)))  # just below the light
    before = s.state.light
    res = s.move_light(NeedleCommand(dr_mm=3.0))  # down the light axis, past z = -1
    assert res.clipped == "light must stay above the target" and s.state.light == before
    ok = s.move_light(NeedleCommand(dh_deg=1.0))
    assert ok.clipped is None and s.state.light != before


def test_set_target_validates_and_changes_nothing_on_error():
    s = Session(sample_scenario(3))
    target = s.state.target_mm.copy()
    with pytest.raises(ScenarioError, match="target.position_mm"):
        s.set_target(TargetConfig(type="floating", position_mm=(0.0, 0.0, -30.0)))
    assert np.array_equal(s.state.target_mm, target)
    s.set_target(TargetConfig(type="floating", position_mm=(0.5, 0.5, -8.0)))
    assert np.allclose(s.state.target_mm, [0.5, 0.5, -8.0]) and s.state.target_type == "floating"


class _StopsForTheSurgeon:
    """A controller that stops at once for the surgeon, as "paper" does in a cycle no tuning broke."""

    name = "paper"

    def reset(self) -> None:
        pass

    def decide(self, f):
        from app.control.base import STOP, Decision

        return Decision("stuck", None, STOP, {}, "Stopping for the surgeon.", done=True)


def test_a_light_move_resumes_a_stop_for_the_surgeon_but_not_the_step_limit():
    from app.sim.state import LightCommand
    from app.ui.status import status_markdown

    s = Session(sample_scenario(0), "paper")
    real, s.controller = s.controller, _StopsForTheSurgeon()
    s.step()
    assert s.done and (s.outcome, s.reason) == ("stuck", "stuck")
    assert "STOPPED FOR THE SURGEON" in status_markdown(s, s.history[-1], 1, running=False, stopped=False)
    s.controller = real
    assert s.move_light(LightCommand(0.0, 2.0, 0.0)).clipped is None
    assert not s.done and s.step().decision.phase != "stuck" and len(s.history) == 2
    t = Session(sample_scenario(0), "paper", max_steps=1)
    assert t.run() == "stuck"
    t.move_light(LightCommand(0.0, 2.0, 0.0))
    assert t.done and t.reason == "no landing in 1 steps"
    assert "**STUCK** (no landing in 1 steps)" in status_markdown(t, t.history[-1], 1, running=False, stopped=False)


def test_with_the_automatic_light_a_stop_for_the_surgeon_first_lengthens_the_tips_shadow():
    from app.control.base import CORRECTING
    from app.control.light_correction import LightCorrectionConfig, LightCorrector

    s = Session(sample_scenario(0), "paper", auto_light=True)
    s.controller = _StopsForTheSurgeon()
    light_before = s.state.light_tip_mm.copy()
    rec = s.step()
    assert not s.done and rec.decision.phase == CORRECTING and "lengthen the tip's shadow" in rec.decision.explanation
    assert not np.allclose(s.state.light_tip_mm, light_before)
    assert s.light_corrector.lengthening  # it goes on turning the light next frame, the controller not asked
    rec = s.step()
    assert rec.decision.phase == CORRECTING and len(s.history) == 2
    # With the corrector's bound spent, the stop stands, for the surgeon.
    s = Session(sample_scenario(0), "paper", auto_light=True)
    s.controller, s.light_corrector = _StopsForTheSurgeon(), LightCorrector(LightCorrectionConfig(max_total_deg=0.0))
    s.step()
    assert s.done and (s.outcome, s.reason) == ("stuck", "stuck")


def test_default_parts_follow_the_perception_when_it_is_swapped():
    from app.control.parts import IMAGE_DEFAULT, NONE

    s = Session(sample_scenario(0), "paper")  # the oracle: the paper's method, no part
    assert s.parts == NONE and s.controller.parts == NONE
    s.step()
    s.set_perception("classical")  # image perception: its default parts, in a rebuilt stack
    assert s.parts == IMAGE_DEFAULT and s.controller.parts == IMAGE_DEFAULT and s.controller.name == "paper"
    s.step()
    s.set_perception("oracle")
    assert s.parts == NONE and s.controller.parts == NONE


def test_chosen_parts_stay_when_the_perception_is_swapped():
    s = Session(sample_scenario(0), "paper", parts="step_tuning")
    stack = s.controller
    s.set_perception("classical")
    assert s.parts == {"step_tuning"} and s.controller is stack
