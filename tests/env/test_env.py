"""The Gymnasium environment: the checker, its spaces and episodes, faults, and the controller adapter."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

from app.env import ENV_ID, EyeLSEnv, Faults, policy_episode
from app.errors import UserError
from app.eval.episode import run_episode, scenario_for


def test_check_env_passes():
    env = EyeLSEnv(image_size=(64, 80), render_mode="rgb_array", max_steps=50)
    check_env(env, skip_render_check=False)


def test_registered_and_observes_image_marks_and_joints():
    env = gym.make(ENV_ID, image_size=(48, 64), max_steps=20)
    obs, info = env.reset(seed=3)
    assert obs["image"].shape == (48, 64, 3) and obs["image"].dtype == np.uint8
    assert obs["marks_seen"][0] == 1  # the target is marked
    # the marks are scaled to the observed image: the target mark is in it
    assert 0 <= obs["marks_px"][0][0] < 64 and 0 <= obs["marks_px"][0][1] < 48
    start = info["truth"]["needle_tip_mm"]
    obs2, reward, terminated, truncated, info = env.step({"move": np.array([0.2, 0.0, 0.0]), "hand_off": 0})
    assert obs2["joints"][0] == pytest.approx(obs["joints"][0] + 0.2)
    moved = np.linalg.norm(info["truth"]["needle_tip_mm"] - start)
    assert moved == pytest.approx(0.2, abs=1e-9)
    assert np.isfinite(reward) and info["decision"]["phase"] == "policy"
    assert not terminated and not truncated


def test_truncated_at_the_step_limit_and_hand_off_terminates():
    env = EyeLSEnv(image_size=(32, 32), max_steps=3)
    env.reset(seed=1)
    hold = {"move": np.zeros(3), "hand_off": 0}
    flags = [env.step(hold)[2:4] for _ in range(3)]
    assert flags == [(False, False), (False, False), (False, True)]
    env.reset(seed=1)
    _, reward, terminated, truncated, info = env.step({"move": np.zeros(3), "hand_off": 1})
    assert terminated and not truncated and info["outcome"] == "landed"
    assert reward == 0.0  # handed off far from the target: no bonus, no progress
    with pytest.raises(UserError, match="episode is over"):
        env.step(hold)


def test_actions_are_clipped_to_their_bounds_and_the_joint_limits():
    env = EyeLSEnv(image_size=(32, 32))
    obs, _ = env.reset(seed=2)
    _, _, _, _, info = env.step({"move": np.array([0.0, 0.0, 500.0]), "hand_off": 0})
    assert info["applied"]["dv_deg"] == pytest.approx(10.0)  # the action's bound
    cfg = scenario_for(2)
    r0 = cfg.needle.pose.r_mm
    tight = cfg.model_copy(update={"needle": cfg.needle.model_copy(
        update={"limits": cfg.needle.limits.model_copy(update={"r_max_mm": r0 + 0.3})})})
    env.reset(seed=2, options={"scenario": tight})
    obs, *_ = env.step({"move": np.array([2.0, 0.0, 0.0]), "hand_off": 0})
    assert obs["joints"][0] == pytest.approx(r0 + 0.3)  # the simulator's joint limit
    assert env.session.history[-1].clipped == "joint limit"


@pytest.mark.parametrize("seed,controller", [(0, "paper"), (1, "eyels+"), (5, "paper")])
def test_controller_policy_gives_the_benchmark_record(seed, controller):
    assert policy_episode(seed, controller) == run_episode(seed, controller).record


def test_faults_wrapper_gives_the_faulty_benchmark_record():
    from app.eval.faults import parse_faults

    spec = "jitter_px=2,step_error=0.1"
    env = Faults(EyeLSEnv(image_size=(32, 32)), spec)
    got = policy_episode(4, "eyels+", env=env)
    assert got == run_episode(4, "eyels+", faults=parse_faults(spec)).record
    assert got["faults"] == "jitter_px=2,step_error=0.1"


def test_bad_options_name_the_field():
    env = EyeLSEnv(image_size=(32, 32))
    with pytest.raises(UserError, match="options"):
        env.reset(seed=0, options={"scenery": {}})
    with pytest.raises(UserError, match="image_size"):
        EyeLSEnv(image_size=(4, 4))
    with pytest.raises(UserError, match="perception"):
        EyeLSEnv(perception="sonar")
