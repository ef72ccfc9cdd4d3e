"""The project's controllers ("paper", "eyels+") as policies in :class:`app.env.core.EyeLSEnv`.

The policy decides on ``env.unwrapped.features`` (the environment's perception of the frame) and explains
each action to the environment with its decision, so that an environment episode is recorded like
a session's: the same phases, hand-off and stops, and the same record as ``eyels autorun`` and the
benchmark on the same seed (:func:`policy_episode`).
"""

from __future__ import annotations

import numpy as np

from app.control.config import ControllerConfig
from app.control.parts import resolve_parts
from app.control.watchdog import WatchdogConfig, make_supervised
from app.env.core import HAND_OFF, EyeLSEnv


def action_of(decision) -> dict:
    """The environment action that carries out a decision."""
    c = decision.command
    return {"move": np.array([c.dr_mm, c.dh_deg, c.dv_deg], dtype=np.float64),
            "hand_off": int(decision.phase == HAND_OFF)}


class ControllerPolicy:
    """A project controller (supervised by the perception watchdog, as in a session) acting in ``env``.

    Binding makes the controller the environment's advisor: the retina shield reads its safety model
    and tells it when it sent another command than the one asked for, as the session does."""

    def __init__(self, name: str, env, config: ControllerConfig | None = None, parts=None) -> None:
        self.env: EyeLSEnv = env.unwrapped
        self.name = name
        latency = 0 if self.env.faults is None else self.env.faults.latency_frames
        # The parts of "paper" as a session picks them (app.control.parts): by default the perception's.
        self.controller = make_supervised(name, config or self.env.controller_config,
                                          WatchdogConfig(latency_frames=latency), resolve_parts(parts, self.env.perception))
        self.env.advisor = self.controller

    def reset(self) -> None:
        self.controller.reset()

    def __call__(self, obs: dict, info: dict) -> dict:
        if info.get("light_correcting"):  # the light corrector moves; the session does not ask the controller
            return {"move": np.zeros(3), "hand_off": 0}
        decision = self.controller.decide(self.env.features)
        self.env.explain(decision)
        return action_of(decision)


def policy_episode(seed: int, controller: str, perception: str = "oracle", env=None) -> dict:
    """One environment episode of a project controller from the seeded scenario; its benchmark record
    (:func:`app.eval.episode.episode_record`)."""
    from app.eval.episode import episode_record

    env = env or EyeLSEnv(perception=perception)
    policy = ControllerPolicy(controller, env)
    obs, info = env.reset(seed=seed)
    policy.reset()
    done = False
    while not done:
        obs, _, terminated, truncated, info = env.step(policy(obs, info))
        done = terminated or truncated
    u = env.unwrapped
    return episode_record(u.session, u.start_state, seed, controller, u.perception, u.auto_light)
