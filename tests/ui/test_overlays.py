import numpy as np

from app.config import ScenarioConfig
from app.eval.oracle import oracle_features
from app.perception.features import Features, line_through
from app.sim import reset
from app.ui.overlays import OverlayToggles, draw_overlays, expected_shadow_point_px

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
