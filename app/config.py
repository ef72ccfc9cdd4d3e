"""Validated configuration of a scenario: the eye, its instruments, the camera and the target.

All models are frozen and refuse unknown fields. Defaults follow ``docs/design.md``. A scenario
round-trips through JSON/YAML (:func:`load_scenario`, :func:`dump_scenario`); every refusal names
the field and the allowed range.
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Literal

import numpy as np
import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator

from app.geometry.camera import Camera, make_camera, visible_through_limbus
from app.geometry.eye import limbus_z_mm, trocar_position_mm
from app.geometry.kinematics import tip_from_pose

Vec3 = tuple[float, float, float]


class Frozen(BaseModel):
    model_config = ConfigDict(frozen=True, extra="forbid")


class EyeConfig(Frozen):
    radius_mm: float = Field(12.0, gt=0, description="Eye sphere radius; the retina is its inner surface.")
    limbus_radius_mm: float = Field(6.0, gt=0, description="Radius of the visible window on top.")

    @model_validator(mode="after")
    def _limbus_fits(self) -> EyeConfig:
        if self.limbus_radius_mm >= self.radius_mm:
            raise ValueError(
                f"eye.limbus_radius_mm: {self.limbus_radius_mm} must be smaller than "
                f"eye.radius_mm ({self.radius_mm})"
            )
        return self

    @property
    def limbus_z_mm(self) -> float:
        return limbus_z_mm(self.radius_mm, self.limbus_radius_mm)


class TrocarConfig(Frozen):
    clock_hour: float = Field(ge=0, lt=12, description="Position in the microscope view (12 = up).")
    behind_limbus_mm: float = Field(3.5, ge=0, le=10, description="Arc length behind the limbus.")

    def position_mm(self, eye: EyeConfig) -> np.ndarray:
        return trocar_position_mm(
            eye.radius_mm, eye.limbus_radius_mm, self.clock_hour, self.behind_limbus_mm
        )


class InstrumentPose(Frozen):
    """The paper's tuple ``<r, θh, θv>`` about a trocar, in mm and degrees."""

    r_mm: float = Field(ge=0, description="Axial insertion past the trocar.")
    theta_h_deg: float = Field(ge=-360, le=360, description="Azimuth about +z.")
    theta_v_deg: float = Field(ge=-90, le=90, description="Elevation; negative points down.")

    def tip_mm(self, rcm_mm: np.ndarray) -> np.ndarray:
        return tip_from_pose(
            rcm_mm, np.float64(self.r_mm), math.radians(self.theta_h_deg), math.radians(self.theta_v_deg)
        )


class JointLimits(Frozen):
    r_min_mm: float = Field(0.5, ge=0)
    r_max_mm: float = Field(24.0, gt=0)
    theta_v_min_deg: float = Field(-89.0, ge=-90, le=90)
    theta_v_max_deg: float = Field(20.0, ge=-90, le=90)

    @model_validator(mode="after")
    def _ordered(self) -> JointLimits:
        if self.r_min_mm >= self.r_max_mm or self.theta_v_min_deg >= self.theta_v_max_deg:
            raise ValueError("limits: each minimum must be below its maximum")
        return self

    def violation(self, pose: InstrumentPose) -> str | None:
        if not self.r_min_mm <= pose.r_mm <= self.r_max_mm:
            return f"r_mm {pose.r_mm:g} outside [{self.r_min_mm:g}, {self.r_max_mm:g}]"
        if not self.theta_v_min_deg <= pose.theta_v_deg <= self.theta_v_max_deg:
            return (
                f"theta_v_deg {pose.theta_v_deg:g} outside "
                f"[{self.theta_v_min_deg:g}, {self.theta_v_max_deg:g}]"
            )
        return None


class NeedleConfig(Frozen):
    trocar: TrocarConfig = TrocarConfig(clock_hour=2.0)
    outer_diameter_mm: float = Field(0.64, gt=0, le=2, description="23 G cannula.")
    pose: InstrumentPose = InstrumentPose(r_mm=7.0, theta_h_deg=-165.0, theta_v_deg=-50.0)
    limits: JointLimits = JointLimits()


class LightConfig(Frozen):
    trocar: TrocarConfig = TrocarConfig(clock_hour=10.0)
    pose: InstrumentPose = InstrumentPose(r_mm=8.0, theta_h_deg=-30.0, theta_v_deg=-66.0)
    cone_half_angle_deg: float = Field(40.0, gt=0, lt=90, description="Illumination cone.")
    intensity: float = Field(1.0, gt=0)
    shaft_diameter_mm: float = Field(0.64, gt=0, le=2)
    limits: JointLimits = JointLimits(r_max_mm=20.0)


class CameraConfig(Frozen):
    width_px: int = Field(1024, ge=64, le=4096)
    height_px: int = Field(1024, ge=64, le=4096)
    height_mm: float = Field(50.0, gt=0, description="Optical centre height above the eye centre.")
    focal_px: float = Field(3300.0, gt=0)
    projection: Literal["pinhole", "orthographic"] = "pinhole"
    ortho_px_per_mm: float = Field(83.0, gt=0)

    def build(self) -> Camera:
        return make_camera(
            self.height_mm,
            self.focal_px,
            self.width_px,
            self.height_px,
            self.projection == "orthographic",
            self.ortho_px_per_mm,
        )


class TargetConfig(Frozen):
    type: Literal["floating", "retinal"] = "retinal"
    position_mm: Vec3 = (0.8, -0.6, -11.958261)
    radius_mm: float = Field(0.25, gt=0, le=2, description="Size of a floating body / mark.")


RETINAL_TOLERANCE_MM = 0.05


class ScenarioConfig(Frozen):
    name: str = "default"
    eye: EyeConfig = EyeConfig()
    camera: CameraConfig = CameraConfig()
    needle: NeedleConfig = NeedleConfig()
    light: LightConfig = LightConfig()
    target: TargetConfig = TargetConfig()
    fundus_path: str | None = Field(None, description="Fundus photograph to map on the retina.")

    @model_validator(mode="after")
    def _physically_valid(self) -> ScenarioConfig:
        for problem in scenario_problems(self):
            raise ValueError(problem)
        return self


def scenario_problems(cfg: ScenarioConfig) -> list[str]:
    """Every rule the method and the anatomy impose, as ``field: reason (allowed …)`` lines."""
    eye, R = cfg.eye, cfg.eye.radius_mm
    problems: list[str] = []
    if cfg.camera.height_mm <= eye.limbus_z_mm:
        problems.append(f"camera.height_mm: {cfg.camera.height_mm:g} must be above the limbus (> {eye.limbus_z_mm:.2f})")
    for name, inst, radius in (
        ("needle", cfg.needle, cfg.needle.outer_diameter_mm / 2),
        ("light", cfg.light, cfg.light.shaft_diameter_mm / 2),
    ):
        why = inst.limits.violation(inst.pose)
        if why:
            problems.append(f"{name}.pose: {why}")
        tip = inst.pose.tip_mm(inst.trocar.position_mm(eye))
        gap = R - float(np.linalg.norm(tip)) - radius
        if gap <= 0:
            problems.append(
                f"{name}.pose: {name} tip is outside the eye or touches the retina "
                f"(clearance {gap:.3f} mm, allowed > 0)"
            )
    p = np.asarray(cfg.target.position_mm, dtype=float)
    dist = float(np.linalg.norm(p))
    if cfg.target.type == "retinal":
        if abs(dist - R) > RETINAL_TOLERANCE_MM:
            problems.append(
                f"target.position_mm: a retinal target must lie on the retina (|p| = {dist:.3f} mm, "
                f"allowed {R:g} ± {RETINAL_TOLERANCE_MM} mm)"
            )
    else:
        if dist >= R:
            problems.append(f"target.position_mm: target is outside the eye (|p| = {dist:.3f} mm, allowed < {R:g})")
        elif R - dist <= cfg.target.radius_mm:
            problems.append(
                f"target.position_mm: floating target touches the retina (clearance "
                f"{R - dist:.3f} mm, allowed > target.radius_mm = {cfg.target.radius_mm:g})"
            )
    seen = visible_through_limbus(cfg.camera.build(), p, eye.limbus_z_mm, eye.limbus_radius_mm)
    if not bool(seen):
        problems.append("target.position_mm: target is not visible through the limbus window")
    light_z = float(cfg.light.pose.tip_mm(cfg.light.trocar.position_mm(eye))[2])
    if light_z <= p[2]:
        problems.append(
            f"light.pose: light tip (z = {light_z:.2f} mm) must be above the target "
            f"(z = {p[2]:.2f} mm) for its shadow to fall on the retina"
        )
    return problems


class ScenarioError(ValueError):
    """A scenario file or value that cannot be used; the message is one line for the user."""


def describe_validation_error(err: ValidationError) -> str:
    """One line naming the first offending field and why."""
    first = err.errors()[0]
    loc = ".".join(str(p) for p in first["loc"])
    msg = first["msg"].removeprefix("Value error, ")
    return f"{loc}: {msg}" if loc else msg


def parse_scenario(data: object) -> ScenarioConfig:
    try:
        return ScenarioConfig.model_validate(data)
    except ValidationError as e:
        raise ScenarioError(describe_validation_error(e)) from None


def load_scenario(path: str | Path) -> ScenarioConfig:
    """Read a scenario from ``.json`` or ``.yaml``/``.yml``; raises :class:`ScenarioError`."""
    p = Path(path)
    try:
        text = p.read_text()
    except OSError as e:
        raise ScenarioError(f"{p}: cannot read scenario file ({e.strerror})") from None
    try:
        data = json.loads(text) if p.suffix.lower() == ".json" else yaml.safe_load(text)
    except (json.JSONDecodeError, yaml.YAMLError) as e:
        raise ScenarioError(f"{p}: not valid {p.suffix.lstrip('.') or 'YAML'}: {str(e).splitlines()[0]}") from None
    if not isinstance(data, dict):
        raise ScenarioError(f"{p}: a scenario file must hold a mapping of fields")
    return parse_scenario(data)


def dump_scenario(cfg: ScenarioConfig, path: str | Path) -> None:
    p = Path(path)
    data = cfg.model_dump(mode="json")
    if p.suffix.lower() == ".json":
        p.write_text(json.dumps(data, indent=2) + "\n")
    else:
        p.write_text(yaml.safe_dump(data, sort_keys=False))
