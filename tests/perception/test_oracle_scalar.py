"""The float oracle gives the same features as the batched numpy formulas it replaced."""

import numpy as np

from app.eval.episode import scenario_for
from app.eval.oracle import LINE_BASE_MM, oracle_features
from app.eval.session import Session
from app.geometry.camera import visible_through_limbus
from app.geometry.shadow import cast_shadow
from app.perception import line_through
from app.sim.observe import lit


def batched_reference(state):
    """The oracle before the float fast path: every point shadowed and projected with numpy."""
    sc = state.scene
    tip, light = state.needle_tip_mm, state.light_tip_mm
    back = tip - LINE_BASE_MM * state.needle.axis()
    shadows = cast_shadow(light, np.stack([tip, back]), sc.eye_radius_mm)
    ts = state.target_mm if state.target_type == "retinal" else cast_shadow(light, state.target_mm, sc.eye_radius_mm)
    pts = np.stack([tip, back, shadows[0], shadows[1], state.target_mm, ts, light])
    uv, _ = sc.camera.project(pts)
    seen = visible_through_limbus(sc.camera, pts, sc.limbus_z_mm, sc.limbus_radius_mm, uv)
    shadow_lit = lit(state, pts[[2, 5]])
    return {
        "target_px": uv[4], "light_tip_px": uv[6],
        "target_shadow_px": uv[5] if seen[5] and shadow_lit[1] else None,
        "needle_tip_px": uv[0] if seen[0] else None,
        "needle_line": line_through(uv[1], uv[0]) if seen[0] else None,
        "needle_shadow_tip_px": uv[2] if seen[2] and shadow_lit[0] else None,
        "needle_shadow_line": line_through(uv[3], uv[2]) if seen[2] and shadow_lit[0] else None,
    }


def _same(a, b) -> bool:
    if a is None or b is None:
        return a is None and b is None
    if hasattr(a, "direction"):
        return np.array_equal(a.point_px, b.point_px) and np.array_equal(a.direction, b.direction)
    return np.array_equal(a, b)


def test_oracle_matches_the_batched_formulas_along_episodes():
    frames = shadows = 0
    for seed, controller in ((3, "paper"), (4, "paper"), (11, "eyels+")):  # floating and retinal targets
        s = Session(scenario_for(seed), controller, max_steps=400)
        while not s.done:
            f, ref = oracle_features(s.state), batched_reference(s.state)
            for name, value in ref.items():
                assert _same(getattr(f, name), value), (seed, s.state.step_index, name)
            frames += 1
            shadows += f.needle_shadow_tip_px is not None
            s.step()
    assert frames > 300 and shadows > 50  # both halves of the approach were compared


def test_with_trocar_is_dataclasses_replace():
    from dataclasses import fields, replace

    f = oracle_features(Session(scenario_for(3), "paper").state)
    trocar = np.array([1109.6, 167.0])
    a, b = f.with_trocar(trocar), replace(f, needle_trocar_px=trocar)
    assert type(a) is type(b) and a.needle_trocar_px is trocar and f.needle_trocar_px is None
    for field in fields(f):
        assert getattr(a, field.name) is getattr(b, field.name)
