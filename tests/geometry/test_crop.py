import cv2
import numpy as np
import pytest

from app.geometry.crop import (
    FINE_TIP_MARGIN_PX,
    TIP_MARGIN_PX,
    CropBox,
    box_at,
    crop,
    fine_crop_box,
    paste,
    training_crop_box,
    upscaled_above,
)

HW = (1024, 1024)


def test_box_stays_inside_the_frame():
    assert box_at(np.array([5.0, 1020.0]), 320, HW) == CropBox(0, 704, 320)
    assert box_at(np.array([512.0, 512.0]), 320, HW) == CropBox(352, 352, 320)
    with pytest.raises(ValueError, match="does not fit"):
        box_at(np.array([10.0, 10.0]), 320, (200, 400))


def test_fine_crop_holds_tip_and_the_ray_beyond_it():
    tip, light = np.array([500.0, 500.0]), np.array([300.0, 500.0])  # the ray runs to +x
    box = fine_crop_box(tip, light, HW, 320)
    assert box.contains(tip, FINE_TIP_MARGIN_PX)
    # as much of the ray as fits beyond the tip: the tip sits near the crop's left edge
    assert box.x0_px == pytest.approx(500 - FINE_TIP_MARGIN_PX, abs=1)
    assert box.contains(tip + [320 - 2 * FINE_TIP_MARGIN_PX - 1, 0])
    # a known shadow tip close by: the box is centred on the two, the cap kept
    shadow = tip + [60.0, 0.0]
    b2 = fine_crop_box(tip, light, HW, 320, shadow_px=shadow)
    assert b2.contains(tip, FINE_TIP_MARGIN_PX) and b2.contains(shadow + [24, 0])
    assert abs((b2.x0_px + 160) - (500 + 42)) <= 1


def test_fine_crop_keeps_shaft_behind_the_tip():
    tip, light = np.array([500.0, 500.0]), np.array([500.0, 300.0])  # ray runs down (+y)
    needle_dir = np.array([1.0, 0.0])  # needle comes in from the left
    box = fine_crop_box(tip, light, HW, 320, needle_dir=needle_dir)
    assert box.contains(tip, FINE_TIP_MARGIN_PX) and box.contains(tip - [96, 0])
    assert box.contains(tip + [0, 200])


def test_fine_crop_at_the_frame_edge_still_holds_the_tip():
    tip, light = np.array([1015.0, 8.0]), np.array([800.0, 200.0])  # ray runs out of the frame
    box = fine_crop_box(tip, light, HW, 320)
    assert box == CropBox(704, 0, 320) and box.contains(tip)


def test_fine_crop_without_light_centres_the_tip():
    box = fine_crop_box(np.array([400.0, 600.0]), None, HW, 320)
    assert box == CropBox(240, 440, 320)


def test_training_crops_jitter_but_always_hold_the_tip():
    rng = np.random.default_rng(0)
    tip, light, shadow = np.array([600.0, 400.0]), np.array([450.0, 400.0]), np.array([780.0, 400.0])
    boxes = [training_crop_box(tip, light, shadow, HW, 320, rng) for _ in range(400)]
    assert all(b.contains(tip, TIP_MARGIN_PX) for b in boxes)
    rel = np.array([tip - [b.x0_px, b.y0_px] for b in boxes])
    near_edge = (rel.min(axis=1) < 40) | (rel.max(axis=1) > 280)
    assert 0.1 < near_edge.mean() < 0.9  # tips near the crop's edge, and not only there
    with_shadow = np.mean([b.contains(shadow) for b in boxes])
    assert with_shadow > 0.6  # mostly, the crop takes in the stretch to the shadow tip
    assert len({(b.x0_px, b.y0_px) for b in boxes}) > 300


def test_paste_replaces_exactly_the_box():
    rng = np.random.default_rng(1)
    full = rng.random((1024, 1024)) > 0.5
    part = rng.random((320, 320)) > 0.5
    box = CropBox(700, 3, 320)
    out = paste(full, part, box)
    assert np.array_equal(crop(out, box), part)
    outside = np.ones_like(full)
    outside[box.slices] = False
    assert np.array_equal(out[outside], full[outside])
    assert not np.array_equal(out, full) and full is not out
    with pytest.raises(ValueError, match="paste"):
        paste(full, part[:100], box)


@pytest.mark.parametrize("src_hw, out_hw", [((320, 320), (1024, 1024)), ((240, 320), (768, 1024)),
                                            ((97, 130), (301, 517)), ((320, 320), (331, 331))])
def test_upscaled_above_equals_the_whole_frame_upscale(src_hw, out_hw):
    rng = np.random.default_rng(7)
    for k in range(60):
        soft = np.zeros(src_hw, np.float32)
        y0, x0 = rng.integers(0, src_hw[0]), rng.integers(0, src_hw[1])
        y1, x1 = rng.integers(y0, src_hw[0] + 1), rng.integers(x0, src_hw[1] + 1)
        if k % 5 == 0:  # at the frame's border
            y0, x1 = 0, src_hw[1]
        soft[y0:y1, x0:x1] = rng.random((y1 - y0, x1 - x0), dtype=np.float32)
        whole = cv2.resize(soft, out_hw[::-1], interpolation=cv2.INTER_LINEAR) > 0.5
        assert np.array_equal(upscaled_above(soft, out_hw), whole)


def test_upscaled_above_of_nothing_is_nothing():
    assert not upscaled_above(np.zeros((320, 320), np.float32), (1024, 1024)).any()
