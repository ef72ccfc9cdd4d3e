"""Time N random-action environment steps (rendered) against N session steps, same perception.

    PYTHONPATH=. python benchmarks/bench_env.py --perception classical --steps 1000

The environment renders every frame (its observation; ``render()`` returns the same frame) and its
perception reads that frame; the session's image perception renders its own. Episodes that end are
reset, in both. A printout, not a test: the figures depend on the machine.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from app.env import EyeLSEnv
from app.eval.episode import scenario_for
from app.eval.session import Session


def time_env(perception: str, steps: int, seed: int) -> float:
    env = EyeLSEnv(perception=perception, render_mode="rgb_array")
    rng = np.random.default_rng(seed)
    env.reset(seed=seed)
    t0 = time.perf_counter()
    for i in range(steps):
        move = rng.uniform(-1.0, 1.0, 3) * np.array([0.2, 0.5, 0.5])  # small random increments
        _, _, terminated, truncated, _ = env.step({"move": move, "hand_off": 0})
        env.render()
        if terminated or truncated:
            env.reset(seed=seed + i + 1)
    return time.perf_counter() - t0


def time_session(perception: str, steps: int, seed: int, controller: str) -> float:
    s = Session(scenario_for(seed), controller, perception)
    t0 = time.perf_counter()
    for i in range(steps):
        s.step()
        if s.done:
            s = Session(scenario_for(seed + i + 1), controller, perception)
    return time.perf_counter() - t0


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--perception", default="classical")
    p.add_argument("--steps", type=int, default=1000)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--controller", default="eyels+", help="the session's controller")
    a = p.parse_args()
    time_session(a.perception, 5, a.seed, a.controller)  # warm the caches (renderer views, textures)
    env_s = time_env(a.perception, a.steps, a.seed)
    ses_s = time_session(a.perception, a.steps, a.seed, a.controller)
    print(f"perception {a.perception}, {a.steps} steps each")
    print(f"  env (random actions, rendered): {env_s:7.2f} s  ({env_s / a.steps * 1e3:6.2f} ms/step)")
    print(f"  session ({a.controller}):          {ses_s:7.2f} s  ({ses_s / a.steps * 1e3:6.2f} ms/step)")
    print(f"  env / session: {env_s / ses_s:.2f}x (target <= 1.2x)")


if __name__ == "__main__":
    main()
