"""The shipped YOLO weights: loaded and run strictly offline, and they find the needle in a fresh render."""

from __future__ import annotations

import numpy as np

from app.eval.feat_eval import mask_iou
from app.perception.segmentation import DEFAULT_WEIGHTS, make_segmenter
from app.sim.approach import sample_approach_state
from app.sim.render import Renderer
from app.sim.sampling import sample_scenario
from app.sim.state import reset

HELD_OUT_SEED = 424242  # not a training scenario seed (those derive from dataset seed 1)


def test_weights_are_shipped() -> None:
    assert DEFAULT_WEIGHTS.is_file(), f"{DEFAULT_WEIGHTS} missing: train with `eyels train-seg`"
    assert DEFAULT_WEIGHTS.stat().st_size < 20_000_000  # a few MB, fit for git


def test_nothing_is_fetched_while_loading_and_predicting(segment_offline) -> None:
    result = segment_offline(DEFAULT_WEIGHTS)
    assert result["attempts"] == []
    assert result["classes"] == ["needle", "needle_shadow"]


def test_shipped_weights_find_the_needle_in_a_fresh_render() -> None:
    seg = make_segmenter("yolo")
    assert seg.name == "yolo"
    rng = np.random.default_rng(7)
    found = 0
    for k in range(3):
        state, _ = sample_approach_state(reset(sample_scenario(HELD_OUT_SEED + k)), rng, phase="close")
        frame = Renderer().render(state)
        out = seg.segment(frame.image)
        found += out.confidence["needle"] > 0.25 and mask_iou(out.masks["needle"], frame.masks["needle"]) > 0.5
    assert found >= 2


def _model_alone(seg, image: np.ndarray):
    """The segmentation with no needle fallback."""
    fallbacks, seg.needle_fallbacks = seg.needle_fallbacks, ()
    try:
        return seg.segment(image)
    finally:
        seg.needle_fallbacks = fallbacks


def test_a_needle_the_model_misses_is_asked_of_the_thresholds() -> None:
    """Scenario 483628757 starts with a stub seen end-on at the window's rim: the model finds no
    needle pixel (the episode was lost from its first frame); the grey-steel thresholds do."""
    seg = make_segmenter("yolo")
    frame = Renderer().render(reset(sample_scenario(483628757)))
    truth = frame.masks["needle"]
    alone = _model_alone(seg, frame.image)
    assert not alone.masks["needle"].any()
    helped = seg.segment(frame.image)
    assert helped.confidence["needle"] > 0.25 and mask_iou(helped.masks["needle"], truth) > 0.8
    assert np.array_equal(helped.masks["needle_shadow"], alone.masks["needle_shadow"])  # the model's


def test_a_needle_the_model_sees_is_the_model_s() -> None:
    seg = make_segmenter("yolo")
    state, _ = sample_approach_state(reset(sample_scenario(HELD_OUT_SEED)), np.random.default_rng(7), phase="close")
    image = Renderer().render(state).image
    with_fallback = seg.segment(image)
    alone = _model_alone(seg, image)
    assert alone.masks["needle"].any()
    assert all(np.array_equal(with_fallback.masks[c], alone.masks[c]) for c in alone.masks)


def test_a_ring_shaped_stub_is_asked_of_looser_thresholds() -> None:
    """Scenario 281451238 starts with a stub seen end-on at the rim, a grey ring round the dark
    bore 1.6 times as long as wide: the model and the bar-shaped thresholds find nothing; a
    stubbier blob is taken, and the needle's shape rules take it as the shaft entering the view."""
    from app.perception.extract import frame_features

    seg = make_segmenter("yolo")
    state = reset(sample_scenario(281451238))
    frame = Renderer().render(state)
    assert not seg.needle_fallbacks[0].segment(frame.image).masks["needle"].any()
    out = seg.segment(frame.image)
    assert mask_iou(out.masks["needle"], frame.masks["needle"]) > 0.6
    _, f = frame_features(out, frame.keypoints, state.target_type, None, image=frame.image)
    assert f.needle_visible and np.hypot(*(f.needle_tip_px - frame.keypoints["needle_tip"].px)) < 20.0
