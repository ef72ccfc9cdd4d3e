"""Oracle perception: features straight from ground truth, as in the paper's simulation study.

The paper's simulation gave the controller ground-truth positions, so the needle-shadow tip is
reported wherever it is lit and in view, even when the needle shaft covers it in the image
(image-based perception cannot see it there; :func:`app.sim.observe.keypoints` marks it hidden).
This runs once per control step of every benchmark episode, so it works on single points in plain
floats (:mod:`app.geometry.scalar`), which give the same values as the batched numpy functions.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from app.geometry.scalar import Vec3, cast_shadow_xyz, project_xyz, visible_xyz
from app.perception.features import Features, line_through
from app.sim.state import SimState

# Lines are taken over a short stretch behind the tip: the shadow of a straight shaft on a sphere
# is curved, and the part near the tip is what predicts where the shadow tip goes next.
LINE_BASE_MM = 1.5


STATIC_CACHE_SIZE = 256  # (light pose, target) pairs kept per scene; a light correction makes many


@dataclass(frozen=True)
class _Static:
    """What only the light pose and the target decide: the same for every frame until one moves."""

    light_mm: Vec3
    light_axis: Vec3
    cos_half: float
    target_px: np.ndarray
    light_tip_px: np.ndarray
    target_shadow_px: np.ndarray | None  # None: not seen or not lit


def _readonly(uv: tuple[float, float]) -> np.ndarray:
    a = np.array(uv)
    a.flags.writeable = False  # shared by every frame that uses it
    return a


def _static(state: SimState) -> _Static:
    sc = state.scene
    cache = sc.__dict__.setdefault("_oracle_static", {})  # the scene is frozen and shared: cache beside it
    target = state.target_mm
    key = (state.light, state.target_type, float(target[0]), float(target[1]), float(target[2]))
    hit = cache.get(key)
    if hit is not None:
        return hit
    cam, lz, lr = sc.camera, sc.limbus_z_mm, sc.limbus_radius_mm
    light = state.light.tip_xyz(sc.light_rcm_xyz)
    axis = state.light.axis_xyz()
    cos_half = math.cos(sc.cone_half_angle_rad)
    t = key[2:]
    ts = t if state.target_type == "retinal" else cast_shadow_xyz(light, t, sc.eye_radius_mm)
    uv_ts = project_xyz(cam, ts)
    ts_seen = visible_xyz(cam, ts, uv_ts, lz, lr) and _lit(light, axis, ts, cos_half)
    hit = _Static(light, axis, cos_half, _readonly(project_xyz(cam, t)), _readonly(project_xyz(cam, light)),
                  _readonly(uv_ts) if ts_seen else None)
    if len(cache) >= STATIC_CACHE_SIZE:
        cache.clear()
    cache[key] = hit
    return hit


def _lit(light: Vec3, axis: Vec3, p: Vec3, cos_half: float) -> bool:
    """:func:`app.sim.observe.lit` for one point: inside the light's illumination cone."""
    dx, dy, dz = p[0] - light[0], p[1] - light[1], p[2] - light[2]
    n = math.sqrt(dx * dx + dy * dy + dz * dz)
    return (dx * axis[0] + dy * axis[1] + dz * axis[2]) / max(n, 1e-12) >= cos_half


def oracle_features(state: SimState) -> Features:
    """Ground-truth features of one frame (no trocar estimate: see :class:`Perceiver`)."""
    sc = state.scene
    cam, radius, lz, lr = sc.camera, sc.eye_radius_mm, sc.limbus_z_mm, sc.limbus_radius_mm
    st = _static(state)
    light = st.light_mm
    ax = state.needle.axis_xyz()
    tip = state.needle.tip_xyz(sc.needle_rcm_xyz)
    back = (tip[0] - LINE_BASE_MM * ax[0], tip[1] - LINE_BASE_MM * ax[1], tip[2] - LINE_BASE_MM * ax[2])
    tip_px = needle_line = shadow_tip_px = shadow_line = None
    uv_tip = project_xyz(cam, tip)
    if visible_xyz(cam, tip, uv_tip, lz, lr):
        tip_px = np.array(uv_tip)
        needle_line = line_through(project_xyz(cam, back), tip_px)
    s_tip = cast_shadow_xyz(light, tip, radius)
    uv_s_tip = project_xyz(cam, s_tip)
    if visible_xyz(cam, s_tip, uv_s_tip, lz, lr) and _lit(light, st.light_axis, s_tip, st.cos_half):
        shadow_tip_px = np.array(uv_s_tip)
        shadow_line = line_through(project_xyz(cam, cast_shadow_xyz(light, back, radius)), shadow_tip_px)
    return Features(
        target_px=st.target_px,
        light_tip_px=st.light_tip_px,
        target_shadow_px=st.target_shadow_px,
        needle_tip_px=tip_px,
        needle_line=needle_line,
        needle_shadow_tip_px=shadow_tip_px,
        needle_shadow_line=shadow_line,
        target_type=state.target_type,
        confidence={"needle": 1.0 if tip_px is not None else 0.0,
                    "needle_shadow": 1.0 if shadow_tip_px is not None else 0.0},
    )
