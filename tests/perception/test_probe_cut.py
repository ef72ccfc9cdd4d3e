"""The light probe's glowing end taken out of a YOLO needle mask (app.perception.past_probe).

A model trained on needle masks takes in the glow and the probe's lit stub with a needle tip beside
them, and the tip is then read in the glow. The cut is tested on renders with a mask built to make
that mistake (the true needle plus the glow), so it does not depend on the weights, and with the
shipped weights on held-out frames where they made it.
"""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from app.perception.extract import features_from_segmentation
from app.perception.past_probe import cut_probe_from_needle
from app.perception.segmentation import Segmentation, make_segmenter
from app.sim.render import MicroscopeFrame
from tests.perception.test_classical import heldout_render, overlap_render

GLOW_RADIUS_PX = 20  # the model's blob swells this far around the light tip,
LIT_STUB_PX = 120  # and takes in the probe's shaft this far from it (the glow lights it grey)


def _tip_error_px(seg: Segmentation, frame: MicroscopeFrame, target_type: str) -> float:
    f = features_from_segmentation(seg, frame.keypoints, target_type, image=frame.image)
    assert f.needle_tip_px is not None, "needle not found"
    return float(np.linalg.norm(f.needle_tip_px - frame.keypoints["needle_tip"].px))


def _with_glow(frame: MicroscopeFrame) -> Segmentation:
    """The true masks, the needle's grown into the glow and the probe's lit stub (the model's mistake)."""
    light = tuple(int(round(v)) for v in frame.keypoints["light_tip"].px)
    glow = np.zeros(frame.masks["needle"].shape, np.uint8)
    cv2.circle(glow, light, GLOW_RADIUS_PX, 1, -1)
    stub = np.zeros_like(glow)
    cv2.circle(stub, light, LIT_STUB_PX, 1, -1)
    needle = frame.masks["needle"] | (glow > 0) | (frame.masks["light_probe"] & (stub > 0))
    masks = {"needle": needle, "needle_shadow": frame.masks["needle_shadow"].copy()}
    return Segmentation(masks, {"needle": 0.9, "needle_shadow": 0.9}, mask_step_px=1.0, refined=True)


@pytest.mark.parametrize("seed", [0, 1, 2, 5, 7])
def test_glow_taken_in_by_the_needle_mask_is_cut_out(seed: int) -> None:
    state, frame = overlap_render(seed)
    seg = _with_glow(frame)
    assert _tip_error_px(seg, frame, state.target_type) > 40.0  # the mistake moves the tip
    out = cut_probe_from_needle(seg, frame.image)
    # (seed 0: the glow lies over the tip, which is then guessed under it: 8.0 px off)
    assert _tip_error_px(out, frame, state.target_type) < 10.0
    yy, xx = np.mgrid[: frame.image.shape[0], : frame.image.shape[1]]
    lx, ly = frame.keypoints["light_tip"].px
    r = np.hypot(xx - lx, yy - ly)
    truth = frame.masks["needle"]
    # What the mistake took in (and is no needle) is gone, all but its edge and the bar carried under the glow.
    assert np.count_nonzero(out.masks["needle"] & ~truth) < 0.25 * np.count_nonzero(seg.masks["needle"] & ~truth)
    # Far from the probe's end the model's own edges are kept, pixel for pixel.
    assert np.array_equal(out.masks["needle"][r > 200], seg.masks["needle"][r > 200])
    assert out.masks["needle_shadow"] is seg.masks["needle_shadow"]


def test_a_needle_far_from_the_glow_is_left_alone() -> None:
    state, frame = heldout_render(3736078279)  # 'far' phase: the needle tip ~170 px from the light
    seg = Segmentation({k: frame.masks[k].copy() for k in ("needle", "needle_shadow")},
                       {"needle": 0.9, "needle_shadow": 0.9}, mask_step_px=1.0, refined=True)
    assert cut_probe_from_needle(seg, frame.image) is seg


@pytest.mark.parametrize("scenario_seed", [
    921156723,  # the tip 34 px from the light: read 78 px into the glow before the cut
    3734005469,  # the probe's shaft over the needle, the glow on it: tip read 134 px off before
])
def test_shipped_weights_read_the_tip_beside_the_glow(scenario_seed: int) -> None:
    state, frame = heldout_render(scenario_seed)
    seg = make_segmenter("yolo").segment(frame.image)
    assert _tip_error_px(seg, frame, state.target_type) < 10.0
