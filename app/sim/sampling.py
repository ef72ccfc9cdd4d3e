"""Seeded scenario sampling with the target distribution of the paper's simulation study.

The rng is made from the seed here and passed down; nothing global is touched, so the same seed
gives the same scenario, bit for bit.
"""

from __future__ import annotations

import math

import numpy as np

from app.config import InstrumentPose, LightConfig, ScenarioConfig, ScenarioError, TargetConfig
from app.geometry.camera import visible_through_limbus
from app.geometry.eye import retina_point_below
from app.geometry.kinematics import pose_from_tip
from app.geometry.shadow import cast_shadow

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


LIGHT_CANDIDATES = 512
LIGHT_CLOCK_HOURS = (9.0, 11.99)  # the light trocar's placement range, "about 10 o'clock"
LIGHT_ABOVE_TARGET_MM = 3.0
LIGHT_CONE_MARGIN_DEG = 7.0
# The surgeon places the light so that the shadow forms beside the needle: the shadow of the tip is
# cast away from the light, and it slides under the needle shaft (or along the needle line, where
# p_esp is ill-conditioned) when that direction is near the needle's own. Across the needle is best.
BEST_SHADOW_ANGLE_DEG = 130.0
LIGHT_TAN_INCIDENCE = (0.15, 0.45)


def sample_light_pose(rng: np.random.Generator, base: ScenarioConfig) -> InstrumentPose:
    """The light aimed near the posterior pole from its trocar, its tip well above the targets."""
    rcm = base.light.trocar.position_mm(base.eye)
    aim = np.array([*rng.uniform(-1.5, 1.5, 2), -base.eye.radius_mm])
    return _pose_towards(rcm, aim, float(rng.uniform(7.0, 9.0)))


def sample_light(rng: np.random.Generator, base: ScenarioConfig, target_mm: np.ndarray) -> LightConfig:
    """A light trocar and pose that light the target and its shadow and shape the needle's shadow.

    Candidates (trocar clock hour, aim point on the fundus, insertion) are drawn together; among
    those with the tip above the target and target and shadow well inside the cone, the one whose
    shadow direction crosses the needle's approach closest to :data:`BEST_SHADOW_ANGLE_DEG` wins.
    """
    eye, n = base.eye, LIGHT_CANDIDATES
    R = eye.radius_mm
    hours = rng.uniform(*LIGHT_CLOCK_HOURS, n)
    aims = np.column_stack([rng.uniform(-5.0, 5.0, (n, 2)), np.full(n, -R)])
    r_mm = rng.uniform(5.0, 13.0, n)
    polar = np.arcsin(eye.limbus_radius_mm / R) + base.light.trocar.behind_limbus_mm / R
    az = np.deg2rad(90.0 - 30.0 * hours)
    rcm = R * np.column_stack([np.sin(polar) * np.cos(az), np.sin(polar) * np.sin(az), np.full(n, np.cos(polar))])
    axis = (aims - rcm) / np.linalg.norm(aims - rcm, axis=1, keepdims=True)
    tip = rcm + r_mm[:, None] * axis
    t = np.asarray(target_mm, dtype=float)
    shadow = cast_shadow(tip, np.broadcast_to(t, tip.shape), R)
    cos_min = math.cos(math.radians(base.light.cone_half_angle_deg - LIGHT_CONE_MARGIN_DEG))

    def cos_to(p: np.ndarray) -> np.ndarray:
        d = p - tip
        return np.sum(d * axis, axis=1) / np.linalg.norm(d, axis=1)

    ok = (tip[:, 2] > t[2] + LIGHT_ABOVE_TARGET_MM) & (cos_to(t) >= cos_min) & (cos_to(shadow) >= cos_min)
    ok &= np.linalg.norm(tip, axis=1) < R - 1.0
    ok &= visible_through_limbus(base.camera.build(), tip, eye.limbus_z_mm, eye.limbus_radius_mm)
    if not ok.any():
        raise RuntimeError("could not place the light for this target")
    # A steep light keeps the tip–shadow gap (px per mm of height) small enough that the tip's
    # shadow still shows it clear of the retina, and large enough to see the height at all.
    d = t - tip
    tan_incidence = np.hypot(d[:, 0], d[:, 1]) / (tip[:, 2] - t[2])
    lo, hi = LIGHT_TAN_INCIDENCE
    outside = np.maximum(tan_incidence - hi, 0.0) + np.maximum(lo - tan_incidence, 0.0)
    off = (t - tip)[:, :2]
    back = (base.needle.trocar.position_mm(eye) - t)[:2]
    cos_a = off @ back / (np.linalg.norm(off, axis=1) * np.linalg.norm(back) + 1e-12)
    # the incidence range first (the nearest to it when none is inside), then the shadow direction
    score = np.abs(np.degrees(np.arccos(np.clip(cos_a, -1, 1))) - BEST_SHADOW_ANGLE_DEG) + 1e4 * outside
    i = int(np.argmin(np.where(ok, score, np.inf)))
    _, th, tv = pose_from_tip(rcm[i], tip[i])
    pose = InstrumentPose(r_mm=float(r_mm[i]), theta_h_deg=math.degrees(float(th)), theta_v_deg=math.degrees(float(tv)))
    trocar = base.light.trocar.model_copy(update={"clock_hour": float(hours[i])})
    return base.light.model_copy(update={"trocar": trocar, "pose": pose})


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


def sample_scenario(seed: int, base: ScenarioConfig | None = None, target: TargetConfig | None = None) -> ScenarioConfig:
    """A random scenario: target (paper's distribution, unless given), light pose, initial needle pose."""
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ScenarioError(f"seed: {seed!r} (allowed: a whole number >= 0)")
    base = base or ScenarioConfig()
    rng = np.random.default_rng(seed)
    sampled = sample_target(rng, base)
    target = target or sampled
    light = sample_light(rng, base, np.asarray(target.position_mm))
    needle = base.needle.model_copy(update={"pose": sample_needle_pose(rng, base)})
    return ScenarioConfig.model_validate(
        {**base.model_dump(), "name": f"seed-{seed}", "target": target.model_dump(),
         "light": light.model_dump(), "needle": needle.model_dump()}
    )
