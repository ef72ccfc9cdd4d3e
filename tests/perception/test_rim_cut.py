"""A shadow the window's rim cut along its length is not read for a line.

In the closed loop (paper + yolo, --seed 0 and 1 batches) 8 of 60 episodes ended asking for the
light: the needle shadow ran out of the window, and what was left in view was a lens-shaped stub
along the rim. Its fitted line ran along the rim, ~90° off the shadow's, so p_esp looked
ill-conditioned and the controller stopped for a light move that could not help.
"""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from app.perception.extract import ExtractConfig, extract_needle_and_shadow, frame_window_hull
from app.perception.mask_features import largest_blob
from app.perception.segmentation import Segmentation
from app.perception.window import depth_in_hull_px, rim_span_share, window_hull

CENTRE, RADIUS = (512, 512), 450


def _image() -> np.ndarray:
    img = np.zeros((1024, 1024, 3), np.uint8)
    cv2.circle(img, CENTRE, RADIUS, (170, 70, 40), cv2.FILLED)
    return img


def _disc(centre: tuple[int, int], radius: int) -> np.ndarray:
    yy, xx = np.mgrid[:1024, :1024]
    return (xx - centre[0]) ** 2 + (yy - centre[1]) ** 2 <= radius**2


WINDOW = _disc(CENTRE, RADIUS)
# A wide shadow beyond the right rim with 35 px of it in view: a lens along the rim, 2 x 170 px tall.
LENS = _disc((1000, 512), 70) & WINDOW
# A shadow bar that crosses the rim: its back end cut, its tip in view.
BAR = np.zeros((1024, 1024), bool)
BAR[490:535, 700:1024] = True
BAR &= WINDOW


def test_depth_in_hull_is_the_distance_to_the_nearest_edge() -> None:
    square = np.array([[0.0, 0.0], [100.0, 0.0], [100.0, 100.0], [0.0, 100.0]])
    pts = np.array([[50.0, 50.0], [10.0, 60.0], [50.0, -5.0], [99.0, 99.0]])
    assert depth_in_hull_px(pts, square) == pytest.approx([50.0, 10.0, -5.0, 1.0])
    assert depth_in_hull_px(pts, square[::-1]) == pytest.approx([50.0, 10.0, -5.0, 1.0])  # either winding


def test_window_hull_follows_the_rim() -> None:
    hull = window_hull(_image())
    rim = np.array([[CENTRE[0] + RADIUS * np.cos(a), CENTRE[1] + RADIUS * np.sin(a)]
                    for a in np.linspace(0, 2 * np.pi, 36, endpoint=False)])
    assert np.abs(depth_in_hull_px(rim, hull)).max() < 4.0


@pytest.mark.parametrize(("mask", "cut"), [(LENS, True), (BAR, False)])
def test_rim_span_tells_a_stub_cut_along_its_length_from_a_shadow_crossing_the_rim(mask, cut) -> None:
    hull = window_hull(_image())
    contour = largest_blob(mask)
    vx, vy, _, _ = cv2.fitLine(contour.astype(np.float32), cv2.DIST_L2, 0, 0.01, 0.01).ravel()
    share = rim_span_share(contour, np.array([vx, vy]), hull, 8.0)
    assert (share > 0.8) if cut else (share < 0.3)


def test_rim_span_share_skips_only_points_that_cannot_be_on_the_rim() -> None:
    # The share measured on the points near the rim equals the one measured on every point.
    hull = window_hull(_image())
    rng = np.random.default_rng(3)
    for _ in range(20):
        r = rng.uniform(0, RADIUS + 20, 300)
        a = rng.uniform(0, 2 * np.pi, 300)
        pts = np.stack([CENTRE[0] + r * np.cos(a), CENTRE[1] + r * np.sin(a)], axis=1)
        d = rng.normal(size=2)
        d /= np.linalg.norm(d)
        t = pts @ d
        on = depth_in_hull_px(pts, hull) <= 8.0
        every = (t[on].max() - t[on].min()) / (t.max() - t.min()) if on.sum() >= 2 else 0.0
        assert rim_span_share(pts, d, hull, 8.0) == pytest.approx(every)


@pytest.mark.parametrize(("mask", "found"), [(LENS, False), (BAR, True)])
def test_a_rim_cut_stub_is_no_shadow_but_a_shadow_crossing_the_rim_is(mask, found) -> None:
    img = _image()
    img[mask] = (40, 15, 8)
    seg = Segmentation({"needle": np.zeros_like(mask), "needle_shadow": mask},
                       {"needle": 0.0, "needle_shadow": 0.9}, mask_step_px=1.0)
    _, shadow = extract_needle_and_shadow(seg, None, image=img)
    assert (shadow is not None) == found
    if found:  # its line runs along the bar, its tip at the bar's end in view
        assert abs(shadow.line.direction[1]) < 0.05 and abs(shadow.tip_px[0] - 700) < 25


def test_the_segmenter_s_window_is_used_where_it_gives_one() -> None:
    masks = {"needle": np.zeros_like(LENS), "needle_shadow": LENS}
    far = np.array([[0.0, 0.0], [4000.0, 0.0], [4000.0, 4000.0], [0.0, 4000.0]]) - 1500.0  # a rim far away
    seg = Segmentation(masks, {"needle": 0.0, "needle_shadow": 0.9}, window_hull=far)
    assert frame_window_hull(seg, _image()) is far
    _, shadow = extract_needle_and_shadow(seg, None, image=_image())
    assert shadow is not None  # with no rim near it, the stub reads as a shadow (along the rim)
    bare = Segmentation(masks, seg.confidence)
    assert np.abs(depth_in_hull_px(frame_window_hull(bare, _image()), window_hull(_image()))).max() < 1e-9
    assert frame_window_hull(bare, None) is None  # nothing to find the window on
    assert extract_needle_and_shadow(bare, None, image=None)[1] is not None


def test_an_end_on_the_rim_is_the_back_whatever_else_says() -> None:
    """A shadow that runs out of the window: the end at the rim is a cut, the tip the other end,
    even where the back hint (the trocar) lies beyond the tip's end."""
    img = _image()
    img[BAR] = (40, 15, 8)
    seg = Segmentation({"needle": np.zeros_like(BAR), "needle_shadow": BAR},
                       {"needle": 0.0, "needle_shadow": 0.9}, mask_step_px=1.0)
    wrong_hint = np.array([200.0, 512.0])  # on the tip's side
    cfg = ExtractConfig(check_light_beyond=False)
    _, shadow = extract_needle_and_shadow(seg, wrong_hint, cfg, image=img)
    assert shadow is not None and abs(shadow.tip_px[0] - 700) < 25 and shadow.line.direction[0] < 0
    _, blind = extract_needle_and_shadow(seg, wrong_hint, cfg, image=None)  # no window: the hint decides
    assert blind is not None and blind.tip_px[0] > 900


def test_on_a_render_the_stub_classical_found_is_dropped() -> None:
    """Held-out render 140 of seed 9001 (scenario 3079550283): the needle shadow runs out of the
    window; classical's mask keeps the stub at the rim, whose line read 147° off the truth."""
    from itertools import islice

    from app.eval.oracle import oracle_features
    from app.perception.extract import line_angle_deg
    from app.perception.segmentation import make_segmenter
    from app.sim.heldout import heldout_frames

    smp = next(islice(heldout_frames(141, 9001), 140, None))
    assert smp.seed == 3079550283
    seg = make_segmenter("classical").segment(smp.frame.image)
    light, img = smp.frame.keypoints["light_tip"].px, smp.frame.image
    truth = oracle_features(smp.state).needle_shadow_line
    _, kept = extract_needle_and_shadow(seg, None, ExtractConfig(max_rim_span=2.0), light, image=img)
    assert kept is not None and line_angle_deg(kept.line, truth) > 30
    assert extract_needle_and_shadow(seg, None, ExtractConfig(), light, image=img)[1] is None


def _needle_bar(x0: int, x1: int) -> np.ndarray:
    """A 40 px wide needle-class blob from x0 to x1 across the window's right side, in view only."""
    bar = np.zeros((1024, 1024), bool)
    bar[492:532, x0:x1] = True
    return bar & WINDOW


@pytest.mark.parametrize(("x0", "x1", "found"), [(905, 1024, True), (600, 660, False)])
def test_a_stubby_needle_is_seen_only_where_the_rim_cuts_its_shaft(x0, x1, found) -> None:
    """A needle just inside the window shows a stub 1.4 times as long as wide (yolo seeds
    839848226, 1927500810: lost from the start); the same stub inside the window is no needle."""
    mask = _needle_bar(x0, x1)
    seg = Segmentation({"needle": mask, "needle_shadow": np.zeros_like(mask)},
                       {"needle": 0.8, "needle_shadow": 0.0}, mask_step_px=1.0)
    assert extract_needle_and_shadow(seg, None, ExtractConfig(rim_stub_limits=ExtractConfig().needle_limits),
                                     image=_image())[0] is None  # too stubby for a needle's shape
    needle, _ = extract_needle_and_shadow(seg, None, image=_image())
    assert (needle is not None) == found
    if found:  # the end at the rim is the back; the tip is the end in view, the line points inward
        assert abs(needle.tip_px[0] - 905) < 25 and needle.line.direction[0] < -0.99


def test_without_a_trocar_estimate_the_needle_s_end_on_the_rim_is_its_back() -> None:
    """Seed 5 (the dashboard's --seed 5): the stub's line had the needle backwards, and the last
    frame's direction kept it so as the shaft came into view; the tip then read at the rim. An end
    on the rim is the back while no trocar estimate says which end is which."""
    from app.perception.extract import frame_features
    from app.perception.features import Line2D
    from app.sim.observe import KeyPoint

    mask = _needle_bar(850, 1024)  # long enough for the needle's own shape limits
    seg = Segmentation({"needle": mask, "needle_shadow": np.zeros_like(mask)},
                       {"needle": 0.8, "needle_shadow": 0.0}, mask_step_px=1.0)
    backwards = Line2D(np.array([960.0, 512.0]), np.array([1.0, 0.0]))  # pointing out of the window
    needle, _ = extract_needle_and_shadow(seg, None, prior=backwards, image=_image())
    assert needle is not None and abs(needle.tip_px[0] - 850) < 25 and needle.line.direction[0] < -0.99
    # With a trocar estimate, the trocar says which end is the back, as before.
    beyond_tip = np.array([300.0, 512.0])
    hinted, _ = extract_needle_and_shadow(seg, beyond_tip, image=_image())
    assert hinted is not None and hinted.tip_px[0] > 900
    # The features say how far inside the rim the needle reaches; a stub less than RIM_STUB_PX in is 'entering'.
    from app.perception.features import RIM_STUB_PX, Features

    z = np.zeros(3)
    kps = {name: KeyPoint(name, z, np.array([400.0, 400.0]), True) for name in ("light_tip", "target", "target_shadow")}
    for x0 in (850, 905):
        bar = _needle_bar(x0, 1024)
        s = Segmentation({"needle": bar, "needle_shadow": np.zeros_like(bar)},
                         {"needle": 0.8, "needle_shadow": 0.0}, mask_step_px=1.0)
        _, f = frame_features(s, kps, "retinal", image=_image())
        tip_depth = RADIUS - abs(f.needle_tip_px[0] - CENTRE[0])
        assert f.needle_rim_depth_px == pytest.approx(tip_depth, abs=3.0) and not f.needle_entering
    # Read backwards (a trocar estimate beyond the tip: yolo seed 579362555's first two lines put it
    # there), the needle still reaches as far: no stub, so its lines still go to the trocar estimate.
    _, backwards_f = frame_features(seg, kps, "retinal", trocar_px=beyond_tip, image=_image())
    assert backwards_f.needle_tip_px[0] > 900 and backwards_f.needle_rim_depth_px > 100
    assert not backwards_f.needle_entering
    stub = Features(np.zeros(2), np.zeros(2), None, needle_rim_depth_px=RIM_STUB_PX - 1.0)
    assert stub.needle_entering and not Features(np.zeros(2), np.zeros(2), None).needle_entering
