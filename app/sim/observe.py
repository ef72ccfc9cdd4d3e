"""What the scene looks like from the microscope: key points in mm and px, lit and visible.

This is the ground truth that the renderer draws, that the oracle perception reports and that
``eyels scene`` prints.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from app.geometry.camera import visible_through_limbus
from app.geometry.shadow import cast_shadow, segment_segment_distance
from app.sim.state import SimState

KEYPOINT_NAMES = (
    "needle_tip",
    "needle_shadow_tip",
    "target",
    "target_shadow",
    "light_tip",
    "needle_trocar",
    "light_trocar",
)


@dataclass(frozen=True)
class KeyPoint:
    name: str
    position_mm: np.ndarray  # (3,)
    px: np.ndarray  # (2,) u right, v down
    visible: bool


def target_shadow_mm(state: SimState) -> np.ndarray:
    """A retinal target is its own shadow; a floating one casts it along the light ray."""
    if state.target_type == "retinal":
        return state.target_mm
    return cast_shadow(state.light_tip_mm, state.target_mm, state.scene.eye_radius_mm)


def needle_shadow_tip_mm(state: SimState) -> np.ndarray:
    return cast_shadow(state.light_tip_mm, state.needle_tip_mm, state.scene.eye_radius_mm)


def lit(state: SimState, points_mm: np.ndarray) -> np.ndarray:
    """Whether points lie inside the light probe's illumination cone."""
    d = np.asarray(points_mm, dtype=float) - state.light_tip_mm
    cos_angle = (d @ state.light.axis()) / np.maximum(np.linalg.norm(d, axis=-1), 1e-12)
    return cos_angle >= math.cos(state.scene.cone_half_angle_rad)


def hidden_by_needle(state: SimState, points_mm: np.ndarray) -> np.ndarray:
    """Whether the needle shaft blocks the camera's line of sight to points (the overlap case)."""
    sc = state.scene
    p = np.asarray(points_mm, dtype=float)
    if sc.camera.orthographic:
        eye_pt = p + np.array([0.0, 0.0, 2 * sc.config.camera.height_mm])
    else:
        eye_pt = np.broadcast_to(sc.camera.centre_world_mm, p.shape)
    dist = segment_segment_distance(eye_pt, p, sc.needle_rcm_mm, state.needle_tip_mm)
    return dist < sc.needle_radius_mm


def keypoints(state: SimState) -> dict[str, KeyPoint]:
    """All key points of the current state, in the order of :data:`KEYPOINT_NAMES`."""
    sc = state.scene
    ns = needle_shadow_tip_mm(state)
    ts = target_shadow_mm(state)
    pts = np.stack(
        [state.needle_tip_mm, ns, state.target_mm, ts, state.light_tip_mm, sc.needle_rcm_mm, sc.light_rcm_mm]
    )
    seen = visible_through_limbus(sc.camera, pts, sc.limbus_z_mm, sc.limbus_radius_mm)
    shadow_lit = lit(state, pts[[1, 3]])
    seen[1] &= bool(shadow_lit[0]) and not bool(hidden_by_needle(state, ns))
    seen[3] &= bool(shadow_lit[1])
    seen[5:] = False  # trocars sit on the sclera, outside the window
    uv, _ = sc.camera.project(pts)
    return {
        name: KeyPoint(name, pts[i], uv[i], bool(seen[i])) for i, name in enumerate(KEYPOINT_NAMES)
    }
