"""The retina shield on its own: what passes, what is shrunk, retractions, the stop for the light,
and how readings lift and carry its bound (the simulator's real scene and poses)."""

from dataclasses import replace

import numpy as np
import pytest

from app.control.base import LIGHT_NEEDED, Decision
from app.control.shield import GainFits, ShieldConfig, ShieldGain, shield_for
from app.eval.episode import scenario_for
from app.sim.state import NeedleCommand, reset


def _true_clearance(state, pose):
    sc = state.scene
    tip = pose.tip_mm(sc.needle_rcm_mm)
    return float(sc.eye_radius_mm - np.linalg.norm(tip) - sc.needle_radius_mm)


@pytest.fixture()
def sim():
    """A scene with the needle inserted along its axis until it is 0.8 mm from the retina
    (there, inserting further costs clearance)."""
    state = reset(scenario_for(5))
    pose = state.needle
    while _true_clearance(state, pose) > 0.8:
        pose = pose.moved(NeedleCommand(0.05, 0.0, 0.0))
    state = replace(state, needle=pose)
    return state, shield_for(state.scene)


def _descend(mm: float) -> Decision:
    return Decision("insertion", None, NeedleCommand(mm, 0.0, 0.0), {}, "inserting")


def test_anatomical_bound_is_the_registered_sphere_less_its_tolerances(sim):
    state, shield = sim
    st = shield.observe_clearance(state.needle, None)
    c = shield.config
    assert st.measured_mm is None
    assert st.bound_mm == pytest.approx(_true_clearance(state, state.needle) - c.radius_tol_mm - c.centre_tol_mm)


def test_a_command_that_gains_clearance_always_passes(sim):
    state, shield = sim
    shield.observe_clearance(state.needle, -5.0)  # no room at all
    back = _descend(-0.2)
    assert shield.check(state.needle, back) is back


def test_a_step_too_long_for_the_bound_is_shrunk_to_what_fits(sim):
    state, shield = sim
    shield.observe_clearance(state.needle, 0.10)
    d = shield.check(state.needle, _descend(2.0))
    frac = d.numbers["shield_fraction"]
    assert 0.0 < frac < 1.0
    assert d.command.dr_mm == pytest.approx(2.0 * frac)
    room = shield.state().bound_mm - shield.config.margin_mm
    assert shield.worst_loss_mm(state.needle, d.command) <= room + 1e-12
    assert "Retina shield" in d.explanation and "shrinking" in d.explanation


def test_a_spent_budget_retracts_then_asks_for_the_light(sim):
    state, shield = sim
    cfg = shield.config
    shield.observe_clearance(state.needle, 0.01)  # below the margin
    pose = state.needle
    for _ in range(cfg.ask_light_after):
        d = shield.check(pose, _descend(0.1))
        assert d.command == NeedleCommand(-cfg.retract_mm, 0.0, 0.0) and "retracting" in d.explanation
        shield.observe_clearance(pose, None)  # no trusted reading comes back
    stop = shield.check(pose, _descend(0.1))
    assert stop.phase == LIGHT_NEEDED and stop.command.is_zero() and "light" in stop.explanation


def test_one_high_reading_does_not_lift_the_bound_the_next_confirms_it(sim):
    state, shield = sim
    pose = state.needle
    shield.observe_clearance(pose, 0.2)
    assert shield.state().measured_mm == pytest.approx(0.2)
    shield.observe_clearance(pose, 1.2)  # far above the last: waits
    assert shield.state().measured_mm == pytest.approx(0.2)
    shield.observe_clearance(pose, 1.15)  # confirmed by the next frame
    assert shield.state().measured_mm == pytest.approx(1.15)
    shield.observe_clearance(pose, 0.3)  # a lower reading always counts
    assert shield.state().measured_mm == pytest.approx(0.3)


def test_the_carried_bound_loses_at_least_what_a_motion_costs(sim):
    state, shield = sim
    pose = state.needle
    shield.observe_clearance(pose, 0.5)
    after = pose.moved(NeedleCommand(0.3, 1.0, -1.0))
    shield.moved(pose, after)
    lost = _true_clearance(state, pose) - _true_clearance(state, after)
    assert lost > 0
    assert shield.state().measured_mm <= 0.5 - lost


def test_margin_and_step_error_allowance_come_from_the_config(sim):
    state, _ = sim
    tight = shield_for(state.scene, ShieldConfig(overshoot=0.0))
    loose = shield_for(state.scene, ShieldConfig(overshoot=1.0))
    cmd = NeedleCommand(0.3, 0.0, 0.0)
    assert loose.worst_loss_mm(state.needle, cmd) == pytest.approx(2.0 * tight.worst_loss_mm(state.needle, cmd))


def _fitted(gap_of, clearances_mm, seed: int = 0):
    """A shield gain fed frames straight down (clearance c at tip z = −c) with the gaps ``gap_of(c)``
    plus 0.3 px of noise."""
    rng = np.random.default_rng(seed)
    gain = ShieldGain(slack_rel=0.045)
    for c in clearances_mm:
        gain.add(np.array([0.0, 0.0, -c]), float(c), float(gap_of(c) + rng.normal(0.0, 0.3)))
    return gain, np.array([0.0, 0.0, -float(np.mean(clearances_mm))])


FITS = GainFits(shaft_radius_mm=0.3, highest_offset_mm=0.5, excess_px=0.0)
CLEARANCES_MM = np.linspace(0.7, 0.3, 12)


def test_a_gap_that_follows_the_clearance_gives_a_gain_bound_above_its_slope():
    gain, tip = _fitted(lambda c: 30.0 * (c + 0.3), CLEARANCES_MM)
    k = gain.k_high(tip, 0.3, FITS)
    assert k is not None and 30.0 < k < 45.0


def test_a_standing_shadow_end_gives_no_gain():
    # The gap hardly changes while the tip comes down 0.4 mm: the fitted slope is noise.
    gain, tip = _fitted(lambda c: 22.0 + 1.0 * (c - 0.5), CLEARANCES_MM)
    assert gain.k_high(tip, 0.3, FITS) is None


def test_a_gain_whose_line_cannot_reach_the_tip_is_not_used():
    # A clear slope of 12 px/mm, but 18 px of gap left where the tip would meet the retina: the
    # line reaches a zero gap only with the registration ~1 mm off, more than the descent allows.
    def gap(c):
        return 12.0 * c + 18.0
    gain, tip = _fitted(gap, CLEARANCES_MM)
    assert gain.k_high(tip, 0.3, FITS) is None
    assert gain.k_high(tip, 0.3, replace(FITS, highest_offset_mm=1.0)) is not None
