"""Manual jogs go through the retina shield: shrunk to what fits, or refused with the reason."""

from dataclasses import replace

import pytest

from app.errors import UserError
from app.eval.episode import scenario_for
from app.eval.manual import jog
from app.eval.session import Session
from app.sim.state import NeedleCommand


def _near_retina(s: Session, clearance_mm: float) -> None:
    pose = s.state.needle
    while s._clearance() > clearance_mm:
        pose = pose.moved(NeedleCommand(0.02, 0.0, 0.0))
        s.state = replace(s.state, needle=pose)


def test_a_jog_away_from_the_retina_is_applied():
    s = Session(scenario_for(3), "eyels+")
    before = s.state.needle
    rec = jog(s, NeedleCommand(-0.5, 1.0, 0.5))
    assert rec.applied == NeedleCommand(-0.5, 1.0, 0.5)
    assert s.state.needle != before and s.history[-1] is rec and rec.decision.phase == "manual"


def test_a_jog_toward_the_retina_from_0_1_mm_is_refused_and_nothing_moves():
    s = Session(scenario_for(5), "eyels+")
    _near_retina(s, 0.1)
    pose = s.state.needle
    rec = jog(s, NeedleCommand(0.1, 0.0, 0.0))
    assert rec.applied.is_zero() and s.state.needle == pose and not rec.contact
    assert "refused" in rec.decision.explanation and "Retina shield" in rec.decision.explanation


def test_repeated_jogs_into_the_retina_never_reach_it():
    s = Session(scenario_for(5), "paper")
    for _ in range(200):
        rec = jog(s, NeedleCommand(0.3, 0.5, 0.0))
        assert not rec.contact
    assert s.min_clearance_mm >= 0.02


@pytest.mark.parametrize("cmd, field", [(NeedleCommand(float("nan"), 0.0, 0.0), "dr_mm"),
                                        (NeedleCommand(0.0, 45.0, 0.0), "dh_deg"),
                                        (NeedleCommand(-2.0, 0.0, 0.0), "r_mm")])
def test_a_bad_jog_says_which_field_and_changes_nothing(cmd, field):
    s = Session(scenario_for(3), "eyels+")
    s.state = replace(s.state, needle=replace(s.state.needle, r_mm=1.0))
    pose, n = s.state.needle, len(s.history)
    with pytest.raises(UserError, match=field):
        jog(s, cmd)
    assert s.state.needle == pose and len(s.history) == n


# -- shared control: modes, the suggestion, hand-off and abort ----------------------------------

from app.config import ScenarioConfig  # noqa: E402
from app.eval.manual import ABORTED, HANDED_OFF_BY_HAND, SAFE_DEPTH_MM, scripted_approach  # noqa: E402
from app.eval.shared_control import SharedControl, assisted  # noqa: E402


def _shared(scenario=None, controller="paper") -> SharedControl:
    return SharedControl(Session(scenario or ScenarioConfig(), controller, stop_on_light_correction=False))


def test_a_whole_approach_by_jogs_and_a_hand_off_lands_within_0_3_mm():
    sh = _shared()
    sh.set_mode("manual")
    n = scripted_approach(sh.session, sh.jog)
    record = sh.hand_off()
    s = sh.session
    assert 0 < n == len(s.history) and all(r.decision.phase == "manual" for r in s.history)
    assert s.outcome == "landed" and s.reason == HANDED_OFF_BY_HAND and s.min_clearance_mm > 0
    assert record["xy_error_mm"] < 0.3 and record["target_type"] == "retinal" and record["step"] == n
    assert [e.kind for e in sh.events] == ["mode", "hand_off"] and sh.events[-1].detail == record


def test_manual_mode_shows_the_controllers_suggestion_and_does_not_apply_it():
    sh = _shared()
    sh.set_mode("manual")
    pose = sh.session.state.needle
    assert sh.suggestion is not None and not sh.suggestion.command.is_zero() and sh.suggestion.explanation
    assert sh.session.state.needle == pose and sh.session.history == []
    rec = sh.jog(NeedleCommand(0.0, 0.0, 1.0))
    assert rec.applied == NeedleCommand(0.0, 0.0, 1.0)  # the operator's jog, not the suggestion


def test_assist_keeps_the_controllers_horizontal_alignment():
    sh = _shared()
    sh.set_mode("assist")
    dh = sh.suggestion.command.dh_deg
    assert dh != 0.0  # the default scenario starts with a horizontal alignment
    rec = sh.jog(NeedleCommand(0.2, 0.0, 0.0))
    assert rec.applied == NeedleCommand(0.2, dh, 0.0) and rec.decision.phase == "assist"
    assert assisted(NeedleCommand(0.0, -1.0, 0.0), NeedleCommand(0.0, 3.0, 0.0)).dh_deg == -1.0  # the operator's own


def test_switching_modes_moves_nothing_and_auto_refuses_jogs():
    sh = _shared()
    s = sh.session
    for _ in range(30):
        s.step()
    pose, n = s.state.needle, len(s.history)
    sh.set_mode("manual")
    sh.set_mode("assist")
    sh.set_mode("auto")
    assert s.state.needle == pose and len(s.history) == n
    assert [(e.kind, e.detail["mode"], e.step) for e in sh.events] == [("mode", m, n) for m in ("manual", "assist", "auto")]
    with pytest.raises(UserError, match="mode is auto"):
        sh.jog(NeedleCommand(0.1, 0.0, 0.0))
    with pytest.raises(UserError, match="mode"):
        sh.set_mode("telepathy")
    assert sh.mode == "auto" and len(s.history) == n


def test_auto_then_manual_jogs_then_auto_still_lands():
    sh = _shared()
    s = sh.session
    for _ in range(40):
        s.step()
    sh.set_mode("manual")
    sh.jog(NeedleCommand(0.0, 2.0, 0.0))
    sh.jog(NeedleCommand(-0.3, 0.0, 0.0))
    sh.set_mode("auto")
    assert s.run() == "landed" and not any(r.contact for r in s.history)


def test_abort_retracts_along_the_axis_to_the_safe_depth_and_ends_the_episode():
    sh = _shared()
    s = sh.session
    for _ in range(60):
        s.step()
    before, before_z = s.state.needle, float(s.state.needle_tip_mm[2])
    sh.set_mode("manual")
    rec = sh.abort()
    after = s.state.needle
    assert rec is not None and SAFE_DEPTH_MM <= after.r_mm < before.r_mm - 2.0
    assert (after.theta_h_deg, after.theta_v_deg) == (before.theta_h_deg, before.theta_v_deg)
    assert rec.state.needle_tip_mm[2] > before_z + 1.0 and rec.clearance_mm > 1.0 and not rec.contact
    assert s.outcome == "failed" and s.reason == ABORTED and sh.events[-1].kind == "abort"
    with pytest.raises(UserError, match="episode is over"):
        sh.jog(NeedleCommand(0.1, 0.0, 0.0))
    with pytest.raises(UserError, match="episode is over"):
        sh.hand_off()
