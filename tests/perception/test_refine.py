"""Coarse masks redrawn on the image's pixels: edges back at full resolution, tips where they are."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from app.eval.oracle import oracle_features
from app.perception.extract import features_from_segmentation
from app.perception.refine import RefineConfig, _redraw, refine
from app.perception.segmentation import SEG_CLASSES, Segmentation
from app.sim.approach import sample_approach_state
from app.sim.render import Renderer
from app.sim.sampling import sample_scenario
from app.sim.state import reset

CELL_PX = 12.8  # YOLO's prototype cell in a 1024-px frame (1/4 of a 320-px input)


def _coarse(mask: np.ndarray) -> np.ndarray:
    """What a mask built on prototypes at 1/4 of a 320-px input looks like: 80 x 80, bilinear up."""
    h, w = mask.shape
    small = cv2.resize(mask.astype(np.float32), (round(w / CELL_PX), round(h / CELL_PX)), interpolation=cv2.INTER_AREA)
    return cv2.resize(small, (w, h), interpolation=cv2.INTER_LINEAR) > 0.5


def _coarse_seg(fr) -> Segmentation:
    return Segmentation({c: _coarse(fr.masks[c]) for c in SEG_CLASSES}, {c: 0.9 for c in SEG_CLASSES})


@pytest.fixture(scope="module")
def frames():
    """Renders from the approach phases where the gap is a few cells: the needle near its shadow."""
    rng = np.random.default_rng(11)
    out = []
    for k in range(6):
        state, _ = sample_approach_state(reset(sample_scenario(515000 + k)), rng, phase="close")
        out.append((state, Renderer().render(state)))
    return out


def _tip_errors(frames, redraw: bool) -> tuple[list[float], list[float]]:
    needle, shadow = [], []
    for state, fr in frames:
        seg = _coarse_seg(fr)
        if redraw:
            seg = refine(seg, fr.image)
            assert seg.mask_step_px == 1.0 and seg.refined
        f = features_from_segmentation(seg, fr.keypoints, state.target_type, image=fr.image)
        t = oracle_features(state)
        needle.append(float(np.linalg.norm(f.needle_tip_px - t.needle_tip_px)))
        if f.needle_shadow_tip_px is not None and t.needle_shadow_tip_px is not None:
            shadow.append(float(np.linalg.norm(f.needle_shadow_tip_px - t.needle_shadow_tip_px)))
    return needle, shadow


def test_tips_from_refined_masks_are_where_the_coarse_cells_cannot_say(frames) -> None:
    coarse_n, coarse_s = _tip_errors(frames, redraw=False)
    fine_n, fine_s = _tip_errors(frames, redraw=True)
    assert len(fine_s) >= len(frames) - 1  # no shadow lost by redrawing its edges
    assert np.median(fine_n) < 1.0 and np.median(fine_n) < np.median(coarse_n), (fine_n, coarse_n)
    assert np.median(fine_s) < 2.5 and np.median(fine_s) < np.median(coarse_s), (fine_s, coarse_s)


def test_refined_masks_stay_inside_the_window(frames) -> None:
    for _, fr in frames:
        seg = _coarse_seg(fr)
        fine = refine(seg, fr.image)
        labelled = np.zeros(fr.image.shape[:2], np.uint8)
        for m in fr.masks.values():
            labelled |= m.astype(np.uint8)
        labelled = cv2.dilate(labelled, np.ones((5, 5), np.uint8)).astype(bool)
        black = (fr.image.max(axis=2) < 14) & ~labelled  # beyond the rim (deep shadows are labelled)
        for c in SEG_CLASSES:
            added = fine.masks[c] & ~seg.masks[c]
            # nothing drawn beyond the window but a rim pixel or two (the rim is found to ~2 px)
            assert np.count_nonzero(added & black) < 30


def test_nothing_to_refine_and_flat_bands_change_nothing() -> None:
    img = np.full((200, 200, 3), 120, np.uint8)  # one grey: no two classes to split
    m = np.zeros((200, 200), bool)
    m[80:120, 20:180] = True
    seg = Segmentation({"needle": m, "needle_shadow": np.zeros_like(m)}, {"needle": 0.9, "needle_shadow": 0.0})
    out = refine(seg, img)
    assert np.array_equal(out.masks["needle"], m)
    assert not out.masks["needle_shadow"].any()


def test_a_sliver_of_dark_steel_edge_joined_to_the_shadow_is_no_shadow() -> None:
    """The dark edge of the steel beside a shadow reads as shadow in a 1-2 px sliver; joined to the
    shadow's end it moved that end 22 px along the needle (yolo 1457523177). The redrawn shadow is
    opened, which takes the sliver and leaves the shadow."""
    h, w = 120, 200
    bar = np.zeros((h, w), bool)
    bar[50:80, 100:190] = True
    sliver = np.zeros((h, w), bool)
    sliver[48:50, 30:100] = True  # along the needle's edge, touching the shadow's end
    darkness = np.where(bar | sliver, 220, 40).astype(np.uint8)
    coarse = cv2.dilate((bar | sliver).astype(np.uint8), np.ones((5, 5), np.uint8)).astype(bool)
    outside = np.zeros((h, w), bool)
    cfg = RefineConfig()
    plain = _redraw(coarse, darkness, cfg, outside)
    opened = _redraw(coarse, darkness, cfg, outside, open_radius_px=cfg.shadow_open_radius_px)
    assert plain[48:50, 30:95].mean() > 0.9
    assert not opened[:, 30:95].any()
    assert opened[bar].all()
