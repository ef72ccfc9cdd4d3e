"""The shipped CPU runtime exports of the YOLO weights (the coarse model and the fine pass's): chosen
by default, loaded offline, pinned to the threads asked for, and their masks the ``.pt``'s on fresh
renders."""

from __future__ import annotations

import shutil

import numpy as np
import pytest

from app.errors import UserError
from app.eval.feat_eval import mask_iou
from app.geometry.crop import fine_crop_box
from app.perception.runtime import DEFAULT_RUNTIME, RUNTIME_ENV, chosen_runtime, exported_path
from app.perception.segmentation import DEFAULT_FINE_WEIGHTS, DEFAULT_WEIGHTS, SEG_CLASSES
from app.perception.yolo_seg import FINE_CROP_PX, YoloSegmenter
from app.sim.approach import PHASES, sample_approach_state
from app.sim.render import Randomization, Renderer
from app.sim.sampling import sample_scenario
from app.sim.state import reset

HELD_OUT_SEED = 515150  # not a training scenario seed
MIN_IOU = 0.98


@pytest.mark.parametrize("weights", [DEFAULT_WEIGHTS, DEFAULT_FINE_WEIGHTS], ids=["coarse", "fine"])
def test_the_default_export_is_shipped_beside_the_weights_and_small(weights) -> None:
    path = exported_path(weights, DEFAULT_RUNTIME)
    assert path.exists(), f"{path} missing: make it with `eyels seg-runtime --export`"
    size = sum(f.stat().st_size for f in ([path] if path.is_file() else path.rglob("*")))
    assert size < 30_000_000


def test_auto_takes_the_export_where_it_lies_and_torch_where_not(tmp_path, monkeypatch) -> None:
    monkeypatch.delenv(RUNTIME_ENV, raising=False)
    assert chosen_runtime(DEFAULT_WEIGHTS) == DEFAULT_RUNTIME
    alone = tmp_path / DEFAULT_WEIGHTS.name
    shutil.copyfile(DEFAULT_WEIGHTS, alone)
    assert chosen_runtime(alone) == "torch"
    with pytest.raises(UserError, match="runtime"):
        chosen_runtime(alone, DEFAULT_RUNTIME)  # named, not exported
    with pytest.raises(UserError, match="allowed"):
        chosen_runtime(alone, "tensorrt")
    monkeypatch.setenv(RUNTIME_ENV, "torch")
    assert chosen_runtime(DEFAULT_WEIGHTS) == "torch"


@pytest.fixture(scope="module")
def both() -> tuple[YoloSegmenter, YoloSegmenter]:
    return (YoloSegmenter(DEFAULT_WEIGHTS, runtime="torch"), YoloSegmenter(DEFAULT_WEIGHTS, runtime=DEFAULT_RUNTIME))


def test_export_masks_match_the_pt_s_on_fresh_renders(both) -> None:
    pt, ex = both
    assert (pt.runtime, ex.runtime) == ("torch", DEFAULT_RUNTIME)
    renderer = Renderer(randomization=Randomization())
    rng = np.random.default_rng(11)
    compared = 0
    for k, phase in enumerate(PHASES):
        state, _ = sample_approach_state(reset(sample_scenario(HELD_OUT_SEED + k)), rng, phase=phase)
        image = renderer.render(state, rng).image
        # the models' own masks, before the redraw
        compared += _masks_agree(pt._model_masks(image), ex._model_masks(image), phase)
    assert compared >= len(PHASES)  # the needle at least, in every phase


def _masks_agree(a, b, phase: str) -> int:
    """Asserts two segmentations find the same classes, with mask IoU ≥ MIN_IOU and confidences
    within 0.02; returns how many classes were compared."""
    compared = 0
    for c in SEG_CLASSES:
        assert a.masks[c].any() == b.masks[c].any(), (phase, c)
        if a.masks[c].any():
            assert mask_iou(a.masks[c], b.masks[c]) >= MIN_IOU, (phase, c)
            assert abs(a.confidence[c] - b.confidence[c]) < 0.02, (phase, c)
            compared += 1
    return compared


def test_the_fine_export_s_masks_match_the_pt_s_on_fresh_crops() -> None:
    pt = YoloSegmenter(DEFAULT_FINE_WEIGHTS, runtime="torch")
    ex = YoloSegmenter(DEFAULT_FINE_WEIGHTS, runtime=DEFAULT_RUNTIME)
    renderer = Renderer(randomization=Randomization())
    rng = np.random.default_rng(12)
    compared = 0
    for k, phase in enumerate(PHASES):
        state, _ = sample_approach_state(reset(sample_scenario(HELD_OUT_SEED + 50 + k)), rng, phase=phase)
        frame = renderer.render(state, rng)
        kp = frame.keypoints
        if not kp["needle_tip"].visible:
            continue
        box = fine_crop_box(kp["needle_tip"].px, kp["light_tip"].px, frame.image.shape[:2], FINE_CROP_PX,
                            kp["needle_shadow_tip"].px if kp["needle_shadow_tip"].visible else None)
        crop = frame.image[box.slices]  # the fine pass's input: a 1:1 crop round the tip
        compared += _masks_agree(pt._predict(pt.model, crop, FINE_CROP_PX), ex._predict(ex.model, crop, FINE_CROP_PX),
                                 phase)
    assert compared >= len(PHASES) - 1


def test_the_export_runs_on_the_threads_asked_for(both) -> None:
    backend = both[1].model.predictor.model.backend
    if DEFAULT_RUNTIME == "onnx":
        opts = backend.session.get_session_options()
        assert opts.intra_op_num_threads == 1 and opts.inter_op_num_threads == 1
    else:
        assert int(backend.ov_compiled_model.get_property("INFERENCE_NUM_THREADS")) == 1


@pytest.mark.parametrize("weights", [DEFAULT_WEIGHTS, DEFAULT_FINE_WEIGHTS], ids=["coarse", "fine"])
def test_the_export_loads_and_predicts_offline(segment_offline, weights) -> None:
    result = segment_offline(weights, DEFAULT_RUNTIME)
    assert result == {"attempts": [], "runtime": DEFAULT_RUNTIME, "classes": list(SEG_CLASSES)}


def test_an_export_made_at_another_size_is_refused() -> None:
    with pytest.raises(UserError, match="exported at"):
        YoloSegmenter(DEFAULT_WEIGHTS, imgsz=256, runtime=DEFAULT_RUNTIME)
