import dataclasses

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from app.config import ScenarioConfig
from app.sim import NeedleCommand, clearance_mm, keypoints, move_light, reset, sample_scenario, step
from app.sim.sampling import FLOATING_MIN_CLEARANCE_MM


@settings(max_examples=20, deadline=None)
@given(st.integers(0, 2**31 - 1))
def test_same_seed_same_scenario(seed):
    assert sample_scenario(seed).model_dump() == sample_scenario(seed).model_dump()


def test_different_seeds_differ():
    assert sample_scenario(1).model_dump() != sample_scenario(2).model_dump()


def test_sampled_scenarios_respect_constraints():
    kinds = []
    for seed in range(1000):
        cfg = sample_scenario(seed)
        state = reset(cfg)
        kps = keypoints(state)
        assert kps["target"].visible and kps["needle_tip"].visible and kps["light_tip"].visible
        p = np.array(cfg.target.position_mm)
        assert p[0] ** 2 + p[1] ** 2 <= 36.0
        if cfg.target.type == "floating":
            assert 12.0 - np.linalg.norm(p) >= FLOATING_MIN_CLEARANCE_MM
        else:
            assert abs(np.linalg.norm(p) - 12.0) < 1e-9
        assert state.light_tip_mm[2] > p[2]
        assert clearance_mm(state.needle, state.scene.needle_rcm_mm, 0.32, 12.0) >= 1.5
        kinds.append(cfg.target.type)
    share = kinds.count("floating") / len(kinds)
    assert 0.43 < share < 0.51  # 46.78 % in the paper (±2.5σ at n = 1000)


def test_step_is_pure_and_deterministic():
    s0 = reset(sample_scenario(5))
    cmd = NeedleCommand(0.2, 1.0, -0.5)
    a, b = step(s0, cmd), step(s0, cmd)
    assert a.state.needle == b.state.needle and a.state.step_index == 1
    assert s0.step_index == 0 and s0.needle != a.state.needle
    assert a.applied == cmd and not a.contact


def test_horizontal_step_keeps_tip_depth():
    s0 = reset(ScenarioConfig())
    s1 = step(s0, NeedleCommand(dh_deg=5.0)).state
    assert abs(s1.needle_tip_mm[2] - s0.needle_tip_mm[2]) < 1e-12


def test_insertion_into_retina_stops_at_contact_and_reports():
    state = reset(ScenarioConfig())
    for _ in range(200):
        res = step(state, NeedleCommand(dr_mm=0.5))
        state = res.state
        if res.contact:
            break
    assert res.contact and state.contact and res.clipped == "retina contact"
    gap = clearance_mm(state.needle, state.scene.needle_rcm_mm, state.scene.needle_radius_mm, 12.0)
    assert 0.0 < gap < 1e-6  # stopped at the retina, never through it
    assert res.applied.dr_mm < 0.5
    # Further insertion is refused; retraction is allowed.
    again = step(state, NeedleCommand(dr_mm=0.5))
    assert again.applied.dr_mm == 0.0 and again.contact
    back = step(state, NeedleCommand(dr_mm=-0.5))
    assert back.applied.dr_mm == -0.5 and not back.contact


def test_joint_limits_clip():
    state = reset(ScenarioConfig())
    res = step(state, NeedleCommand(dv_deg=100.0))
    assert res.state.needle.theta_v_deg == state.config.needle.limits.theta_v_max_deg
    assert res.clipped == "joint limit"


def test_light_moves_separately_and_never_touches():
    state = reset(ScenarioConfig())
    moved = move_light(state, NeedleCommand(dh_deg=3.0)).state
    assert moved.needle == state.needle and moved.light != state.light
    res = move_light(state, NeedleCommand(dr_mm=50.0))
    assert res.clipped is not None
    sc = res.state.scene
    assert clearance_mm(res.state.light, sc.light_rcm_mm, sc.light_radius_mm, 12.0) > 0


def test_keypoints_shadow_hidden_then_visible_as_needle_descends():
    state = reset(ScenarioConfig())
    assert not keypoints(state)["needle_shadow_tip"].visible
    state = dataclasses.replace(state, needle=dataclasses.replace(state.needle, theta_v_deg=-62.0, r_mm=15.0))
    kp = keypoints(state)
    assert kp["needle_shadow_tip"].visible
    assert np.isclose(np.linalg.norm(kp["needle_shadow_tip"].position_mm), 12.0)


def test_retinal_target_shadow_is_target():
    kp = keypoints(reset(ScenarioConfig()))
    assert np.allclose(kp["target"].position_mm, kp["target_shadow"].position_mm)


@pytest.mark.parametrize("seed", [0, 7])
def test_scene_command_json(seed, capsys):
    import json

    from app.cli import main

    assert main(["scene", "--seed", str(seed), "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["camera"]["K"][0][0] == 3300.0 and len(d["camera"]["T_camera_world"]) == 4
    for key in ("tip", "trocar", "shadow_tip"):
        assert len(d["needle"][key]["mm"]) == 3 and len(d["needle"][key]["px"]) == 2
    assert d["target"]["type"] in ("floating", "retinal")
