from dataclasses import replace

import cv2
import numpy as np
import pytest

from app.config import InstrumentPose, ScenarioConfig
from app.errors import UserError
from app.geometry.camera import visible_through_limbus
from app.geometry.kinematics import pose_from_tip
from app.sim import reset, sample_scenario
from app.sim.approach import PHASES, sample_approach_state
from app.sim.observe import lit, needle_shadow_tip_mm
from app.sim.render import MASK_CLASSES, Randomization, Renderer, render
from app.sim.state import Pose


def near(mask: np.ndarray, px: np.ndarray, tol_px: int = 1) -> bool:
    """The mask holds a pixel within ``tol_px`` of ``px`` (pixel quantisation of the rasteriser)."""
    u, v = (int(round(c)) for c in px)
    h, w = mask.shape
    win = mask[max(v - tol_px, 0): min(v + tol_px + 1, h), max(u - tol_px, 0): min(u + tol_px + 1, w)]
    return bool(win.any())


def near_or_behind(f, name: str, px: np.ndarray) -> bool:
    """In the mask, or hidden behind the light probe or a floating target in front of it (the key
    points do not model those occlusions; the masks do)."""
    return near(f.masks[name], px) or near(f.masks["light_probe"], px) or near(f.masks["target"], px)


def approach_states(n: int):
    for seed in range(n):
        state, _ = sample_approach_state(reset(sample_scenario(seed)), np.random.default_rng(seed),
                                         PHASES[seed % len(PHASES)])
        yield state


@pytest.fixture(scope="module")
def frames():
    return [render(s) for s in approach_states(15)]


def test_frame_has_every_mask_and_the_keypoints(frames):
    f = frames[0]
    assert f.image.shape == (1024, 1024, 3) and f.image.dtype == np.uint8
    assert set(f.masks) == set(MASK_CLASSES)
    assert all(m.shape == (1024, 1024) and m.dtype == bool for m in f.masks.values())
    assert f.image[0, 0].sum() == 0 and f.image[1023, 1023].sum() == 0  # black outside the limbus


def test_tips_lie_in_their_masks(frames):
    shadows_seen = 0
    for f in frames:
        tip, shadow_tip = f.keypoints["needle_tip"], f.keypoints["needle_shadow_tip"]
        if tip.visible:
            assert near_or_behind(f, "needle", tip.px)
        if shadow_tip.visible:
            shadows_seen += 1
            assert near_or_behind(f, "needle_shadow", shadow_tip.px)
            assert not f.masks["needle"][int(shadow_tip.px[1]), int(shadow_tip.px[0])]
    assert shadows_seen >= 3  # the check above really ran


def test_hidden_shadow_tip_is_not_in_the_mask(frames):
    """Where the shadow tip lies under the needle (overlap) the shadow mask leaves it out."""
    for f in frames:
        ns = f.keypoints["needle_shadow_tip"]
        u, v = (int(round(c)) for c in ns.px)
        if not ns.visible and 0 <= u < 1024 and 0 <= v < 1024 and f.masks["needle"][v, u]:
            assert not f.masks["needle_shadow"][v, u]


def test_needle_shadow_darkens_the_retina():
    for state in approach_states(15):
        f = render(state)
        m = f.masks["needle_shadow"] & ~f.masks["target"]
        if m.sum() < 200:
            continue
        away = replace(state, needle=Pose(1.0, state.needle.theta_h_deg, state.needle.theta_v_deg))
        bare = render(away)
        m &= ~bare.masks["needle"]
        shadowed = f.image[m].astype(float).mean()
        lit = bare.image[m].astype(float).mean()
        assert shadowed < 0.6 * lit
        return
    pytest.fail("no state with a visible needle shadow")


def _first_frame(target_type: str):
    """The first sampled scenario with this target type whose target shadow is visible."""
    for seed in range(60):
        cfg = sample_scenario(seed)
        if cfg.target.type == target_type:
            f = render(reset(cfg))
            if f.keypoints["target_shadow"].visible:
                return f
    pytest.fail(f"no {target_type} target with a visible shadow")


def test_retinal_target_shadow_overlaps_target():
    f = _first_frame("retinal")
    overlap = (f.masks["target"] & f.masks["target_shadow"]).sum()
    assert overlap > 0 and overlap > 0.5 * f.masks["target_shadow"].sum()
    assert near(f.masks["target_shadow"], f.keypoints["target_shadow"].px)


def test_floating_target_casts_a_separate_shadow():
    f = _first_frame("floating")
    assert near(f.masks["target"], f.keypoints["target"].px)
    assert near(f.masks["target_shadow"], f.keypoints["target_shadow"].px, 2)
    # The shadow is cast on the retina, darker than the lit retina around it.
    ring = cv2.dilate(f.masks["target_shadow"].astype(np.uint8), np.ones((15, 15), np.uint8)) > 0
    ring &= ~f.masks["target_shadow"] & ~f.masks["target"] & ~f.masks["needle"] & (f.image.sum(axis=2) > 30)
    assert f.image[f.masks["target_shadow"]].mean() < 0.7 * f.image[ring].mean()


def _unlit_shadow_state():
    """A needle whose shadow falls in view but outside a narrow light cone aimed elsewhere."""
    base = sample_scenario(7)
    cfg = base.model_copy(update={"light": base.light.model_copy(update={"cone_half_angle_deg": 12.0})})
    state, _ = sample_approach_state(reset(cfg), np.random.default_rng(1), "near_shadow")
    sc = state.scene
    for ax, ay in [(4, 4), (-4, 4), (4, -4), (-4, -4), (0, 5), (5, 0), (0, -5), (-5, 0)]:
        aim = np.array([ax, ay, -10.5])
        r, th, tv = pose_from_tip(sc.light_rcm_mm, aim)
        dark = replace(state, light=Pose(7.0, float(np.degrees(th)), float(np.degrees(tv))))
        tip = shadow_tip_mm = needle_shadow_tip_mm(dark)
        seen = visible_through_limbus(sc.camera, tip, sc.limbus_z_mm, sc.limbus_radius_mm)
        if seen and not lit(dark, shadow_tip_mm[None])[0]:
            return dark
    pytest.fail("no light pose leaves the needle shadow unlit")


def test_needle_over_unlit_retina_casts_no_visible_shadow():
    dark = _unlit_shadow_state()
    f = render(dark)
    assert not f.keypoints["needle_shadow_tip"].visible
    assert not f.masks["needle_shadow"].any()
    # And the image shows no darkening: same pixels as with the needle pulled back.
    bare = render(replace(dark, needle=Pose(1.0, dark.needle.theta_h_deg, dark.needle.theta_v_deg)))
    near_needle = cv2.dilate((f.masks["needle"] | bare.masks["needle"]).astype(np.uint8), np.ones((5, 5), np.uint8))
    free = near_needle == 0  # the shaft's own edge pixels are the rasteriser's, not a shadow
    diff = np.abs(f.image.astype(int) - bare.image.astype(int)).max(axis=2)
    assert diff[free].max() <= 3


def test_same_seed_same_pixels():
    state = next(approach_states(1))
    assert np.array_equal(Renderer().render(state).image, Renderer().render(state).image)
    rnd = Renderer(randomization=Randomization())
    a = rnd.render(state, np.random.default_rng(42))
    b = Renderer(randomization=Randomization()).render(state, np.random.default_rng(42))
    c = rnd.render(state, np.random.default_rng(43))
    assert np.array_equal(a.image, b.image)
    assert all(np.array_equal(a.masks[k], b.masks[k]) for k in MASK_CLASSES)
    assert not np.array_equal(a.image, c.image)


@pytest.mark.parametrize("size", [(300, 170), (64, 900)])
def test_fundus_photo_of_any_size_loads(tmp_path, size):
    w, h = size
    photo = np.zeros((h, w, 3), np.uint8)
    photo[:] = (40, 160, 30)  # BGR: a green "fundus", unlike the procedural orange
    cv2.circle(photo, (w // 2, h // 2), min(w, h) // 4, (255, 255, 255), -1)
    path = tmp_path / "fundus.png"
    cv2.imwrite(str(path), photo)
    state = reset(sample_scenario(0))
    f = Renderer(fundus_path=str(path)).render(state)
    lit = f.image[f.masks["target"] == 0].reshape(-1, 3)
    bright = lit[lit.sum(axis=1) > 60]
    assert bright[:, 1].mean() > bright[:, 0].mean()  # green dominates: the photo was used
    cfg = ScenarioConfig.model_validate({**sample_scenario(0).model_dump(), "fundus_path": str(path)})
    assert np.array_equal(Renderer().render(reset(cfg)).image, f.image)  # the scenario field is honoured


def test_missing_or_unreadable_fundus_is_a_user_error(tmp_path):
    with pytest.raises(UserError, match="fundus: .* does not exist"):
        Renderer(fundus_path=str(tmp_path / "nope.png"))
    bad = tmp_path / "bad.png"
    bad.write_text("not an image")
    with pytest.raises(UserError, match="fundus: .* not a readable image"):
        Renderer(fundus_path=str(bad))


def test_explicit_pose_renders_needle_where_projected():
    cfg = sample_scenario(3)
    cfg = cfg.model_copy(update={"needle": cfg.needle.model_copy(
        update={"pose": InstrumentPose(r_mm=9.0, theta_h_deg=cfg.needle.pose.theta_h_deg,
                                       theta_v_deg=cfg.needle.pose.theta_v_deg)})})
    f = render(reset(cfg))
    assert near(f.masks["needle"], f.keypoints["needle_tip"].px)


def test_many_random_scenes_render_and_agree_with_keypoints():
    """Robustness sweep at low resolution: every phase, random light poses, instruments out of view."""
    from app.config import CameraConfig
    from app.sim.dataset import scaled_camera

    base = ScenarioConfig(camera=scaled_camera(CameraConfig(), 256))
    renderer = Renderer(randomization=Randomization())
    rng = np.random.default_rng(0)
    seen = 0
    for seed in range(120):
        state, _ = sample_approach_state(reset(sample_scenario(seed, base)), rng)
        f = renderer.render(state, rng)
        kps = f.keypoints
        assert f.image.shape == (256, 256, 3)
        if kps["needle_tip"].visible:
            assert near_or_behind(f, "needle", kps["needle_tip"].px)
        if kps["needle_shadow_tip"].visible:
            seen += 1
            assert near_or_behind(f, "needle_shadow", kps["needle_shadow_tip"].px)
    assert seen >= 10


def test_penumbra_sharpens_as_the_tip_nears_the_retina():
    from app.sim.render.compose import FrameJob
    from app.sim.render.randomization import Appearance

    state = reset(sample_scenario(12))
    renderer = Renderer()
    job = FrameJob(state, renderer.view(state), renderer.albedo(state, None, 0), Appearance())
    tip_xy = state.needle_tip_mm[:2]
    widths = [job._penumbra_px(np.array([*tip_xy, -np.sqrt(144 - tip_xy @ tip_xy) + h])) for h in (0.2, 1.0, 4.0)]
    assert widths[0] < widths[1] < widths[2]
    assert widths[0] < 2.0  # nearly touching: a crisp shadow


def test_needle_shadow_mask_matches_exact_ray_test():
    """The rasterised shadow polygon agrees with the definition: the ray light tip → retina point
    passes within the needle radius of its axis (away from the mask's edge pixels)."""
    from app.geometry.shadow import ray_sphere_far, segment_segment_distance
    from app.sim.observe import hidden_by_needle

    checked = 0
    for state in approach_states(15):
        f = render(state)
        m = f.masks["needle_shadow"]
        if m.sum() < 500:
            continue
        sc = state.scene
        k = np.ones((5, 5), np.uint8)
        sure_in = cv2.erode(m.astype(np.uint8), k) > 0
        sure_out = cv2.dilate(m.astype(np.uint8), k) == 0
        ys, xs = np.nonzero(cv2.dilate(m.astype(np.uint8), np.ones((41, 41), np.uint8)))
        pick = np.random.default_rng(0).choice(len(xs), min(len(xs), 3000), replace=False)
        u, v = xs[pick], ys[pick]
        front = f.masks["light_probe"] | f.masks["target"] | f.masks["needle"]  # what hides the retina
        keep = (sure_in[v, u] | sure_out[v, u]) & ~front[v, u]
        u, v = u[keep], v[keep]
        o, d = sc.camera.pixel_to_ray(np.stack([u, v], -1).astype(float))
        P = o + ray_sphere_far(o, d, sc.eye_radius_mm)[:, None] * d
        light = np.broadcast_to(state.light_tip_mm, P.shape)
        blocked = segment_segment_distance(light, P, sc.needle_rcm_mm, state.needle_tip_mm) < sc.needle_radius_mm
        seen = visible_through_limbus(sc.camera, P, sc.limbus_z_mm, sc.limbus_radius_mm)
        exact = blocked & lit(state, P) & ~hidden_by_needle(state, P) & seen
        assert np.mean(exact == sure_in[v, u]) > 0.998
        checked += 1
    assert checked >= 3


def test_a_layer_box_with_no_rows_fills_nothing():
    # A shaft whose box meets the image along its top edge only (dev 1802903520 with yolo, after a
    # light move): the box is 217 px wide and 0 rows high.
    from app.sim.render.instruments import fill

    poly = np.array([[198.3, -47.6], [214.9, -25.5], [230.0, -30.0]])
    empty = np.zeros((0, 217), np.uint8)
    fill(empty, poly, 1)
    fill(empty, poly, 1, convex=False)
    img = np.zeros((40, 40), np.uint8)
    fill(img, np.array([[5.0, 5.0], [30.0, 5.0], [30.0, 30.0]]), 1)
    assert img.sum() > 0
