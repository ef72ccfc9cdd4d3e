"""Seeded scenario sampling with the target distribution of the paper's simulation study.

The rng is made from the seed here and passed down; nothing global is touched, so the same seed
gives the same scenario, bit for bit.
"""

from __future__ import annotations

import math

import numpy as np

from app.config import InstrumentPose, ScenarioConfig, TargetConfig
from app.geometry.camera import visible_through_limbus
from app.geometry.eye import retina_point_below
from app.geometry.kinematics import pose_from_tip

# The paper's Table "Information of Target Types in Simulation": share, per-axis mean, variance (mm).
PAPER_TARGET_STATS: dict[str, dict[str, object]] = {
    "floating": {"fraction": 0.4678, "mean_mm": (0.60, -1.00, -9.02), "var_mm2": (3.00, 4.71, 1.98)},
    "retinal": {"fraction": 0.5322, "mean_mm": (-0.02, 0.06, -11.48), "var_mm2": (5.03, 7.08, 0.08)},
}
FLOATING_MIN_CLEARANCE_MM = 0.5
NEEDLE_START_MIN_CLEARANCE_MM = 2.0
MAX_TRIES = 10_000


def _draw_until(rng: np.random.Generator, draw, accept, what: str):
    for _ in range(MAX_TRIES):
        value = draw(rng)
        if accept(value):
            return value
    raise RuntimeError(f"could not sample a valid {what} in {MAX_TRIES} tries")


def sample_target(rng: np.random.Generator, base: ScenarioConfig) -> TargetConfig:
    """A floating or retinal target inside the limbus-visible area (floating: clear of the retina)."""
    R, eye = base.eye.radius_mm, base.eye
    camera = base.camera.build()
    kind = "floating" if rng.random() < PAPER_TARGET_STATS["floating"]["fraction"] else "retinal"
    stats = PAPER_TARGET_STATS[kind]
    mean, std = np.asarray(stats["mean_mm"]), np.sqrt(np.asarray(stats["var_mm2"]))

    def draw(g: np.random.Generator) -> np.ndarray:
        p = g.normal(mean, std)
        return retina_point_below(p[:2], R) if kind == "retinal" else p

    def accept(p: np.ndarray) -> bool:
        if not np.all(np.isfinite(p)) or p[0] ** 2 + p[1] ** 2 > eye.limbus_radius_mm**2:
            return False
        if kind == "floating" and R - np.linalg.norm(p) < FLOATING_MIN_CLEARANCE_MM:
            return False
        return bool(visible_through_limbus(camera, p, eye.limbus_z_mm, eye.limbus_radius_mm))

    p = _draw_until(rng, draw, accept, f"{kind} target")
    return TargetConfig(type=kind, position_mm=tuple(float(v) for v in p))


def _pose_towards(rcm_mm: np.ndarray, aim_mm: np.ndarray, r_mm: float) -> InstrumentPose:
    _, th, tv = pose_from_tip(rcm_mm, aim_mm)
    return InstrumentPose(r_mm=r_mm, theta_h_deg=math.degrees(float(th)), theta_v_deg=math.degrees(float(tv)))


def sample_light_pose(rng: np.random.Generator, base: ScenarioConfig) -> InstrumentPose:
    """The light aimed near the posterior pole from its trocar, its tip well above the targets."""
    rcm = base.light.trocar.position_mm(base.eye)
    aim = np.array([*rng.uniform(-1.5, 1.5, 2), -base.eye.radius_mm])
    return _pose_towards(rcm, aim, float(rng.uniform(7.0, 9.0)))


def sample_needle_pose(rng: np.random.Generator, base: ScenarioConfig) -> InstrumentPose:
    """An initial needle pose inside the eye, its tip in view and far from the retina."""
    eye, cam = base.eye, base.camera.build()
    rcm = base.needle.trocar.position_mm(eye)

    def draw(g: np.random.Generator) -> InstrumentPose:
        aim = np.array([*g.uniform(-4.0, 4.0, 2), g.uniform(-4.0, 1.0)])
        return _pose_towards(rcm, aim, float(g.uniform(5.0, 9.0)))

    def accept(pose: InstrumentPose) -> bool:
        tip = pose.tip_mm(rcm)
        if eye.radius_mm - np.linalg.norm(tip) < NEEDLE_START_MIN_CLEARANCE_MM:
            return False
        if base.needle.limits.violation(pose):
            return False
        return bool(visible_through_limbus(cam, tip, eye.limbus_z_mm, eye.limbus_radius_mm))

    return _draw_until(rng, draw, accept, "needle pose")


def sample_scenario(seed: int, base: ScenarioConfig | None = None) -> ScenarioConfig:
    """A random scenario: target (paper's distribution), light pose, initial needle pose."""
    base = base or ScenarioConfig()
    rng = np.random.default_rng(seed)
    target = sample_target(rng, base)
    light = base.light.model_copy(update={"pose": sample_light_pose(rng, base)})
    needle = base.needle.model_copy(update={"pose": sample_needle_pose(rng, base)})
    return ScenarioConfig.model_validate(
        {**base.model_dump(), "name": f"seed-{seed}", "target": target.model_dump(),
         "light": light.model_dump(), "needle": needle.model_dump()}
    )
