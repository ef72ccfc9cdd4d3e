"""Faults (:mod:`app.eval.faults`) as a Gymnasium wrapper.

The faults act inside the step, where the session puts them: perception faults on the features that
both the policy and the retina shield read, step error and the pivot offset on the motion the robot
makes after the shield. A wrapper that bent observations or actions from outside would let the
shield check a command other than the one the robot makes.
"""

from __future__ import annotations

import gymnasium as gym

from app.eval.faults import FaultConfig, parse_faults


class Faults(gym.Wrapper):
    """Seeded faults in every episode of the wrapped environment (the episode's seed seeds them)."""

    def __init__(self, env: gym.Env, faults: FaultConfig | str) -> None:
        super().__init__(env)
        self.config = parse_faults(faults) if isinstance(faults, str) else faults
        env.unwrapped.faults = self.config

    def reset(self, **kwargs):
        self.env.unwrapped.faults = self.config
        return self.env.reset(**kwargs)
