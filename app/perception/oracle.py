"""Oracle perception: features straight from ground truth, as in the paper's simulation study.

The paper's simulation gave the controller ground-truth positions, so the needle-shadow tip is
reported wherever it is lit and in view, even when the needle shaft covers it in the image
(image-based perception cannot see it there; :func:`app.sim.observe.keypoints` marks it hidden).
Everything is projected in one batch: this runs once per control step of every benchmark episode.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from app.geometry.camera import visible_through_limbus
from app.geometry.shadow import cast_shadow
from app.perception.features import Features, line_through
from app.sim.observe import lit
from app.sim.state import Pose, SimState

# Lines are taken over a short stretch behind the tip: the shadow of a straight shaft on a sphere
# is curved, and the part near the tip is what predicts where the shadow tip goes next.
LINE_BASE_MM = 1.5


@lru_cache(maxsize=64)
def _target_shadow(light_pose: tuple, target: tuple, light_rcm: bytes, radius_mm: float) -> np.ndarray:
    """A floating target's shadow: it only changes when the light moves, so it is cached."""
    rcm = np.frombuffer(light_rcm)
    light_tip = Pose(*light_pose).tip_mm(rcm)
    ts = cast_shadow(light_tip, np.array(target), radius_mm)
    ts.flags.writeable = False
    return ts


def oracle_features(state: SimState) -> Features:
    """Ground-truth features of one frame (no trocar estimate: see :class:`Perceiver`)."""
    sc = state.scene
    tip = state.needle_tip_mm
    light = state.light_tip_mm
    back = tip - LINE_BASE_MM * state.needle.axis()
    shadows = cast_shadow(light, np.stack([tip, back]), sc.eye_radius_mm)
    target = state.target_mm
    ts = target if state.target_type == "retinal" else _target_shadow(
        state.light.as_tuple(), tuple(target), sc.light_rcm_mm.tobytes(), sc.eye_radius_mm)
    # rows: tip, back, shadow tip, shadow back, target, target shadow, light tip
    pts = np.stack([tip, back, shadows[0], shadows[1], target, ts, light])
    uv, _ = sc.camera.project(pts)
    seen = visible_through_limbus(sc.camera, pts, sc.limbus_z_mm, sc.limbus_radius_mm, uv)
    shadow_lit = lit(state, pts[[2, 5]])
    tip_px = needle_line = shadow_tip_px = shadow_line = None
    if seen[0]:
        tip_px = uv[0]
        needle_line = line_through(uv[1], uv[0])
    if seen[2] and shadow_lit[0]:
        shadow_tip_px = uv[2]
        shadow_line = line_through(uv[3], uv[2])
    return Features(
        target_px=uv[4],
        light_tip_px=uv[6],
        target_shadow_px=uv[5] if seen[5] and shadow_lit[1] else None,
        needle_tip_px=tip_px,
        needle_line=needle_line,
        needle_shadow_tip_px=shadow_tip_px,
        needle_shadow_line=shadow_line,
        target_type=state.target_type,
        confidence={"needle": 1.0 if tip_px is not None else 0.0,
                    "needle_shadow": 1.0 if shadow_tip_px is not None else 0.0},
    )
