"""Oracle perception: features straight from ground truth, as in the paper's simulation study."""

from __future__ import annotations

from app.geometry.shadow import cast_shadow
from app.perception.features import Features, line_through
from app.sim.observe import keypoints
from app.sim.state import SimState

# Lines are taken over a short stretch behind the tip: the shadow of a straight shaft on a sphere
# is curved, and the part near the tip is what predicts where the shadow tip goes next.
LINE_BASE_MM = 1.5


def oracle_features(state: SimState) -> Features:
    """Ground-truth features of one frame (no trocar estimate: see :class:`Perceiver`)."""
    sc = state.scene
    kps = keypoints(state)
    project = sc.camera.project
    needle_tip = kps["needle_tip"]
    needle_line = shadow_tip_px = shadow_line = None
    tip_px = None
    if needle_tip.visible:
        tip_px = needle_tip.px
        back_mm = needle_tip.position_mm - LINE_BASE_MM * state.needle.axis()
        needle_line = line_through(project(back_mm)[0], tip_px)
    ns = kps["needle_shadow_tip"]
    if ns.visible:
        back_mm = needle_tip.position_mm - LINE_BASE_MM * state.needle.axis()
        back_shadow_px = project(cast_shadow(state.light_tip_mm, back_mm, sc.eye_radius_mm))[0]
        shadow_tip_px = ns.px
        shadow_line = line_through(back_shadow_px, ns.px)
    ts = kps["target_shadow"]
    return Features(
        target_px=kps["target"].px,
        light_tip_px=kps["light_tip"].px,
        target_shadow_px=ts.px if ts.visible else None,
        needle_tip_px=tip_px,
        needle_line=needle_line,
        needle_shadow_tip_px=shadow_tip_px,
        needle_shadow_line=shadow_line,
        target_type=state.target_type,
        confidence={"needle": 1.0 if tip_px is not None else 0.0,
                    "needle_shadow": 1.0 if shadow_tip_px is not None else 0.0},
    )
