"""The Gymnasium environment ``EyeLS/TargetApproach-v0`` (importing this registers it)."""

from __future__ import annotations

import gymnasium as gym

from app.env.core import EyeLSEnv, RewardConfig
from app.env.faults import Faults
from app.env.policy import ControllerPolicy, policy_episode

ENV_ID = "EyeLS/TargetApproach-v0"
if ENV_ID not in gym.registry:
    gym.register(id=ENV_ID, entry_point="app.env.core:EyeLSEnv")

__all__ = ["ENV_ID", "ControllerPolicy", "EyeLSEnv", "Faults", "RewardConfig", "policy_episode"]
