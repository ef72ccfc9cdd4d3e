"""The paper's Fig. diffcase: detection, the needle holding, manual and automatic light correction."""

import math
from pathlib import Path

import numpy as np
import pytest

from app.config import load_scenario, parse_scenario
from app.control.light_correction import CLOCKWISE, LightCorrectionConfig, LightCorrector
from app.control.measure import measure
from app.control.overlap import esp_ill_conditioned, light_needle_sin, overlap_case
from app.eval.session import Session
from app.perception.features import Features, line_through
from app.sim.state import LightCommand

DIFFCASE = Path(__file__).parents[2] / "static" / "scenarios" / "diffcase.json"


def _f(light=(100.0, 500.0), tip=(500.0, 500.0), shadow=(560.0, 540.0), target_shadow=(620.0, 470.0)) -> Features:
    tip = np.array(tip)
    return Features(
        target_px=np.array([600.0, 470.0]), light_tip_px=np.array(light),
        target_shadow_px=None if target_shadow is None else np.array(target_shadow), needle_tip_px=tip,
        needle_line=line_through(tip - [300.0, 0.0], tip),
        needle_shadow_tip_px=None if shadow is None else np.array(shadow),
        needle_shadow_line=None if shadow is None else line_through(np.array(shadow) - [200.0, 100.0], shadow),
    )


@pytest.mark.parametrize(("kw", "seen", "case"), [
    ({}, True, None),  # shadow beside the needle, p_esp well conditioned
    ({"target_shadow": None}, True, "unlit"),
    ({"shadow": None}, True, "hidden"),  # light in line with the needle, shadow gone under it
    ({"shadow": None}, False, None),  # never seen: shadow enabling, not a hidden shadow
    ({"shadow": None, "light": (500.0, 100.0)}, True, None),  # light across the needle: not hidden
])
def test_overlap_cases(kw, seen, case):
    f = _f(**kw)
    assert overlap_case(f, measure(f), 0.05, seen, 150.0) == case


def test_collinear_shadow_line_is_ill_conditioned():
    # The shadow line runs along the light → target ray: p_esp is a near-parallel intersection.
    f = _f(light=(100.0, 470.0))
    f = Features(**{**f.__dict__, "needle_shadow_line": line_through(np.array([300.0, 470.2]), np.array([560.0, 470.0]))})
    m = measure(f)
    assert m.esp_sin is not None and m.esp_sin < 0.05
    assert esp_ill_conditioned(m, 0.05) and overlap_case(f, m, 0.05, True, 150.0) == "collinear"
    assert not esp_ill_conditioned(measure(_f()), 0.05)


def test_light_needle_sin():
    assert light_needle_sin(_f()) == pytest.approx(0.0, abs=1e-12)
    assert light_needle_sin(_f(light=(500.0, 100.0))) == pytest.approx(1.0)


def test_corrector_turns_clockwise_then_reverses_when_worse_and_gives_up():
    c = LightCorrector(LightCorrectionConfig(step_deg=2.0, max_total_deg=6.0))
    hidden = _f(shadow=None, light=(100.0, 490.0))  # slightly off the needle line
    first = c.propose(hidden)
    assert first == LightCommand(0.0, CLOCKWISE * 2.0, 0.0) and c.active
    worse = _f(shadow=None, light=(100.0, 500.0))  # that step brought the light in line: reverse
    assert c.propose(worse).dh_deg == -CLOCKWISE * 2.0
    assert c.propose(worse, moved=False).dh_deg == CLOCKWISE * 2.0  # refused: reverse again
    assert c.propose(worse) is None and c.exhausted()
    separated = _f(light=(500.0, 100.0))
    assert LightCorrector().propose(separated) is None  # nothing to correct


def test_corrector_keeps_turning_one_way_past_the_usable_separation():
    # The light across the needle (sin 1.0, then 0.99): a lower sine there is no worse, so the
    # turn goes on the same way until the shadow shows (yolo seed 1241873584 turned 1° back and
    # forth about the sine's maximum for 150° and never found it).
    c = LightCorrector()
    square, past = _f(shadow=None, light=(500.0, 100.0)), _f(shadow=None, light=(445.0, 100.0))
    assert light_needle_sin(past) == pytest.approx(0.99, abs=0.005)
    signs = [c.propose(square, force=True).dh_deg]  # the controller asks; the correction goes on by itself
    signs += [c.propose(f).dh_deg for f in (past, past, square)]
    assert signs == [CLOCKWISE] * 4
    assert c.propose(_f(light=(445.0, 100.0))) is None  # the shadow is out: done


def test_corrector_reverses_a_turn_that_darkens_the_tip_s_spot():
    # The "dark" case: the retina where the tip's shadow must fall is too dark. A turn that
    # darkens it more is reversed (yolo seed 319577159 turned one way for 150°, 0.15 → 0.05).
    from dataclasses import replace

    c = LightCorrector()
    unseen = _f(shadow=None, light=(500.0, 100.0))  # the light across the needle: the sine is no help
    assert c.propose(replace(unseen, needle_tip_light_share=0.14), force=True).dh_deg == CLOCKWISE
    assert c.propose(replace(unseen, needle_tip_light_share=0.13)).dh_deg == -CLOCKWISE
    assert c.propose(replace(unseen, needle_tip_light_share=0.14)).dh_deg == -CLOCKWISE
    # Lit now, the needle shadow still unseen: not done (handed back then, yolo seed 319577159
    # went on down to the retina with no shadow seen)
    assert c.propose(replace(unseen, needle_tip_light_share=0.2)) is not None
    assert not c.satisfied(replace(_f(light=(500.0, 100.0)), needle_tip_light_share=0.10))  # shadow seen, still dark
    assert c.satisfied(replace(_f(light=(500.0, 100.0)), needle_tip_light_share=0.20))


@pytest.fixture(scope="module")
def diffcase():
    return load_scenario(DIFFCASE)


@pytest.mark.parametrize("controller", ["paper", "eyels+"])
def test_diffcase_stops_for_the_light_and_the_needle_holds(diffcase, controller):
    s = Session(diffcase, controller, stop_on_light_correction=False, max_steps=400)
    while not s.done and (not s.history or s.history[-1].decision.phase != "light_correction_needed"):
        s.step()
    assert s.history[-1].decision.phase == "light_correction_needed"
    pose = s.state.needle
    for _ in range(5):  # nobody moves the light: the controller keeps asking and the needle holds
        rec = s.step()
        assert rec.decision.phase == "light_correction_needed" and rec.applied.is_zero()
    assert s.state.needle == pose and not s.state.contact


@pytest.mark.parametrize("controller", ["paper", "eyels+"])
def test_diffcase_manual_light_move_lands(diffcase, controller):
    s = Session(diffcase, controller, parts="all")  # the faithful paper cycles there (docs/api.md)
    assert s.run() == "failed" and s.reason == "light_correction_needed"
    shadow_before = s.features.target_shadow_px
    z = float(s.state.light_tip_mm[2])
    s.move_light(LightCommand(0.0, -12.0, 0.0))  # the operator turns the light 12° clockwise
    assert float(s.state.light_tip_mm[2]) == pytest.approx(z)  # a horizontal rotation keeps the depth
    assert s.run() == "landed" and s.min_clearance_mm > 0
    # the target's shadow moved with the light and was re-observed (a retinal target is its own shadow)
    assert s.history[-1].features.target_shadow_px is not None and shadow_before is not None


@pytest.mark.parametrize("controller", ["paper", "eyels+"])
def test_diffcase_auto_light_lands_keeping_the_light_above_the_target(diffcase, controller):
    s = Session(diffcase, controller, auto_light=True)
    z0 = float(s.state.light_tip_mm[2])
    lights = []
    while not s.done:
        lights.append(float(s.step().state.light_tip_mm[2]))
    assert s.outcome == "landed" and not s.state.contact
    phases = {r.decision.phase for r in s.history}
    assert "light_correction" in phases and s.light_corrector.total_deg > 0
    assert np.allclose(lights, z0) and min(lights) > float(s.state.target_mm[2])
    assert not math.isclose(s.state.light.theta_h_deg, diffcase.light.pose.theta_h_deg)


def test_light_move_below_the_target_is_refused(diffcase):
    data = diffcase.model_dump()
    data["target"] = {"type": "floating", "position_mm": (0.3, -0.3, -6.0), "radius_mm": 0.25}
    s = Session(parse_scenario(data), "paper")
    before = s.state.light
    result = s.move_light(LightCommand(3.0, 0.0, -20.0))  # deeper and steeper: tip below the target
    assert result.clipped == "light must stay above the target" and s.state.light == before
    assert s.move_light(LightCommand(0.0, 5.0, 0.0)).clipped is None  # a horizontal turn is fine


def test_switching_auto_light_on_resumes_a_stopped_session(diffcase):
    s = Session(diffcase, "eyels+")
    assert s.run() == "failed" and s.reason == "light_correction_needed"
    s.set_auto_light(True)
    assert not s.done and s.run() == "landed"


def test_auto_light_giving_up_mid_correction_stops_for_the_operator(diffcase):
    """The bound reached while correcting hands the needle to the operator even when the frame no
    longer shows why the light was asked for (the controller would go on, e.g. blind)."""
    from app.eval.light_assist import auto_light_decision

    s = Session(diffcase, "paper", auto_light=True)
    f = _f(shadow=None, light=(100.0, 490.0))  # still hidden: the corrector wants to go on
    c = LightCorrector(LightCorrectionConfig(step_deg=2.0, max_total_deg=4.0))
    assert auto_light_decision(s, c, f, None).phase == "light_correction"  # not asked, not active: a first step
    assert auto_light_decision(s, c, f, None).phase == "light_correction"
    gave_up = auto_light_decision(s, c, f, None)
    assert gave_up.phase == "light_correction_needed" and "gave up after 4°" in gave_up.explanation
    assert gave_up.command.is_zero()
    c = LightCorrector(LightCorrectionConfig(step_deg=2.0, max_total_deg=2.0))
    assert auto_light_decision(s, c, f, None).phase == "light_correction"
    in_view = _f(light=(100.0, 490.0))  # the shadow out again, if not as far apart as aimed for
    assert auto_light_decision(s, c, in_view, None) is None and c.exhausted()  # the controller goes on
    done = LightCorrector()
    assert auto_light_decision(s, done, _f(light=(500.0, 100.0)), None) is None  # satisfied: the controller goes on


def test_corrector_lengthens_the_tips_shadow_until_the_light_is_farther_from_the_tip():
    # A stop for the surgeon: the light 100 px from the tip, to be taken to 150 px.
    c = LightCorrector(LightCorrectionConfig(step_deg=1.0))
    assert c.propose(_f(light=(500.0, 400.0)), lengthen=True) == LightCommand(0.0, CLOCKWISE, 0.0)
    assert c.lengthening and c.lengthen_to_px == pytest.approx(150.0)
    nearer = c.propose(_f(light=(500.0, 410.0)))  # the light came nearer the tip: turn the other way
    assert nearer.dh_deg == -CLOCKWISE
    assert c.propose(_f(light=(500.0, 380.0))).dh_deg == -CLOCKWISE  # farther: go on
    unlit = c.propose(_f(light=(500.0, 340.0), target_shadow=None))  # the target's shadow went dark
    assert unlit.dh_deg == CLOCKWISE
    assert c.propose(_f(light=(500.0, 345.0))) is None  # lit, and 155 px away: done
    assert not c.lengthening and not c.active
    # Separating again afterwards is the separation goal, with the light far from the needle line.
    assert c.propose(_f(light=(500.0, 100.0))) is None


def test_a_lengthening_stops_where_the_bound_is_spent():
    c = LightCorrector(LightCorrectionConfig(step_deg=2.0, max_total_deg=4.0))
    f = _f(light=(500.0, 400.0))
    assert c.propose(f, lengthen=True) is not None and c.propose(f) is not None
    assert c.propose(f) is None and c.exhausted() and not c.lengthening
    assert c.propose(f, lengthen=True) is None  # a later stop for the surgeon stands


def test_a_light_right_over_the_tip_is_turned_away_from_it():
    c = LightCorrector()
    assert c.propose(_f(light=(500.0, 500.0)), lengthen=True) is not None
    assert c.lengthen_to_px == pytest.approx(1.5)
