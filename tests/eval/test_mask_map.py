"""Full-resolution mask AP of the segmenter's final masks (the figure `eyels seg-eval` prints)."""

import numpy as np
import pytest

from app.eval.feat_eval import FeatureEvaluator, mask_ap
from app.perception.segmentation import OracleSegmenter, make_segmenter
from app.sim.heldout import heldout_frames


def test_mask_ap_of_a_ranked_mix_of_hits_and_misses() -> None:
    scored = [(0.9, 0.8), (0.8, 0.3), (0.7, 0.9)]  # a hit, a miss, a hit, by confidence
    # recall 0.5 at precision 1, then 1.0 at precision 2/3: 51 and 50 of the 101 recall points
    assert mask_ap(scored, 2, 0.5) == pytest.approx((51 * 1.0 + 50 * 2 / 3) / 101)
    assert mask_ap(scored, 2, 0.85) == pytest.approx(51 * (1 / 3) / 101)  # one hit, ranked third
    assert mask_ap([], 3, 0.5) == 0.0
    assert np.isnan(mask_ap([(0.9, 0.0)], 0, 0.5))


def test_a_truth_missed_lowers_the_ap_and_a_false_mask_ranked_first_too() -> None:
    assert mask_ap([(0.9, 0.9)], 2, 0.5) == pytest.approx(51 / 101)
    assert mask_ap([(0.95, 0.0), (0.9, 0.9)], 1, 0.5) == pytest.approx(0.5)


def test_the_truth_scores_one_and_the_shipped_model_less_on_fresh_renders() -> None:
    frames = list(heldout_frames(6, 7301))
    truth, yolo = FeatureEvaluator(OracleSegmenter()), FeatureEvaluator(make_segmenter("yolo", fine="off"))
    for h in frames:
        truth.add(h)
        yolo.add(h)
    for name, m in truth.mask_map().items():
        if truth.truth_frames[name]:
            assert m["mAP50"] == pytest.approx(1.0) and m["mAP50-95"] == pytest.approx(1.0), name
    got = yolo.mask_map()["needle"]
    assert 0.0 < got["mAP50-95"] < got["mAP50"] <= 1.0
    assert "final masks at full resolution" in yolo.report()
