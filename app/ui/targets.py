"""Turning operator gestures into targets: a click ray onto the retina, a height, typed numbers.

Nothing here changes a session: these functions build a :class:`TargetConfig` (or refuse with a
:class:`UserError` naming what is wrong); the session then validates it against the whole scenario.
"""

from __future__ import annotations

import math

import numpy as np

from app.config import TargetConfig
from app.errors import UserError
from app.geometry.shadow import ray_sphere_far
from app.sim.state import SimState


def retina_hit_mm(ray_origin: np.ndarray, ray_direction: np.ndarray, eye_radius_mm: float) -> np.ndarray | None:
    """The retina point a click ray lands on, or None when the ray misses the eye.

    The globe is drawn translucent, so what the operator points at is the far wall (the fundus
    seen through the pupil), i.e. the far ray–sphere intersection.
    """
    o = np.asarray(ray_origin, dtype=float)
    d = np.asarray(ray_direction, dtype=float)
    n = float(np.linalg.norm(d))
    if not math.isfinite(n) or n < 1e-12:
        return None
    d = d / n
    t = float(ray_sphere_far(o, d, eye_radius_mm))
    if not math.isfinite(t) or t <= 0:
        return None
    p = o + t * d
    return p * (eye_radius_mm / float(np.linalg.norm(p)))  # exactly on the sphere


def lifted_target(retina_point_mm: np.ndarray, height_mm: float, eye_radius_mm: float,
                  radius_mm: float) -> TargetConfig:
    """A target ``height_mm`` straight above a retina point (0 = retinal, > 0 = floating).

    Vertical, because that keeps the target where the surgeon clicked in the microscope view.
    """
    if not math.isfinite(height_mm) or height_mm < 0:
        raise UserError(f"target height_mm: {height_mm:g} must be ≥ 0 (0 = on the retina)")
    p = np.asarray(retina_point_mm, dtype=float)
    if height_mm == 0:
        return TargetConfig(type="retinal", position_mm=_tuple(p), radius_mm=radius_mm)
    q = p + np.array([0.0, 0.0, height_mm])
    if float(np.linalg.norm(q)) >= eye_radius_mm:
        raise UserError(f"target height_mm: {height_mm:g} mm above this point leaves the vitreous")
    return TargetConfig(type="floating", position_mm=_tuple(q), radius_mm=radius_mm)


def typed_target(kind: str, position_mm: tuple[float, float, float], radius_mm: float,
                 eye_radius_mm: float) -> TargetConfig:
    """A target from typed coordinates; a retinal one keeps x, y and gets the retina's z below."""
    if kind not in ("retinal", "floating"):
        raise UserError(f"target type: {kind!r} (allowed: retinal, floating)")
    p = np.asarray(position_mm, dtype=float)
    if p.shape != (3,) or not np.all(np.isfinite(p)):
        raise UserError("target position_mm: three finite numbers (x, y, z) in mm are needed")
    if kind == "retinal":
        rho2 = float(p[0] ** 2 + p[1] ** 2)
        if rho2 >= eye_radius_mm**2:
            raise UserError(f"target position_mm: x, y lie outside the eye (allowed x² + y² < {eye_radius_mm:g}²)")
        p = np.array([p[0], p[1], -math.sqrt(eye_radius_mm**2 - rho2)])
    return TargetConfig(type=kind, position_mm=_tuple(p), radius_mm=radius_mm)


def retina_point_of(state: SimState) -> np.ndarray:
    """The retina point under the current target (the one the height slider lifts)."""
    p = state.target_mm
    if state.target_type == "retinal":
        return p
    x, y = float(p[0]), float(p[1])
    R = state.scene.eye_radius_mm
    return np.array([x, y, -math.sqrt(max(R * R - x * x - y * y, 0.0))])


def _tuple(p: np.ndarray) -> tuple[float, float, float]:
    return (float(p[0]), float(p[1]), float(p[2]))
