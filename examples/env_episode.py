"""One episode in the Gymnasium environment with random actions, then one with the EyeLS policy.

    python examples/env_episode.py --seed 3 --random-steps 50
"""

from __future__ import annotations

import argparse

import gymnasium as gym
import numpy as np

from app import ControllerPolicy

p = argparse.ArgumentParser()
p.add_argument("--seed", type=int, default=3)
p.add_argument("--random-steps", type=int, default=50)
p.add_argument("--controller", default="eyels+", help="paper or eyels+")
a = p.parse_args()

env = gym.make("EyeLS/TargetApproach-v0", image_size=(128, 128), max_steps=a.random_steps)

# Random increments (never handing off): the retina shield has the last word on each of them.
obs, info = env.reset(seed=a.seed)
rng = np.random.default_rng(a.seed)
total, done = 0.0, False
while not done:
    action = {"move": rng.uniform(-1, 1, 3) * np.array([0.2, 1.0, 1.0]), "hand_off": 0}
    obs, reward, terminated, truncated, info = env.step(action)
    total, done = total + reward, terminated or truncated
print(f"random: {info['outcome']} ({info['reason']}), return {total:+.3f}, "
      f"tip {info['truth']['distance_mm']:.2f} mm from the target")

# The project's controller as the policy: it decides on the environment's perception of each frame.
env = gym.make("EyeLS/TargetApproach-v0", image_size=(128, 128))
policy = ControllerPolicy(a.controller, env)
obs, info = env.reset(seed=a.seed)
policy.reset()
total, done, steps = 0.0, False, 0
while not done:
    obs, reward, terminated, truncated, info = env.step(policy(obs, info))
    total, done, steps = total + reward, terminated or truncated, steps + 1
print(f"{a.controller}: {info['outcome']} after {steps} steps, return {total:+.3f}, "
      f"tip {info['truth']['distance_mm']:.3f} mm from the target")
