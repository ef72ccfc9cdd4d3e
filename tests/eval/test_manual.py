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
