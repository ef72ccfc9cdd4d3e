"""A retinal target's dark rim taken into the needle shadow's mask is opened away; a shadow's body
and its end over the mark stay."""

from __future__ import annotations

from dataclasses import replace

import cv2
import numpy as np

from app.perception.extract import ExtractConfig, features_from_segmentation
from app.perception.mask_features import feature_from_mask
from app.perception.segmentation import Segmentation
from app.perception.target_rim import apart_from_target_rim
from app.sim.observe import KeyPoint

TARGET_PX = (286, 174)  # the mark's centre, just above the shadow's end


def _shadow(end_x: int) -> np.ndarray:
    """A needle shadow: a 31-px bar from the right edge, ending in a round cap centred at ``end_x``."""
    m = np.zeros((400, 600), np.uint8)
    cv2.rectangle(m, (end_x, 185), (599, 215), 1, cv2.FILLED)
    cv2.circle(m, (end_x, 200), 15, 1, cv2.FILLED)
    return m.astype(bool)


def _rim_arc() -> np.ndarray:
    """The lower half of the mark's rim (radius 14 px, 3 px wide), touching the shadow's cap."""
    a = np.zeros((400, 600), np.uint8)
    cv2.ellipse(a, TARGET_PX, (14, 14), 0, 0, 180, 1, 3)
    return a.astype(bool)


def _tip(mask: np.ndarray) -> np.ndarray:
    f = feature_from_mask(mask, back_hint_px=np.array([599.0, 200.0]))
    assert f is not None
    return f.tip_px


def test_the_rim_arc_joined_to_the_shadows_end_is_opened_away() -> None:
    shadow = _shadow(300)
    mask = shadow | _rim_arc()
    assert cv2.connectedComponents(mask.astype(np.uint8))[0] == 2  # one blob: the arc is joined
    assert np.linalg.norm(_tip(mask) - _tip(shadow)) > 10  # the arc bends the end toward the mark
    out = apart_from_target_rim(mask, np.array(TARGET_PX, float))
    beside = cv2.distanceTransform((~shadow).astype(np.uint8), cv2.DIST_L2, 5) > 4
    assert (mask & beside).sum() > 50 and not (out & beside).any()  # the arc is gone, but where it joins the cap
    assert (shadow & ~out).sum() <= 2  # the shadow's body stays
    assert np.linalg.norm(_tip(out) - _tip(shadow)) <= 1.5
    assert (mask & _rim_arc()).any()  # the given mask is not changed in place


def test_a_shadow_whose_end_lies_over_the_mark_is_kept() -> None:
    shadow = _shadow(270)  # the cap covers the mark's centre
    assert apart_from_target_rim(shadow, np.array(TARGET_PX, float)) is shadow


def test_corners_nibbled_off_a_ragged_outline_stay() -> None:
    # An opening takes 1-3 px corners off a ragged outline too; those alone moved a shadow tip read
    # beside a hidden mark by 7 px (held-out frame 220 of seed 9001).
    shadow = _shadow(300)
    rng = np.random.default_rng(0)
    edge = cv2.dilate(shadow.astype(np.uint8), np.ones((3, 3), np.uint8)).astype(bool) & ~shadow
    ragged = shadow | (edge & (rng.random(shadow.shape) < 0.3))
    assert apart_from_target_rim(ragged, np.array(TARGET_PX, float)) is ragged


def test_without_a_mark_or_one_far_from_the_mask_nothing_changes() -> None:
    mask = _shadow(300) | _rim_arc()
    assert apart_from_target_rim(mask, None) is mask
    assert apart_from_target_rim(mask, np.array([np.nan, 10.0])) is mask
    assert apart_from_target_rim(mask, np.array([40.0, 40.0])) is mask


def _features(target_type: str, cfg: ExtractConfig | None = None, rim: bool = True):
    """The needle's tip at (230, 160), the light tip beyond it up-left, so the tip's shadow lies on
    the ray down-right, at the shadow's cap; the mark where its rim touches the cap."""
    shadow = _shadow(300) | (_rim_arc() if rim else False)
    needle = np.zeros(shadow.shape, np.uint8)
    cv2.line(needle, (230, 160), (420, 0), 1, 17)
    needle = needle.astype(bool)
    seg = Segmentation({"needle": needle, "needle_shadow": shadow & ~needle},
                       {"needle": 0.9, "needle_shadow": 0.9}, mask_step_px=1.0, refined=True)
    z = np.zeros(3)
    end = _tip(_shadow(300))  # the light ray runs through the shadow's end
    light = np.array([230.0, 160.0]) - 0.5 * (end - np.array([230.0, 160.0]))
    kps = {"light_tip": KeyPoint("light_tip", z, light, True),
           "target": KeyPoint("target", z, np.array(TARGET_PX, float), True),
           "target_shadow": KeyPoint("target_shadow", z, np.array(TARGET_PX, float), True)}
    return features_from_segmentation(seg, kps, target_type, cfg=cfg or ExtractConfig())


def test_features_read_the_shadows_own_end_at_a_retinal_target_only() -> None:
    own = _features("retinal", rim=False).needle_shadow_tip_px  # the shadow's end with no rim taken in
    retinal = _features("retinal")
    bent = _features("retinal", replace(ExtractConfig(), target_rim_apart=False))
    assert own is not None and retinal.needle_shadow_tip_px is not None and bent.needle_shadow_tip_px is not None
    assert np.linalg.norm(retinal.needle_shadow_tip_px - own) <= 4.0
    # The bent end reads nearer the needle tip: a gap shorter than it is (6 px here, where the shadow's
    # axis crossing the light ray places the tip; 10+ px with the end cap's fit alone).
    tip = retinal.needle_tip_px
    assert np.linalg.norm(bent.needle_shadow_tip_px - tip) < np.linalg.norm(own - tip) - 5
    # A floating target is a body above the retina, drawn with no rim: its mask is not opened.
    floating = _features("floating", replace(ExtractConfig(), target_shadow_apart=False))
    assert np.allclose(floating.needle_shadow_tip_px, bent.needle_shadow_tip_px)
