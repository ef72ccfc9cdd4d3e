"""Simulator state and commands: plain frozen values, cheap to copy every step."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from app.config import InstrumentPose, ScenarioConfig
from app.sim.scene import Scene, scene_of


@dataclass(frozen=True)
class NeedleCommand:
    """One motion of the needle about its trocar: ΔR (mm, + = insert), ΔH and ΔV (degrees)."""

    dr_mm: float = 0.0
    dh_deg: float = 0.0
    dv_deg: float = 0.0

    def is_zero(self) -> bool:
        return self.dr_mm == 0.0 and self.dh_deg == 0.0 and self.dv_deg == 0.0

    def scaled(self, fraction: float) -> NeedleCommand:
        return NeedleCommand(self.dr_mm * fraction, self.dh_deg * fraction, self.dv_deg * fraction)


# The light probe moves about its own trocar with the same kind of command.
LightCommand = NeedleCommand


@dataclass(frozen=True)
class Pose:
    """``<r, θh, θv>`` in mm and degrees (the fast twin of :class:`InstrumentPose`)."""

    r_mm: float
    theta_h_deg: float
    theta_v_deg: float

    @staticmethod
    def of(p: InstrumentPose) -> Pose:
        return Pose(p.r_mm, p.theta_h_deg, p.theta_v_deg)

    def moved(self, cmd: NeedleCommand) -> Pose:
        return Pose(self.r_mm + cmd.dr_mm, self.theta_h_deg + cmd.dh_deg, self.theta_v_deg + cmd.dv_deg)

    def axis_xyz(self) -> tuple[float, float, float]:
        """Unit insertion axis as floats; cached, as every step asks for it often."""
        cached = self.__dict__.get("_axis_xyz")
        if cached is None:
            th, tv = math.radians(self.theta_h_deg), math.radians(self.theta_v_deg)
            cv = math.cos(tv)
            cached = (cv * math.cos(th), cv * math.sin(th), math.sin(tv))
            object.__setattr__(self, "_axis_xyz", cached)
        return cached

    def axis(self) -> np.ndarray:
        """Unit insertion axis ``(3,)`` (read-only, cached)."""
        cached = self.__dict__.get("_axis")
        if cached is None:
            cached = np.array(self.axis_xyz())
            cached.flags.writeable = False
            object.__setattr__(self, "_axis", cached)
        return cached

    def tip_xyz(self, rcm_mm: tuple[float, float, float]) -> tuple[float, float, float]:
        """:meth:`tip_mm` in floats (the same operations, so the same values)."""
        ax, ay, az = self.axis_xyz()
        r = self.r_mm
        return (rcm_mm[0] + r * ax, rcm_mm[1] + r * ay, rcm_mm[2] + r * az)

    def tip_mm(self, rcm_mm: np.ndarray) -> np.ndarray:
        return rcm_mm + self.r_mm * self.axis()

    def as_tuple(self) -> tuple[float, float, float]:
        return (self.r_mm, self.theta_h_deg, self.theta_v_deg)


@dataclass(frozen=True)
class SimState:
    """Everything that changes during an episode, plus the scene it happens in."""

    scene: Scene = field(repr=False)
    needle: Pose
    light: Pose
    target_mm: np.ndarray = field(repr=False)
    target_type: str
    step_index: int = 0
    contact: bool = False

    @property
    def config(self) -> ScenarioConfig:
        return self.scene.config

    @property
    def needle_tip_mm(self) -> np.ndarray:
        return self.needle.tip_mm(self.scene.needle_rcm_mm)

    @property
    def light_tip_mm(self) -> np.ndarray:
        return self.light.tip_mm(self.scene.light_rcm_mm)


def reset(config: ScenarioConfig) -> SimState:
    """The initial state of a scenario."""
    return SimState(
        scene=scene_of(config),
        needle=Pose.of(config.needle.pose),
        light=Pose.of(config.light.pose),
        target_mm=np.asarray(config.target.position_mm, dtype=float),
        target_type=config.target.type,
    )
