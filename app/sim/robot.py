"""The simulated needle robot, a driver of the :class:`app.devices.Robot` kind over a :class:`SimWorld`.

A command goes through :meth:`SimRobot.send_action`, which returns what was actually applied after
the simulator's clipping (joint limits, the retina stop).
"""

from __future__ import annotations

import math

import numpy as np

from app.geometry.kinematics import pose_from_tip, wrap_angle_rad
from app.sim.state import NeedleCommand, Pose, SimState
from app.sim.step import StepResult, step
from app.sim.world import SimWorld


class SimRobot:
    """The simulated needle robot: :func:`app.sim.step.step` on its world's state (a world of its
    own when given a bare state)."""

    def __init__(self, world: SimWorld | SimState) -> None:
        self.world = world if isinstance(world, SimWorld) else SimWorld(world)

    @property
    def last(self) -> StepResult | None:
        return self.world.last

    def send_command(self, cmd: NeedleCommand) -> NeedleCommand:
        w = self.world
        result = w.last = step(w.state, cmd)
        w.state = result.state
        return result.applied

    # -- the robot driver protocol (app.devices.Robot) ----------------------------------------
    def connect(self) -> None:
        """Nothing to connect to in simulation."""

    def disconnect(self) -> None:
        """Nothing to release in simulation."""

    def get_observation(self) -> Pose:
        """The needle's joint readings (r mm, θh °, θv °)."""
        return self.world.state.needle

    def send_action(self, cmd: NeedleCommand) -> NeedleCommand:
        return self.send_command(cmd)


def _frame(pose_h_deg: float, pose_v_deg: float) -> np.ndarray:
    """Columns: the insertion axis and the two directions a ΔH and a ΔV rotation move it along."""
    th, tv = math.radians(pose_h_deg), math.radians(pose_v_deg)
    ch, sh, cv, sv = math.cos(th), math.sin(th), math.cos(tv), math.sin(tv)
    return np.array([[cv * ch, -sh, -sv * ch], [cv * sh, ch, -sv * sh], [sv, 0.0, cv]])


class OffsetPivotRobot(SimRobot):
    """A loosely initialised robot: it rotates the needle about a pivot ``pivot_offset_mm`` away from
    the trocar. The trocar still holds the shaft, so the needle ends up re-pivoted through it with
    its tip where the robot's rigid motion put it; the controller's motions are distorted by that.
    """

    def __init__(self, world: SimWorld | SimState, pivot_offset_mm: np.ndarray) -> None:
        super().__init__(world)
        self.pivot_offset_mm = np.asarray(pivot_offset_mm, dtype=float)

    def effective_command(self, cmd: NeedleCommand) -> NeedleCommand:
        """The motion about the trocar that the robot's motion about its own pivot amounts to."""
        s = self.world.state
        rcm, pose = s.scene.needle_rcm_mm, s.needle
        pivot = rcm + self.pivot_offset_mm
        new = pose.moved(cmd)
        rot = _frame(new.theta_h_deg, new.theta_v_deg) @ _frame(pose.theta_h_deg, pose.theta_v_deg).T
        tip = pivot + rot @ (s.needle_tip_mm - pivot) + cmd.dr_mm * new.axis()
        r, th, tv = pose_from_tip(rcm, tip)
        dh = math.degrees(float(wrap_angle_rad(th - math.radians(pose.theta_h_deg))))
        return NeedleCommand(float(r) - pose.r_mm, dh, math.degrees(float(tv)) - pose.theta_v_deg)

    def send_command(self, cmd: NeedleCommand) -> NeedleCommand:
        if cmd.is_zero() or not self.pivot_offset_mm.any():
            return super().send_command(cmd)
        return super().send_command(self.effective_command(cmd))
