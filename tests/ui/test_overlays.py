import numpy as np

from app.config import ScenarioConfig
from app.eval.manual import MAX_JOG_DEG, MAX_JOG_R_MM
from app.eval.oracle import oracle_features
from app.perception.features import Features, line_through
from app.sim import reset
from app.sim.state import NeedleCommand
from app.ui.microscope import fit_aspect, hud_lines
from app.ui.overlays import (
    OverlayToggles,
    draw_hud,
    draw_overlays,
    expected_shadow_point_px,
    gap_px,
)
from app.ui.teleop_panel import within_one_jog

OFF = OverlayToggles(**{n: False for n in OverlayToggles.names()})


def _features() -> Features:
    return Features(
        target_px=np.array([300.0, 300.0]), light_tip_px=np.array([100.0, 300.0]),
        target_shadow_px=np.array([340.0, 300.0]), needle_tip_px=np.array([200.0, 100.0]),
        needle_line=line_through(np.array([100.0, 0.0]), np.array([200.0, 100.0])),
        needle_shadow_tip_px=np.array([400.0, 200.0]),
        needle_shadow_line=line_through(np.array([400.0, 0.0]), np.array([400.0, 200.0])))


def test_p_esp_is_where_light_target_meets_the_shadow_line():
    np.testing.assert_allclose(expected_shadow_point_px(_features()), [400.0, 300.0], atol=1e-9)


def test_each_layer_draws_only_when_toggled():
    img = np.full((512, 512, 3), 50, np.uint8)
    f = _features()
    assert np.array_equal(draw_overlays(img, f, OFF), img)
    for name in OverlayToggles.names():
        if name == "masks":
            continue
        on = OverlayToggles(**{n: n == name for n in OverlayToggles.names()})
        if name == "trocar":
            f2 = Features(**{**f.__dict__, "needle_trocar_px": np.array([50.0, 60.0])})
            out = draw_overlays(img, f2, on)
        else:
            out = draw_overlays(img, f, on)
        assert not np.array_equal(out, img), name
    assert np.array_equal(img, np.full((512, 512, 3), 50, np.uint8))  # the input is untouched


def test_masks_tint_exactly_the_masked_pixels():
    img = np.full((64, 64, 3), 100, np.uint8)
    mask = np.zeros((64, 64), bool)
    mask[10:20, 10:20] = True
    out = draw_overlays(img, None, OverlayToggles(masks=True), {"needle": mask})
    assert not np.array_equal(out[mask], img[mask]) and np.array_equal(out[~mask], img[~mask])


def test_overlays_of_a_real_state_stay_in_bounds():
    s = reset(ScenarioConfig())
    out = draw_overlays(np.zeros((1024, 1024, 3), np.uint8), oracle_features(s), OverlayToggles())
    assert out.shape == (1024, 1024, 3) and out.any()


def test_the_hud_is_drawn_at_the_bottom_and_reads_the_gap():
    f = _features()
    assert gap_px(f) == np.hypot(200.0, 100.0) and gap_px(None) is None
    lines = hud_lines("manual", f, 0.412)
    assert lines[0].startswith("MANUAL") and "224 px" in lines[1] and "0.412 mm" in lines[1]
    img = np.zeros((1024, 1024, 3), np.uint8)
    out = draw_hud(img, lines)
    rows = np.flatnonzero(out.any(axis=(1, 2)))
    assert rows.min() > 900 and not img.any()  # the bottom strip only; the input untouched


def test_fit_aspect_pads_to_the_viewports_shape():
    img = np.full((100, 100, 3), 200, np.uint8)
    wide, tall = fit_aspect(img, 1.5), fit_aspect(img, 0.5)
    assert wide.shape == (100, 150, 3) and tall.shape == (200, 100, 3)
    assert wide[:, :25].max() == 0 and (wide[:, 25:125] == 200).all()


def test_a_gizmo_drag_becomes_at_most_one_jog():
    assert within_one_jog(NeedleCommand(0.5, 1.0, 0.0)) == NeedleCommand(0.5, 1.0, 0.0)
    big = within_one_jog(NeedleCommand(1.0, 40.0, -20.0))
    assert big.dh_deg == MAX_JOG_DEG and big.dv_deg == -MAX_JOG_DEG / 2 and abs(big.dr_mm) <= MAX_JOG_R_MM
