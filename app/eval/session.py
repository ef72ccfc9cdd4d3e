"""The one session loop that autorun, the benchmark, the dashboard and the tests share.

perceive → decide → robot, one step at a time, with the outcome decided here:
"landed" (handed off to iOCT), "failed" (with a reason), "stuck" (ran out of steps).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace

import numpy as np

from app.config import InstrumentPose, ScenarioConfig, ScenarioError, TargetConfig, parse_scenario
from app.control.base import LIGHT_NEEDED, STUCK, Controller, Decision
from app.control.config import ControllerConfig
from app.control.light_correction import LightCorrector
from app.control.parts import parse_parts, resolve_parts
from app.control.shield import RetinaShield, ShieldReader, shield_for
from app.control.stack import ControlStack
from app.control.watchdog import WatchdogConfig, make_supervised
from app.devices import Camera, Robot
from app.errors import UserError
from app.eval.faults import FaultConfig, FaultInjector
from app.eval.light_assist import auto_light_decision
from app.eval.perceive import ScenePerceiver, SimOperator
from app.perception.features import Features
from app.perception.marks import Operator
from app.perception.pipeline import MASKS_KIND, Perceiver
from app.sim.scene import scene_of
from app.sim.state import LightCommand, NeedleCommand, SimState, reset
from app.sim.step import StepResult, clearance_mm, move_light
from app.sim.world import SimCamera, SimWorld

OUTCOMES = ("landed", "failed", "stuck")
DEFAULT_MAX_STEPS = 3000


@dataclass(frozen=True)
class StepRecord:
    step_index: int
    state: SimState  # after the motion
    features: Features  # what the controller saw before the motion
    decision: Decision
    applied: NeedleCommand
    contact: bool
    clearance_mm: float  # needle surface to retina after the motion
    clipped: str | None = None

    def to_json(self) -> dict:
        s = self.state
        return {
            "step": self.step_index,
            "needle_pose": list(s.needle.as_tuple()),
            "needle_tip_mm": [round(float(v), 5) for v in s.needle_tip_mm],
            "light_pose": list(s.light.as_tuple()),
            "features": self.features.to_json(),
            "decision": self.decision.to_json(),
            "applied": {"dr_mm": self.applied.dr_mm, "dh_deg": self.applied.dh_deg, "dv_deg": self.applied.dv_deg},
            "contact": self.contact,
            "clearance_mm": round(self.clearance_mm, 5),
            "clipped": self.clipped,
        }


def _user_error(e: ValueError) -> UserError:
    return UserError(str(e))


class Session:
    def __init__(
        self,
        scenario: ScenarioConfig,
        controller: str | Controller = "paper",
        perception: str | Perceiver = "oracle",
        controller_config: ControllerConfig | None = None,
        max_steps: int = DEFAULT_MAX_STEPS,
        stop_on_light_correction: bool = True,
        faults: FaultConfig | None = None,
        fault_seed: int = 0,
        auto_light: bool = False,
        robot: Callable[[SimWorld], Robot] | None = None,
        camera: Callable[[SimWorld], Camera] | None = None,
        operator: Callable[[SimWorld], Operator] | None = None,
        parts=None,
    ) -> None:
        if max_steps <= 0:
            raise UserError(f"max_steps: {max_steps} must be positive")
        self.controller_config = controller_config or ControllerConfig()
        self.max_steps = max_steps
        # Headless runs have no operator to move the light; the dashboard waits for one instead.
        self.stop_on_light_correction = stop_on_light_correction
        # Issue 7: seeded faults, the automatic light correction, and the perception watchdog.
        self.faults = FaultInjector(faults, fault_seed)
        # The hardware boundary (app.devices): the robot driver and the camera, each made for the
        # episode's simulated world. By default the simulated ones (the robot with the faults' pivot).
        self._make_robot = robot or self.faults.robot
        self._make_camera = camera or SimCamera
        self._make_operator = operator or SimOperator  # the marks: target, its shadow, the light tip
        self.robot: Robot | None = None
        self._clean = self.faults.config.clean
        self.light_corrector = LightCorrector() if auto_light else None
        self.watchdog_config = WatchdogConfig(latency_frames=self.faults.config.latency_frames)  # known latency
        try:
            self.perceiver = (ScenePerceiver(perception) if isinstance(perception, str)
                              else ScenePerceiver(perceiver=perception))
            # The parts of "paper" that run (app.control.parts): ``parts`` None or "default" picks
            # the perception's default (app.control.parts.default_parts), again at each swap.
            self._parts_spec = parse_parts(parts)
            self.parts = resolve_parts(self._parts_spec, self.perceiver.kind)
            # A name is one of the project's control stacks, supervised; a controller object (your
            # own, see app.control.base.Controller) runs as it is. The retina shield holds for either.
            self._controller_name = controller if isinstance(controller, str) else None  # None: yours
            self.controller = (make_supervised(controller, self.controller_config, self.watchdog_config, self.parts)
                               if isinstance(controller, str) else controller)
        except ValueError as e:
            raise _user_error(e) from None
        self.reset(scenario)

    # -- lifecycle ----------------------------------------------------------------------------
    def reset(self, scenario: ScenarioConfig | None = None) -> None:
        if scenario is not None:
            self.scenario = scenario
        # The simulator's truth: read to score and record, never to move or to see.
        self.world = SimWorld(reset(self.scenario))
        self.faults.reset()
        if self.robot is not None:
            self.robot.disconnect()
        self.robot = self._make_robot(self.world)
        self.robot.connect()
        self.camera = self._make_camera(self.world)
        self.operator = self._make_operator(self.world)
        self._new_shield()
        if self.light_corrector is not None:
            self.light_corrector.reset()
        self.features: Features | None = None
        self.history: list[StepRecord] = []
        self.outcome: str | None = None
        self.reason: str | None = None
        self.min_clearance_mm = self._clearance()
        # Scoring only: the most the shield's clearance bound was above the true clearance (mm; a
        # positive value is a shield that was fooled), and on how many frames it was above.
        self.shield_over_truth_mm = -float("inf")
        self.shield_over_frames = 0
        self.controller.reset()
        self.perceiver.reset()

    def close(self) -> None:
        """Disconnect the robot driver."""
        if self.robot is not None:
            self.robot.disconnect()

    @property
    def controller(self) -> ControlStack:
        """The control stack (a controller object given is its one part, the policy)."""
        return self._controller

    @controller.setter
    def controller(self, value: Controller) -> None:
        self._controller = ControlStack.of(value)

    @property
    def state(self) -> SimState:
        """The simulated world's state now (the truth)."""
        return self.world.state

    @state.setter
    def state(self, value: SimState) -> None:
        self.world.state = value

    def _new_shield(self) -> None:
        """The retina shield of the current scene (the outermost part of the control stack)."""
        self.shield: RetinaShield = shield_for(self.state.scene)
        self.shield_reader = ShieldReader(self.controller_config.sigma_app_px)

    def show_shield(self, features: Features) -> None:
        """Give the retina shield this frame: the needle's pose and the frame's trusted reading."""
        self.shield.observe(self.robot.get_observation(), self.shield_reader.sample(features),
                            age_frames=self.faults.config.latency_frames)
        self._score_shield(self._clearance())

    def _score_shield(self, clearance_mm: float) -> None:
        over = self.shield.state().bound_mm - clearance_mm
        self.shield_over_truth_mm = max(self.shield_over_truth_mm, over)
        self.shield_over_frames += over > 0.0

    def shielded(self, decision: Decision) -> Decision:
        """``decision`` as the retina shield lets it be sent from the needle's pose now."""
        return self.shield.check(self.robot.get_observation(), decision)

    def perceive(self) -> Features:
        """The features of the frame now, without faults: an image perception reads the camera's
        image and the operator's marks; the oracle reads the simulator's truth."""
        p = self.perceiver
        if not getattr(p, "needs_image", False):
            return p.perceive(self.state)
        # The true masks reach the oracle-masks kind only (a simulation's ceiling for segmenters).
        masks = self.camera.frame().masks if p.kind == MASKS_KIND else None
        return p.perceive_image(self.camera.grab(), self.operator.marks(), masks)

    @property
    def done(self) -> bool:
        return self.outcome is not None

    def _clearance(self) -> float:
        sc = self.state.scene
        return clearance_mm(self.state.needle, sc.needle_rcm_xyz, sc.needle_radius_mm, sc.eye_radius_mm)

    def _finish(self, outcome: str, reason: str | None = None) -> None:
        self.outcome, self.reason = outcome, reason

    # -- one control step ---------------------------------------------------------------------
    def step(self) -> StepRecord | None:
        """perceive → decide → robot; once done it does nothing and returns the last record."""
        if self.done:
            return self.history[-1] if self.history else None
        features = self.observe()
        return self.send(features, self.decide(features))

    def observe(self) -> Features:
        """This frame's features (faults included), shown to the retina shield: the first third of
        :meth:`step`, which the Gymnasium environment makes once per observation."""
        features = self.perceive()
        if not self._clean:  # FaultConfig.clean builds a pydantic model: not worth it every step
            features = self.faults.features(features)
        self.show_shield(features)
        return features

    def decide(self, features: Features) -> Decision:
        """The decision for this frame: the light corrector's or the controller's, as the shield
        lets it be sent."""
        lc = self.light_corrector
        decision = auto_light_decision(self, lc, features, None) if lc is not None and lc.active else None
        if decision is None:
            # The shield sees the controller's command before the light corrector does: a stop for
            # the light that the shield asks for is answered like the controller's own.
            own = self.controller.decide(features)
            decision = self.shielded(own)
            if decision.command != own.command:
                self.controller.sent_instead(decision.command)
            if lc is not None:
                decision = auto_light_decision(self, lc, features, decision)
        return decision

    def send(self, features: Features, decision: Decision) -> StepRecord:
        """Send ``decision`` (the shield has the last word, whatever its source), record the step
        and decide the outcome."""
        decision = self.shielded(decision)
        rec = self.apply(features, decision)
        if rec.contact:
            self._finish("failed", "retina contact")
        elif decision.phase == "landed":
            self._finish("landed")
        elif decision.done:
            self._finish("stuck" if decision.phase == STUCK else "failed", decision.phase)
        elif decision.phase == LIGHT_NEEDED and self.stop_on_light_correction:
            self._finish("failed", LIGHT_NEEDED)
        elif len(self.history) >= self.max_steps:
            self._finish("stuck", f"no landing in {self.max_steps} steps")
        return rec

    def apply(self, features: Features, decision: Decision) -> StepRecord:
        """Send a decision the shield has checked to the robot (with its step error), carry the
        shield's bound through the motion made, and record the step."""
        before = self.robot.get_observation()
        self.world.last = None
        applied = self.robot.send_action(self.faults.command(decision.command))
        self.shield.moved(before, self.robot.get_observation())
        self.features = features
        result = self.world.last  # the simulator's account of the motion (None: nothing moved it)
        contact, clipped = (False, None) if result is None else (result.contact, result.clipped)
        clear = self._clearance()
        self._score_shield(clear)
        self.min_clearance_mm = min(self.min_clearance_mm, clear)
        rec = StepRecord(len(self.history), self.state, features, decision, applied, contact, clear, clipped)
        self.history.append(rec)
        return rec

    def run(self) -> str:
        """Step until done; returns the outcome."""
        while not self.done:
            self.step()
        return self.outcome  # type: ignore[return-value]

    # -- operator actions ---------------------------------------------------------------------
    def move_light(self, cmd: LightCommand) -> StepResult:
        """The operator moves the light probe; a motion that would take its tip to or below the
        target's depth is refused (the shadow principle needs the light above the target)."""
        result = move_light(self.state, cmd)
        if float(result.state.light_tip_mm[2]) <= float(self.state.target_mm[2]):
            return StepResult(self.state, NeedleCommand(), False, "light must stay above the target")
        self.state = result.state
        self.shield.light_moved()
        # The approach can resume after a stop for the light, or a controller's stop for the
        # surgeon (a cycle no tuning broke): a moved light casts other shadows.
        if self.reason in (LIGHT_NEEDED, STUCK):
            self.outcome = self.reason = None
        return result

    def set_target(self, target: TargetConfig) -> None:
        """Move the target (validated against the anatomy with the current poses; nothing changes
        on error, which raises :class:`ScenarioError`)."""
        s = self.state
        data = self.scenario.model_dump()
        data["target"] = target.model_dump()
        for name, pose in (("needle", s.needle), ("light", s.light)):
            data[name]["pose"] = InstrumentPose(
                r_mm=pose.r_mm, theta_h_deg=pose.theta_h_deg, theta_v_deg=pose.theta_v_deg).model_dump()
        checked = parse_scenario(data)
        new_cfg = self.scenario.model_copy(update={"target": checked.target})
        self.scenario = new_cfg
        self.state = replace(s, scene=scene_of(new_cfg), target_mm=np.asarray(target.position_mm, dtype=float),
                             target_type=target.type, contact=False)
        self.outcome = self.reason = None
        self.controller.reset()

    def set_controller(self, name: str) -> None:
        try:
            self.controller = make_supervised(name, self.controller_config, self.watchdog_config, self.parts)
        except ValueError as e:
            raise _user_error(e) from None
        self._controller_name = name
        if self.reason == LIGHT_NEEDED or self.outcome == "stuck":  # a STUCK reason is a "stuck" outcome
            self.outcome = self.reason = None

    def set_auto_light(self, on: bool) -> None:
        """Switch the automatic light correction (the dashboard's toggle); a stop for the light resumes."""
        self.light_corrector = LightCorrector() if on else None
        if on and self.reason == LIGHT_NEEDED:
            self.outcome = self.reason = None

    def set_perception(self, name: str) -> None:
        """Swap the perception; with ``parts`` "default" the parts follow it
        (app.control.parts.default_parts), so a named control stack is rebuilt when they change."""
        try:
            perceiver = ScenePerceiver(name)
        except ValueError as e:
            raise _user_error(e) from None
        self.perceiver = perceiver
        parts = resolve_parts(self._parts_spec, perceiver.kind)
        if parts != self.parts:
            self.parts = parts
            if self._controller_name is not None:
                self.set_controller(self._controller_name)


__all__ = ["OUTCOMES", "ScenarioError", "Session", "StepRecord"]
