"""The two-stage YOLO segmenter's mechanics, with real models: the shipped coarse weights stand in
for the fine model where no fine weights are shipped (the mechanics do not depend on which)."""

from __future__ import annotations

import numpy as np
import pytest

from app.errors import UserError
from app.geometry.crop import FINE_TIP_MARGIN_PX, CropBox, fine_crop_box, holds_as_much, paste
from app.perception import segmentation
from app.perception.extract import extract_needle_and_shadow
from app.perception.memo import MemoSegmenter
from app.perception.segmentation import DEFAULT_WEIGHTS, Focus, fine_weights, make_segmenter
from app.perception.yolo_seg import FINE_CROP_PX, YoloSegmenter, continues_at_edge
from app.sim.approach import sample_approach_state
from app.sim.render import Renderer
from app.sim.sampling import sample_scenario
from app.sim.state import reset

SEED = 424245  # not a training scenario seed


def _two_stage(**kw) -> YoloSegmenter:
    fine = segmentation.DEFAULT_FINE_WEIGHTS
    return YoloSegmenter(DEFAULT_WEIGHTS, fine_weights=fine if fine.is_file() else DEFAULT_WEIGHTS, **kw)


@pytest.fixture(scope="module")
def two() -> YoloSegmenter:
    """The fine pass in turn: after the coarse pass where that must look."""
    return _two_stage(fine_beside=False)


@pytest.fixture(scope="module")
def beside() -> YoloSegmenter:
    return _two_stage()


def _model_inputs(monkeypatch) -> list[tuple[int, int]]:
    """The input shape of every model call from now on."""
    inputs: list[tuple[int, int]] = []
    predict = YoloSegmenter._predict

    def counted(self, model, image, imgsz, out_hw=None):
        inputs.append(image.shape[:2])
        return predict(self, model, image, imgsz, out_hw)

    monkeypatch.setattr(YoloSegmenter, "_predict", counted)
    return inputs


@pytest.fixture(scope="module")
def frame():
    state, _ = sample_approach_state(reset(sample_scenario(SEED)), np.random.default_rng(3), phase="close")
    return Renderer().render(state)


def test_fine_masks_replace_the_coarse_ones_inside_the_crop_exactly(two, frame) -> None:
    light = frame.keypoints["light_tip"].px
    raw = two._two_stage_masks(frame.image, Focus(light))
    box = two.last_crop
    assert raw is not None and box is not None and not two.coarse_skipped
    coarse = two._model_masks(frame.image)
    fine = two._predict(two.fine, frame.image[box.slices], FINE_CROP_PX)
    assert np.array_equal(raw.masks["needle"], paste(coarse.masks["needle"], fine.masks["needle"], box))
    shadow = coarse.masks["needle_shadow"]  # the fine pass's where it goes on from the coarse one at the edge
    if continues_at_edge(shadow, fine.masks["needle_shadow"], box):
        shadow = paste(shadow, fine.masks["needle_shadow"], box)
    assert np.array_equal(raw.masks["needle_shadow"], shadow)
    # the crop was placed on the needle tip the coarse masks gave, near the true one
    assert box.contains(frame.keypoints["needle_tip"].px, FINE_TIP_MARGIN_PX - 16)
    out = two.segment(frame.image, focus=Focus(light))
    assert out.refined and out.masks["needle"].shape == frame.image.shape[:2]


def test_a_good_track_skips_the_coarse_pass(two, frame) -> None:
    kp = frame.keypoints
    tracked = Focus(kp["light_tip"].px, kp["needle_tip"].px, shadow_tip_px=kp["needle_shadow_tip"].px)
    raw = two._two_stage_masks(frame.image, tracked)
    box = two.last_crop
    assert two.coarse_skipped and raw.masks["needle"][box.slices].any()
    outside = np.ones(frame.image.shape[:2], bool)
    outside[box.slices] = False
    assert not any(raw.masks[c][outside].any() for c in raw.masks)  # no coarse pass: nothing outside


def test_without_a_tracked_shadow_tip_in_the_crop_the_coarse_pass_looks(two, frame) -> None:
    kp = frame.keypoints
    light, tip, shadow = kp["light_tip"].px, kp["needle_tip"].px, kp["needle_shadow_tip"].px
    two._two_stage_masks(frame.image, Focus(light, tip))  # the shadow could be beyond the crop
    assert not two.coarse_skipped
    beyond = tip + 3.0 * FINE_CROP_PX * (shadow - tip) / np.linalg.norm(shadow - tip)  # out of any crop
    two._two_stage_masks(frame.image, Focus(light, tip, shadow_tip_px=beyond))
    assert not two.coarse_skipped


def test_a_crop_that_cannot_hold_the_tracked_shadow_is_not_segmented_before_the_coarse_pass(two, frame,
                                                                                            monkeypatch) -> None:
    kp = frame.keypoints
    light, tip = kp["light_tip"].px, kp["needle_tip"].px
    inputs = _model_inputs(monkeypatch)
    untracked = two._two_stage_masks(frame.image, Focus(light, tip))
    assert len(inputs) == 2  # the coarse pass, then the fine one on the crop it places: not three
    inputs.clear()
    placed = two._two_stage_masks(frame.image, Focus(light))  # no track at all: the same two passes
    assert len(inputs) == 2
    assert all(np.array_equal(untracked.masks[c], placed.masks[c]) for c in placed.masks)
    inputs.clear()
    two._two_stage_masks(frame.image, Focus(light, tip, shadow_tip_px=kp["needle_shadow_tip"].px))
    assert two.coarse_skipped and inputs == [(FINE_CROP_PX, FINE_CROP_PX)]  # a holding track: the fine pass only


def test_a_lost_track_falls_back_to_the_coarse_pass(two, frame) -> None:
    kp = frame.keypoints
    tip = kp["needle_tip"].px
    far_off = np.array([60.0 if tip[0] > 512 else 960.0, 60.0 if tip[1] > 512 else 960.0])  # no needle there
    raw = two._two_stage_masks(frame.image, Focus(kp["light_tip"].px, far_off))
    assert not two.coarse_skipped
    again = two._two_stage_masks(frame.image, Focus(kp["light_tip"].px))  # placed by the coarse pass
    assert all(np.array_equal(raw.masks[c], again.masks[c]) for c in raw.masks)


def test_a_frame_without_a_needle_takes_one_coarse_pass(two, frame, monkeypatch) -> None:
    inputs = _model_inputs(monkeypatch)
    blank = np.zeros_like(frame.image)
    out = two.segment(blank, focus=Focus(frame.keypoints["light_tip"].px))
    assert inputs == [(two.imgsz, two.imgsz)]  # the coarse pass, once: nothing to place a crop on
    assert two.last_crop is None and not out.masks["needle"].any()


def test_no_focus_is_single_stage(two, frame) -> None:
    single = YoloSegmenter(DEFAULT_WEIGHTS)
    a, b = two.segment(frame.image), single.segment(frame.image)
    assert two.last_crop is None and not single.two_stage
    assert all(np.array_equal(a.masks[c], b.masks[c]) for c in a.masks)


def test_memo_keys_on_the_focus_too(two, frame) -> None:
    memo = MemoSegmenter(two)
    kp = frame.keypoints
    memo.segment(frame.image, focus=Focus(kp["light_tip"].px))
    memo.segment(frame.image, focus=Focus(kp["light_tip"].px))
    assert memo.reused
    memo.segment(frame.image, focus=Focus(kp["light_tip"].px, kp["needle_tip"].px))
    assert not memo.reused


def test_fine_weights_are_optional(tmp_path, monkeypatch) -> None:
    monkeypatch.delenv(segmentation.FINE_ENV, raising=False)
    monkeypatch.setattr(segmentation, "DEFAULT_FINE_WEIGHTS", tmp_path / "absent.pt")
    assert fine_weights() is None  # nothing shipped: single stage, as before
    assert segmentation.make_segmenter("yolo").two_stage is False
    monkeypatch.setenv(segmentation.FINE_ENV, "off")
    assert fine_weights() is None and fine_weights(DEFAULT_WEIGHTS) == DEFAULT_WEIGHTS
    monkeypatch.setenv(segmentation.FINE_ENV, str(tmp_path / "nope.pt"))
    with pytest.raises(UserError, match="fine weights"):
        fine_weights()


def test_a_fine_shadow_that_stops_short_of_the_crops_edge_is_not_pasted() -> None:
    from app.geometry.crop import CropBox

    box = CropBox(100, 100, 64)
    coarse = np.zeros((300, 300), bool)
    coarse[120:140, 40:200] = True  # a shadow running into the crop from the left and on through it
    fine = np.zeros((64, 64), bool)
    fine[20:40, 0:64] = True  # the fine pass goes on with it at both edges
    assert continues_at_edge(coarse, fine, box)
    fine[:, :] = False
    fine[20:40, 30:64] = True  # meets it at the right edge only: half of the crossing pixels
    assert continues_at_edge(coarse, fine, box)
    fine[:, :] = False
    fine[20:40, 30:50] = True  # sees it in the middle only: pasted, the shadow would end at the edge
    assert not continues_at_edge(coarse, fine, box)
    assert continues_at_edge(np.zeros((300, 300), bool), fine, box)  # nothing crosses: the fine pass's own


def test_beside_the_coarse_pass_the_tracked_crop_is_segmented_and_kept_where_it_holds_as_much(beside, frame,
                                                                                              monkeypatch) -> None:
    kp = frame.keypoints
    light, tip, hw = kp["light_tip"].px, kp["needle_tip"].px, frame.image.shape[:2]
    needle, _ = extract_needle_and_shadow(beside._model_masks(frame.image), None, light_tip_px=light, image=frame.image)
    tracked = Focus(light, tip, needle.line.direction)  # no shadow tracked: the coarse pass must look
    inputs = _model_inputs(monkeypatch)
    raw = beside._two_stage_masks(frame.image, tracked)
    assert not beside.coarse_skipped and len(inputs) == 2  # the crop's pass beside the coarse one: no third
    assert beside.last_crop == fine_crop_box(tip, light, hw, FINE_CROP_PX, needle_dir=needle.line.direction)
    assert raw.masks["needle"][beside.last_crop.slices].any()
    # A track that has lost the needle: its crop does not hold the tip, so the fine pass runs again on
    # the crop the coarse masks place, and the masks are those of no track at all.
    far_off = np.array([60.0 if tip[0] > 512 else 960.0, 60.0 if tip[1] > 512 else 960.0])
    inputs.clear()
    lost = beside._two_stage_masks(frame.image, Focus(light, far_off))
    assert len(inputs) == 3
    placed = beside._two_stage_masks(frame.image, Focus(light))
    assert all(np.array_equal(lost.masks[c], placed.masks[c]) for c in placed.masks)


def test_holds_as_much() -> None:
    placed = CropBox(100, 100, 320)
    tip, down = np.array([300.0, 300.0]), np.array([0.0, 1.0])  # the shaft behind the tip: up to y = 204
    shadow = np.array([350.0, 380.0])
    assert holds_as_much(placed, placed, tip, down, shadow)
    assert holds_as_much(CropBox(110, 90, 320), placed, tip, down, shadow)
    assert not holds_as_much(CropBox(270, 100, 320), placed, tip, down, shadow)  # the tip 30 px in: short of the margin
    assert not holds_as_much(CropBox(100, 210, 320), placed, tip, down, shadow)  # the shaft's far end is out
    assert not holds_as_much(CropBox(90, 100, 320), placed, tip, down, np.array([395.0, 380.0]))  # the shadow's cap
    far = np.array([300.0, 900.0])  # a shadow tip the placed crop does not hold either asks for nothing
    assert holds_as_much(CropBox(90, 100, 320), placed, tip, down, far)


def test_fine_beside_is_the_default(monkeypatch) -> None:
    monkeypatch.delenv(segmentation.FINE_BESIDE_ENV, raising=False)
    assert segmentation.fine_beside() is True
    assert make_segmenter("yolo").fine_beside
    monkeypatch.setenv(segmentation.FINE_BESIDE_ENV, "off")
    assert segmentation.fine_beside() is False
    assert not make_segmenter("yolo").fine_beside
    monkeypatch.setenv(segmentation.FINE_BESIDE_ENV, "yes")
    with pytest.raises(UserError, match="EYELS_SEG_FINE_BESIDE.*allowed: on, off"):
        segmentation.fine_beside()
