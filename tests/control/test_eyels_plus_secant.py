"""eyels+ near the retina: the secant height bound that keeps it off the retina (issue 4 follow-up).

Seed 1481179909 of the 1926-episode benchmark (bench seed 0) once touched the retina: insertion
and downward rotation moved together every step, so the RLS gap fit could not separate them, its
k collapsed and the estimated tip height grew to ~3 mm as the tip reached the retina. Seed
11303643 touched it once the bound held an insertion back for one step and then lapsed.
"""

from __future__ import annotations

import math

import pytest

from app.control import make_controller
from app.control.measure import Measures
from app.eval.episode import run_episode, scenario_for
from app.eval.session import Session
from app.geometry.eye import vertical_clearance_mm
from app.sim.state import NeedleCommand

CONTACT_SEEDS = (1481179909, 11303643)


def _m(gap_px: float | None) -> Measures:
    return Measures(d_n_t_px=10.0, angle_deg=0.0, trocar_based=True, line_offset_px=0.0, ahead_px=10.0,
                    d_n_ns_px=gap_px)


@pytest.mark.parametrize("seed", CONTACT_SEEDS)
def test_regression_seed_lands_without_contact(seed):
    rec = run_episode(seed, "eyels+").record
    assert not rec["contact"]
    assert rec["outcome"] == "landed", rec["reason"]
    assert rec["min_clearance_mm"] > 0.03
    assert 0.05 <= rec["final_clearance_mm"] <= 0.30


@pytest.mark.parametrize("seed", CONTACT_SEEDS)
def test_secant_bound_stays_below_the_true_height_on_the_regression_seeds(seed):
    s = Session(scenario_for(seed), "eyels+", "oracle")
    seen = 0
    while not s.done:
        h_true = float(vertical_clearance_mm(s.state.needle_tip_mm, s.state.scene.eye_radius_mm))
        s.step()
        h_sec = s.controller.policy.secant_height_mm
        if h_sec is not None:
            seen += 1
            assert h_sec <= h_true, (len(s.history), h_sec, h_true)
    assert seen > 10  # the bound was in force through the descent


def test_secant_bound_formula_and_when_it_does_not_apply():
    ctl = make_controller("eyels+").policy
    c = ctl.config
    rate_low = ctl.tip_h.rate[1]  # the least clearance 1 mm of insertion can take (see height.py)
    down = NeedleCommand(c.step_r_mm, 0.0, -0.1)
    h = ctl._secant_height(_m(12.0), _m(10.0), down)
    assert math.isclose(h, 10.0 * c.step_r_mm * rate_low / 2.0)
    up, back = NeedleCommand(c.step_r_mm, 0.0, 0.1), NeedleCommand(-c.step_r_mm, 0.0, 0.0)
    assert ctl._secant_height(_m(12.0), _m(10.0), up) is None  # rotating up, and nothing to carry
    assert ctl._secant_height(_m(None), _m(10.0), down) is None  # no shadow before
    ctl.secant_height_mm = 0.8  # no fresh secant: the last bound is carried
    assert ctl._secant_height(_m(10.0), _m(11.0), back) == 0.8  # the gap grew: kept as it was
    assert math.isclose(ctl._secant_height(_m(10.0), _m(8.0), up), 0.8 * 8.0 / 10.0)  # shrank: scaled
    assert ctl._secant_height(_m(10.0), _m(None), down) is None  # the shadow is gone


def test_floating_target_near_the_retina_is_not_held_back_by_the_bound():
    # The bound once held a floating target 0.66 mm above the retina out of reach (stuck).
    rec = run_episode(319457530, "eyels+").record
    assert rec["target_type"] == "floating"
    assert rec["outcome"] == "landed", rec["reason"]
    assert abs(rec["depth_error_mm"]) <= 0.05 and not rec["contact"]
