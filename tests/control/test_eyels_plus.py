"""eyels+: bounded proportional, combined steps; stand-off only from image cues; and its config."""

from __future__ import annotations

import pytest

from app.config import ScenarioError
from app.control import CONTROLLERS, ControllerConfig, make_controller
from app.control.config import MODEL_TEST, parse_controller_config
from app.eval.session import Session
from app.sim.sampling import sample_scenario
from tests.control.test_paper import frame


def test_factory_knows_both_and_refuses_others():
    assert CONTROLLERS == ("paper", "eyels+")
    assert make_controller("eyels+").name == "eyels+"
    with pytest.raises(ValueError, match="allowed: paper, eyels\\+"):
        make_controller("pid")


def test_config_defaults_and_model_test_preset():
    c = ControllerConfig()
    assert (c.sigma_align_ang_deg, c.sigma_align_dis_px, c.sigma_close_px, c.sigma_app_px) == (3, 2, 100, 15)
    assert (c.step_v_deg, c.step_h_deg, c.step_r_mm) == (0.2, 0.2, 0.167)
    assert (MODEL_TEST.sigma_app_px, MODEL_TEST.step_v_deg, MODEL_TEST.step_r_mm) == (45, 0.05, 0.01)


@pytest.mark.parametrize(("data", "field"), [({"sigma_app_px": 0}, "sigma_app_px"),
                                             ({"step_r_mm": -1}, "step_r_mm"),
                                             ({"sigma_apps_px": 3}, "sigma_apps_px")])
def test_config_refusals_name_the_field(data, field):
    with pytest.raises(ScenarioError, match=f"controller.{field}"):
        parse_controller_config(data)


def test_proportional_steps_never_exceed_the_papers():
    cfg = ControllerConfig()
    ctl = make_controller("eyels+")
    for f in (frame(d_n_t=200.0, heading_deg=20.0), frame(d_n_t=80.0, esp_x=900.0), frame(d_n_t=300.0, esp_x=705.0)):
        c = ctl.decide(f).command
        assert abs(c.dr_mm) <= cfg.step_r_mm and abs(c.dh_deg) <= cfg.step_h_deg and abs(c.dv_deg) <= cfg.step_v_deg


def test_small_heading_error_gives_a_small_turn_combined_with_insertion():
    d = make_controller("eyels+").decide(frame(d_n_t=300.0, heading_deg=0.05, esp_x=705.0))
    assert 0 < -d.command.dh_deg < 0.1  # proportional, not a full Δ_H
    assert d.command.dr_mm > 0  # moves toward the target in the same step


def test_retinal_target_is_not_handed_off_without_a_height_measurement():
    # Tip right over a retinal target with its shadow close: the paper hands off (line 3), eyels+
    # does not know the tip's height yet and backs off instead.
    f = frame(d_n_t=1.0, esp_x=505.0, shadow_tip=(505.0, 496.0), target_type="retinal")
    assert make_controller("paper").decide(f).phase == "landed"
    d = make_controller("eyels+").decide(f)
    assert d.phase != "landed" and not d.done and d.command.dr_mm < 0


@pytest.mark.parametrize("seed", [0, 1, 3])
def test_eyels_plus_lands_with_fewer_steps_than_paper(seed):
    cfg = sample_scenario(seed)
    paper, plus = Session(cfg, "paper"), Session(cfg, "eyels+")
    assert plus.run() == "landed" and paper.run() == "landed"
    assert len(plus.history) < len(paper.history)
    assert plus.min_clearance_mm > 0


def test_a_gap_that_may_read_long_hands_the_decisions_to_the_papers_rules():
    # eyels+'s height estimates rest on gap slopes over a few px: from YOLO's or classical's gap
    # (several px of possible excess) the paper decides, and says so in every decision.
    from dataclasses import replace

    from app.control.paper import PaperController

    for f in (frame(d_n_t=200.0, heading_deg=20.0), frame(d_n_t=80.0, esp_x=900.0), frame(d_n_t=300.0, esp_x=705.0)):
        plus, paper = make_controller("eyels+"), PaperController()
        long_read = replace(f, gap_excess_px=6.5)
        d, p = plus.decide(long_read), paper.decide(long_read)
        assert d.command == p.command and d.phase == p.phase
        assert d.numbers["paper_rules"] == 1.0 and "eyels+ on the paper's rules" in d.explanation
        own = make_controller("eyels+").decide(replace(f, gap_excess_px=0.5))  # nearly unbiased: its own
        assert "paper_rules" not in own.numbers
    # On its own eyels+ combines moves where the paper moves one joint: the test could fail.
    f = frame(d_n_t=300.0, esp_x=705.0)
    assert make_controller("eyels+").decide(f).command != PaperController().decide(f).command
