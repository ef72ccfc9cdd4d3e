"""The Gymnasium environment: one target approach, the policy in place of the controller.

Each step is the session's own (:class:`app.eval.session.Session`): the frame is perceived and shown
to the retina shield, the policy's action is the decision, the shield has the last word on it, and
the robot moves. Observations are what a policy may use in the operating room: the microscope image,
the operator's marks and the robot's joint readings. ``info`` adds the configured perception's
features of the frame (``env.unwrapped.features``: what the project's controllers decide on), the
last step's decision and applied motion, the ground truth and the outcome.
Units and the reward: docs/api.md.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import gymnasium as gym
import numpy as np
from gymnasium import spaces

from app.config import ScenarioConfig, parse_scenario
from app.control.base import STOP, ControllerHooks, Decision
from app.control.config import ControllerConfig
from app.errors import UserError
from app.eval.faults import FaultConfig
from app.eval.manual import MAX_JOG_DEG, MAX_JOG_R_MM
from app.eval.perceive import PERCEPTIONS
from app.eval.session import DEFAULT_MAX_STEPS, Session
from app.perception.features import Features
from app.perception.marks import MARK_NAMES, Mark
from app.sim.state import NeedleCommand

MARKS = MARK_NAMES  # what the operator marks in the image, in this order
# The largest increment one action may ask for (the manual jog's bounds): (Δr mm, Δθh °, Δθv °).
ACTION_HIGH = np.array([MAX_JOG_R_MM, MAX_JOG_DEG, MAX_JOG_DEG])
POLICY = "policy"  # the phase of a step that a plain action (no explanation) made
HAND_OFF = "landed"  # the phase of a hand-off to iOCT


@dataclass(frozen=True)
class RewardConfig:
    """The reward of one step: ``progress_per_mm`` × the decrease of the tip–target distance (mm),
    plus ``handoff_bonus`` × max(0, 1 − tip–target distance / ``handoff_tol_mm``) on a hand-off, less
    ``contact_penalty`` on retina contact."""

    progress_per_mm: float = 1.0
    handoff_bonus: float = 10.0
    handoff_tol_mm: float = 0.5
    contact_penalty: float = 10.0


def _as_scenario(value) -> ScenarioConfig:
    if isinstance(value, ScenarioConfig):
        return value
    if isinstance(value, dict):
        return parse_scenario(value)
    raise UserError(f"options.scenario: {type(value).__name__} is not a ScenarioConfig or a dict")


class EyeLSEnv(gym.Env):
    """``EyeLS/TargetApproach-v0``: land the needle's tip on the target.

    ``perception``: the kind whose features the retina shield reads (and ``info["features"]``
    reports); ``image_size``: (height, width) px of the observed image. The retina shield has the
    last word on every action, as on every motion of the project's controllers.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 30}

    def __init__(self, perception: str = "oracle", image_size: tuple[int, int] = (256, 256),
                 max_steps: int = DEFAULT_MAX_STEPS, render_mode: str | None = None,
                 controller_config: ControllerConfig | None = None, reward: RewardConfig | None = None,
                 auto_light: bool = False) -> None:
        if render_mode not in (None, "rgb_array"):
            raise UserError(f"render_mode: {render_mode!r} (allowed: rgb_array or None)")
        h, w = (int(v) for v in image_size)
        if not (16 <= h <= 4096 and 16 <= w <= 4096):
            raise UserError(f"image_size: {image_size!r} must be (height, width) within 16..4096 px")
        if max_steps <= 0:
            raise UserError(f"max_steps: {max_steps} must be positive")
        if perception not in PERCEPTIONS:
            raise UserError(f"perception: unknown {perception!r} (allowed: {', '.join(PERCEPTIONS)})")
        self.perception, self.image_size, self.max_steps = perception, (h, w), max_steps
        self.render_mode, self.controller_config = render_mode, controller_config
        self.reward_config, self.auto_light = reward or RewardConfig(), auto_light
        self.faults: FaultConfig | None = None  # set by app.env.faults.Faults
        self.advisor = None  # the controller explaining the actions (app.env.policy.ControllerPolicy)
        self.observation_space = spaces.Dict({
            "image": spaces.Box(0, 255, (h, w, 3), np.uint8),
            # The marks in the observed image's pixels (u right, v down); 0, 0 where not seen.
            "marks_px": spaces.Box(-1e5, 1e5, (len(MARKS), 2), np.float64),
            "marks_seen": spaces.MultiBinary(len(MARKS)),
            # r (mm), θh, θv (degrees), as the robot reads them.
            "joints": spaces.Box(np.array([0.0, -np.inf, -90.0]), np.array([np.inf, np.inf, 90.0]), (3,),
                                 np.float64),
        })
        self.action_space = spaces.Dict({
            "move": spaces.Box(-ACTION_HIGH, ACTION_HIGH, (3,), np.float64),  # Δr mm, Δθh °, Δθv °
            "hand_off": spaces.Discrete(2),  # 1: the tip is at the target, hand off to iOCT
        })
        self.session: Session | None = None
        self.features: Features | None = None
        self._explained: Decision | None = None

    # -- gymnasium ----------------------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        from app.eval.episode import scenario_for

        options = options or {}
        unknown = set(options) - {"scenario"}
        if unknown:
            raise UserError(f"options: unknown key {sorted(unknown)[0]!r} (allowed: scenario)")
        episode_seed = int(seed) if seed is not None else int(self.np_random.integers(2**31))
        cfg = _as_scenario(options["scenario"]) if "scenario" in options else scenario_for(episode_seed)
        self.episode_seed = episode_seed
        # A fresh session per episode, as the benchmark builds one: its faults are seeded by the episode.
        self.session = Session(cfg, _PolicySlot(self.advisor), self.perception, self.controller_config, self.max_steps,
                               faults=self.faults, fault_seed=episode_seed, auto_light=self.auto_light)
        self.start_state = self.session.state
        self._explained = None
        obs = self._observe()
        return obs, self._info()

    def step(self, action):
        s = self.session
        if s is None:
            raise UserError("step: call reset() first")
        if s.done:
            raise UserError("step: the episode is over, call reset()")
        before = self._distance_mm()
        s.controller.policy.pending = self._decision(action)
        s.send(self.features, s.decide(self.features))
        terminated = s.outcome in ("landed", "failed") or (s.outcome == "stuck" and s.reason != self._limit_reason)
        truncated = s.outcome == "stuck" and s.reason == self._limit_reason
        obs = self._observe() if not s.done else self._observation(s.camera.grab())
        reward = self._reward(before)
        return obs, reward, terminated, truncated, self._info()

    def render(self):
        if self.render_mode == "rgb_array" and self.session is not None:
            return self.session.camera.grab()
        return None

    # -- the policy's explanation -------------------------------------------------------------
    def explain(self, decision: Decision) -> None:
        """The decision the next action carries out (a project controller's, see
        :class:`app.env.policy.ControllerPolicy`): its phase, reasons and hand-off are recorded for
        the step when the action's move is its command."""
        self._explained = decision

    def _decision(self, action) -> Decision:
        move = np.clip(np.asarray(action["move"], dtype=np.float64), -ACTION_HIGH, ACTION_HIGH)
        if not np.all(np.isfinite(move)):
            raise UserError(f"action.move: {move.tolist()} must be finite numbers")
        cmd = NeedleCommand(float(move[0]), float(move[1]), float(move[2]))
        explained, self._explained = self._explained, None
        if explained is not None and explained.command == cmd:
            return explained
        if int(action["hand_off"]):
            return Decision(HAND_OFF, None, STOP, {}, "The policy hands off to iOCT.", done=True)
        return Decision(POLICY, None, cmd, {}, "The policy's action.")

    # -- observations -------------------------------------------------------------------------
    @property
    def _limit_reason(self) -> str:
        return f"no landing in {self.max_steps} steps"

    def _observe(self) -> dict:
        image = self.session.camera.grab()  # grabbed once per state: an image perception reads this very one
        self.features = self.session.observe()
        return self._observation(image)

    def _observation(self, image: np.ndarray) -> dict:
        h, w = self.image_size
        scale = np.array([w / image.shape[1], h / image.shape[0]])
        if image.shape[:2] != (h, w):
            image = cv2.resize(image, (w, h), interpolation=cv2.INTER_AREA)
        points = self.session.operator.marks().points
        marks = [self._mark(points[name]) for name in MARKS]
        pose = self.session.robot.get_observation()
        return {
            "image": image,
            "marks_px": np.array([m[0] * scale if m[1] else (0.0, 0.0) for m in marks], dtype=np.float64),
            "marks_seen": np.array([m[1] for m in marks], dtype=np.int8),
            "joints": np.array(pose.as_tuple(), dtype=np.float64),
        }

    @staticmethod
    def _mark(kp: Mark) -> tuple[np.ndarray, bool]:
        return np.asarray(kp.px, dtype=np.float64), bool(kp.visible and np.all(np.isfinite(kp.px)))

    def _distance_mm(self) -> float:
        st = self.session.state
        return float(np.linalg.norm(st.needle_tip_mm - st.target_mm))

    def _reward(self, before_mm: float) -> float:
        rc, s = self.reward_config, self.session
        now = self._distance_mm()
        reward = rc.progress_per_mm * (before_mm - now)
        if s.outcome == "landed":
            reward += rc.handoff_bonus * max(0.0, 1.0 - now / rc.handoff_tol_mm)
        if s.history and s.history[-1].contact:
            reward -= rc.contact_penalty
        return float(reward)

    def _info(self) -> dict:
        s = self.session
        st = s.state
        rec = s.history[-1] if s.history else None
        return {
            # Plain values (the objects: ``env.unwrapped.features`` and ``session.history``).
            "features": None if self.features is None else self.features.to_json(),
            "decision": None if rec is None else rec.decision.to_json(),
            "applied": None if rec is None else rec.to_json()["applied"],
            "outcome": s.outcome,
            "reason": s.reason,
            "seed": self.episode_seed,
            # The automatic light correction is moving the light: the action waits (auto_light only).
            "light_correcting": bool(s.light_corrector is not None and s.light_corrector.active),
            "truth": {
                "needle_tip_mm": st.needle_tip_mm.copy(),
                "target_mm": st.target_mm.copy(),
                "distance_mm": self._distance_mm(),
                "clearance_mm": s._clearance(),
                "contact": bool(st.contact),
                "target_type": st.target_type,
            },
        }


class _PolicySlot(ControllerHooks):
    """The session's controller in the environment: it decides what the policy's action says, and
    passes the shield's questions and notices on to the controller that explains the actions (if any)."""

    name = POLICY

    def __init__(self, advisor=None) -> None:
        self.pending: Decision | None = None
        self.advisor = advisor

    def reset(self) -> None:
        self.pending = None

    def decide(self, f: Features) -> Decision:
        d, self.pending = self.pending, None
        return d

    def safety_model(self, f: Features):
        return None if self.advisor is None else self.advisor.safety_model(f)

    def sent_instead(self, cmd: NeedleCommand) -> None:
        if self.advisor is not None:
            self.advisor.sent_instead(cmd)
