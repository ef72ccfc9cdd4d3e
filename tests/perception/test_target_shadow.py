"""A floating target's shadow taken into the needle shadow's mask is cut out where the image shows
the two apart, and left where they are one dark blob."""

from __future__ import annotations

import cv2
import numpy as np

from app.perception.extract import features_from_segmentation
from app.perception.mask_features import feature_from_mask
from app.perception.segmentation import Segmentation
from app.perception.target_shadow import apart_from_target_shadow
from app.sim.observe import KeyPoint

TARGET_SHADOW_PX = np.array([240.0, 200.0])
LIT, DARK, PALE = (170, 70, 40), (25, 10, 6), (120, 50, 28)
# Penumbra where the two blurred edges meet: darker than half-way between lit and shadow, paler than the shadows.
NECK = (60, 25, 14)


def _scene(gap_px: int, neck: bool = False) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A needle shadow (bar from the right edge ending in a cap at x = 300 + gap) and a target's
    shadow (a disk at x = 240); a mask that covers both and the pale penumbra between them (with
    ``neck``, a darker band 8 px wide joins them across it)."""
    img = np.zeros((400, 600, 3), np.uint8)
    img[:] = LIT
    dark = np.zeros((400, 600), np.uint8)
    cv2.rectangle(dark, (300 + gap_px, 185), (599, 215), 1, cv2.FILLED)
    cv2.circle(dark, (300 + gap_px, 200), 15, 1, cv2.FILLED)
    cv2.circle(dark, (240, 200), 12, 1, cv2.FILLED)
    img[:, 250:300 + gap_px][cv2.dilate(dark, np.ones((9, 9), np.uint8))[:, 250:300 + gap_px] > 0] = PALE
    if neck:
        cv2.rectangle(img, (240, 196), (300 + gap_px, 204), NECK, cv2.FILLED)
    img[dark > 0] = DARK
    img = cv2.GaussianBlur(img, (0, 0), 2.0)
    mask = dark.copy()
    cv2.rectangle(mask, (240, 193), (300 + gap_px, 207), 1, cv2.FILLED)  # the bridge YOLO draws
    return img, mask.astype(bool), np.zeros_like(mask, bool)


def _tip_x(mask: np.ndarray) -> float:
    f = feature_from_mask(mask, back_hint_px=np.array([599.0, 200.0]))
    assert f is not None
    return float(f.tip_px[0])


def test_a_target_shadow_bridged_to_the_needles_is_cut_out() -> None:
    img, mask, needle = _scene(gap_px=50)
    assert _tip_x(mask) < 240  # the bridged mask's end lies on the target's shadow
    out = apart_from_target_shadow(mask, needle, img, TARGET_SHADOW_PX)
    assert not out[200, 240]  # the target's shadow is gone
    assert out[200, 500]  # the needle's shadow stays
    assert abs(_tip_x(out) - (350 - 15)) <= 6  # its end is its own cap again
    assert mask[200, 240]  # the given mask is not changed in place


def test_a_target_shadow_joined_by_a_neck_of_penumbra_is_cut_out() -> None:
    # Traced on yolo seed 1380032418: the half-way split kept the neck, and the shadow's tip read
    # on the target's shadow, 35 px short of its true end.
    img, mask, needle = _scene(gap_px=0, neck=True)  # the needle shadow's cap 33 px from the disk's edge
    score = 255 - img.max(axis=2).astype(int)
    assert score[200, 268] > (score[200, 500] + score[150, 268]) / 2  # the neck is dark enough to stay at half-way
    out = apart_from_target_shadow(mask, needle, img, TARGET_SHADOW_PX)
    assert not out[200, 240] and out[200, 500]
    assert abs(_tip_x(out) - (300 - 15)) <= 6
    # The same shadows with pale penumbra between them are cut by the half-way split alone.
    pale_img, pale_mask, _ = _scene(gap_px=0)
    assert not np.array_equal(apart_from_target_shadow(pale_mask, needle, pale_img, TARGET_SHADOW_PX), pale_mask)


def test_shadows_that_are_one_dark_blob_are_left_as_they_are() -> None:
    img, mask, needle = _scene(gap_px=-50)  # the needle shadow's cap lies over the target's shadow
    out = apart_from_target_shadow(mask, needle, img, TARGET_SHADOW_PX)
    assert np.array_equal(out, mask)


def test_without_a_marked_target_shadow_or_one_far_from_the_mask_nothing_changes() -> None:
    img, mask, needle = _scene(gap_px=50)
    assert apart_from_target_shadow(mask, needle, img, None) is mask
    far = np.array([40.0, 40.0])
    assert np.array_equal(apart_from_target_shadow(mask, needle, img, far), mask)


def _frame(target_type: str):
    """A needle from the top right to its tip at (180, 200), the light tip behind it at (100, 200),
    and the scene above: the needle's shadow ends at x = 335 on the light's ray, the target's at 240."""
    img, shadow, _ = _scene(gap_px=50)
    needle = np.zeros(shadow.shape, np.uint8)
    cv2.line(needle, (180, 200), (470, 0), 1, 30)
    img[needle > 0] = (200, 200, 205)
    seg = Segmentation({"needle": needle.astype(bool), "needle_shadow": shadow & ~needle.astype(bool)},
                       {"needle": 0.9, "needle_shadow": 0.9}, mask_step_px=1.0, refined=True)
    z = np.zeros(3)
    kps = {"light_tip": KeyPoint("light_tip", z, np.array([100.0, 200.0]), True),
           "target": KeyPoint("target", z, np.array([185.0, 200.0]), True),
           "target_shadow": KeyPoint("target_shadow", z, TARGET_SHADOW_PX, True)}
    return features_from_segmentation(seg, kps, target_type, image=img)


def test_only_a_floating_targets_shadow_is_cut_out() -> None:
    # A retinal target is its own shadow, on the retina: a shadow that reaches it must read so,
    # or the tip-shadow gap would read longer than it is.
    floating, retinal = _frame("floating"), _frame("retinal")
    assert floating.needle_shadow_tip_px is not None and retinal.needle_shadow_tip_px is not None
    assert floating.needle_shadow_tip_px[0] > 320, floating.needle_shadow_tip_px
    assert retinal.needle_shadow_tip_px[0] < 260, retinal.needle_shadow_tip_px


def test_a_target_shadow_that_is_a_piece_of_its_own_is_left_alone() -> None:
    # The needle's shadow is chosen without it, and re-deciding its edges near the target would
    # move the needle shadow's end for nothing (held-out frame 281 of seed 9001: 2.1 px → 12.0 px).
    img, mask, needle = _scene(gap_px=50)
    apart = mask & (img.max(axis=2) < 60)  # the mask without its bridge
    assert cv2.connectedComponents(apart.astype(np.uint8))[0] == 3  # background, disk, needle shadow
    assert apart_from_target_shadow(apart, needle, img, TARGET_SHADOW_PX) is apart
