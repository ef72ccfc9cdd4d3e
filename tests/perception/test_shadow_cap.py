"""Masks → features on real renders with ground-truth masks: the accuracy feat-eval reports, small."""

from __future__ import annotations

import numpy as np

from app.perception.feat_eval import FeatureEvaluator
from app.perception.heldout import heldout_frames
from app.perception.segmentation import OracleSegmenter, Segmentation


class _Coarse(OracleSegmenter):
    """The same masks, declared of unknown resolution: no cap fit, the offset rule instead."""

    def segment(self, image, truth=None) -> Segmentation:
        s = super().segment(image, truth)
        return Segmentation(s.masks, s.confidence)


def test_tips_and_lines_from_oracle_masks() -> None:
    fine, coarse = FeatureEvaluator(OracleSegmenter()), FeatureEvaluator(_Coarse())
    for smp in heldout_frames(120, 4242):
        fine.add(smp)
        coarse.add(smp)
    needle, shadow = fine.stats["needle"].summary(), fine.stats["needle_shadow"].summary()
    assert needle["tip_median_px"] < 1.0 and needle["angle_median_deg"] < 0.3
    assert shadow["n"] >= 20 and shadow["recall"] > 0.85
    assert shadow["tip_median_px"] <= 3.0 and shadow["angle_median_deg"] <= 1.0
    # The end-cap ellipse beats a fixed offset back from the shadow's end.
    assert shadow["tip_median_px"] < coarse.stats["needle_shadow"].summary()["tip_median_px"]
    # Tips covered by the needle are counted apart, not mixed into the errors above.
    st = fine.stats["needle_shadow"]
    assert st.hidden > 0 and st.truth_visible + st.hidden + st.absent == 120
    assert np.isfinite(shadow["tip_p95_px"])
