"""A shadow tip that may lie under the needle's silhouette is flagged: it may not be the tip's.

Seed 972122756 (paper + yolo, --seed 1 batch) touched the retina that way: the tip's shadow was
under the needle, the end where the shadow came out from under it was read as the tip, 18-21 px
from the needle tip where the truth was 5-9 px, and the safety rule (15 px) never fired.
"""

from __future__ import annotations

import numpy as np
import pytest

from app.perception.extract import assemble, features_from_segmentation, needle_cover_px
from app.perception.features import Line2D
from app.perception.mask_features import MaskFeature
from app.perception.segmentation import make_segmenter
from app.sim.heldout import heldout_frames
from app.sim.observe import KeyPoint, lit, needle_shadow_tip_mm

TIP = np.array([500.0, 500.0])
AXIS = np.array([1.0, 0.0])  # trocar → tip


def shadow_lit(state) -> bool:
    return bool(lit(state, needle_shadow_tip_mm(state)[None])[0])


def _needle(width_px: float = 30.0, length_px: float = 300.0) -> MaskFeature:
    return MaskFeature(TIP.copy(), Line2D(TIP.copy(), AXIS.copy()), TIP - length_px * AXIS, length_px, width_px, 0.9)


def _light_for(ray: np.ndarray) -> np.ndarray:
    """A light tip whose ray through the needle tip runs along ``ray`` beyond it."""
    return TIP - 200.0 * np.asarray(ray, float) / np.linalg.norm(ray)


def _shadow(tip_px: np.ndarray, axis: Line2D | None = None) -> MaskFeature:
    d = np.array([1.0, 0.0])
    return MaskFeature(tip_px, Line2D(tip_px, d), tip_px - 200 * d, 200.0, 40.0, 0.9, axis=axis)


def _kps(light_px: np.ndarray) -> dict[str, KeyPoint]:
    z = np.zeros(3)
    return {"light_tip": KeyPoint("light_tip", z, light_px, True),
            "target": KeyPoint("target", z, np.array([700.0, 700.0]), True),
            "target_shadow": KeyPoint("target_shadow", z, np.array([700.0, 700.0]), True)}


@pytest.mark.parametrize(("ray", "cover_px"), [
    ((1.0, 0.0), 15.0),  # forward, on the axis: the round cap's radius
    ((0.0, 1.0), 15.0),  # square to the shaft
    ((-np.cos(np.radians(30)), np.sin(np.radians(30))), 30.0),  # back across the shaft at 30°: 15 / sin 30°
    ((-1.0, 0.0), 300.0),  # back along the axis: under the whole visible shaft
])
def test_needle_cover_px(ray, cover_px) -> None:
    assert needle_cover_px(_needle(), _light_for(ray)) == pytest.approx(cover_px, rel=1e-6)


def test_a_shadow_tip_that_may_be_under_the_needle_is_flagged() -> None:
    ray = np.array([-np.cos(np.radians(30)), np.sin(np.radians(30))])  # the needle covers 30 px of it
    light = _light_for(ray)
    for gap_px, excess_px, maybe_hidden in ((40.0, 0.0, False), (25.0, 0.0, True), (34.0, 0.0, False),
                                            (34.0, 7.0, True), (40.0, 7.0, False)):
        f = assemble(_needle(), _shadow(TIP + gap_px * ray), _kps(light), "retinal", gap_excess_px=excess_px)
        assert f.needle_shadow_maybe_hidden is maybe_hidden, (gap_px, excess_px)
        assert f.gap_excess_px == excess_px
        # What was seen is still reported: the landing rule may use it, the safety rule may not.
        assert f.shadow_visible and np.hypot(*(f.needle_shadow_tip_px - TIP)) == pytest.approx(gap_px, abs=1e-6)
    assert not assemble(_needle(), None, _kps(light), "retinal", gap_excess_px=7.0).needle_shadow_maybe_hidden


@pytest.mark.parametrize(("crossing_px", "gap_px", "maybe_hidden"), [
    (None, 35.0, True),  # no axis: the gap alone (35 − 7 px of excess within the 30-px cover)
    (34.0, 34.0, False),  # end and crossing agree, both 3 px or more beyond the cover: in view
    (32.0, 32.0, True),  # they agree, but the crossing is within 3 px of the cover
    (20.0, 20.0, True),  # the crossing under the needle (a hidden tip's): nearer, so the tip read there
    (44.0, 35.0, True),  # the crossing 9 px beyond the end: the two reads part
])
def test_a_tip_whose_end_and_axis_agree_beyond_the_cover_is_not_flagged(crossing_px, gap_px, maybe_hidden) -> None:
    """Both the shadow's end and where its axis crosses the light ray say where the tip's shadow is;
    under the needle the end seen is where the shaft's shadow comes out, and the two part."""
    ray = np.array([-np.cos(np.radians(30)), np.sin(np.radians(30))])  # the needle covers 30 px of it
    axis = None
    if crossing_px is not None:  # the shadow's axis, crossing the ray at 60°
        a = np.arctan2(ray[1], ray[0]) + np.radians(60)
        axis = Line2D(TIP + crossing_px * ray, np.array([np.cos(a), np.sin(a)]))
    f = assemble(_needle(), _shadow(TIP + 35.0 * ray, axis), _kps(_light_for(ray)), "retinal", gap_excess_px=7.0)
    assert np.hypot(*(f.needle_shadow_tip_px - TIP)) == pytest.approx(gap_px, abs=1e-6)
    assert f.needle_shadow_maybe_hidden is maybe_hidden


def test_a_shadow_tip_behind_the_needle_tip_is_no_tip() -> None:
    """On the light's side of the tip a shadow end is not the tip's shadow (classical read shaft
    shadows 270-325 px behind it, which the ray then put on the tip: gap 0, and a retreat)."""
    ray = np.array([1.0, 0.0])  # the light straight behind, on the needle's axis
    kps = _kps(_light_for(ray))
    assert assemble(_needle(), _shadow(TIP - 270.0 * ray + [0.0, 3.0]), kps, "retinal").needle_shadow_tip_px is None
    near = assemble(_needle(), _shadow(TIP - 5.0 * ray), kps, "retinal").needle_shadow_tip_px
    assert near is not None and np.allclose(near, TIP)  # within max_behind_px: taken as met
    beyond = assemble(_needle(), _shadow(TIP + 50.0 * ray), kps, "retinal").needle_shadow_tip_px
    assert np.allclose(beyond, TIP + 50.0 * ray)


def test_hidden_shadow_tips_are_flagged_on_renders() -> None:
    """Near the retina (the last ~1 mm), most shadow tips the needle covers but the classical
    segmenter still reports are flagged; farther out, shadow tips in plain view are not."""
    seg = make_segmenter("classical")
    flagged = {True: [], False: []}  # the shadow tip hidden → flags
    for phase in ("near_shadow", "close"):
        for smp in heldout_frames(40, 4242, phase=phase):
            kps = smp.frame.keypoints
            f = features_from_segmentation(seg.segment(smp.frame.image), kps, smp.state.target_type,
                                           image=smp.frame.image, gap_excess_px=seg.gap_excess_px)
            tip, shadow = kps["needle_tip"], kps["needle_shadow_tip"]
            if not f.shadow_visible or not shadow_lit(smp.state):
                continue
            if not shadow.visible:
                flagged[True].append(f.needle_shadow_maybe_hidden)
            elif np.hypot(*(tip.px - shadow.px)) > 40.0:
                flagged[False].append(f.needle_shadow_maybe_hidden)
    assert len(flagged[True]) >= 15 and len(flagged[False]) >= 10, {k: len(v) for k, v in flagged.items()}
    assert np.mean(flagged[True]) >= 0.85, flagged
    assert np.mean(flagged[False]) <= 0.05, flagged
