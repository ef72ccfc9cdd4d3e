"""Masks → features on real renders with ground-truth masks: the accuracy feat-eval reports, small."""

from __future__ import annotations

import numpy as np
import pytest

from app.errors import UserError
from app.eval.feat_eval import FeatureEvaluator
from app.perception import extract
from app.perception.classical import ClassicalSegmenter
from app.perception.segmentation import OracleSegmenter, Segmentation
from app.sim.heldout import heldout_frames


class _Coarse(OracleSegmenter):
    """The same masks, declared of unknown resolution: no cap fit, the offset rule instead."""

    def segment(self, image, truth=None, focus=None) -> Segmentation:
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


@pytest.fixture(scope="module")
def near_frames():
    """150 held-out renders with the needle placed just above the retina (rendered once per module)."""
    return list(heldout_frames(150, 4243, phase="near_shadow"))


def test_gap_excess_near_the_retina_is_measured_and_covered(near_frames) -> None:
    # The retina guard and eyels+ go by a segmenter's declared gap excess; it must cover what the
    # segmenter really does near the retina (most of the time: the figure is a p95).
    frames = near_frames
    assert sum(smp.phase == "near_shadow" for smp in frames) >= 140
    oracle, classical = FeatureEvaluator(OracleSegmenter()), FeatureEvaluator(ClassicalSegmenter())
    for smp in frames:
        oracle.add(smp)
        classical.add(smp)
    truth = oracle.gap_summary(oracle.gap_excess_px)
    assert truth["n"] >= 30 and abs(truth["median_px"]) < 1.5
    seen = classical.gap_summary(classical.gap_excess_px)
    for evaluator, declared in ((oracle, OracleSegmenter.gap_excess_px), (classical, ClassicalSegmenter.gap_excess_px)):
        assert np.percentile(evaluator.gap_excess_px, 90) <= declared
    assert seen["n"] >= 30
    # Where the needle's line and its shadow's cross, its axis meets the retina: with true masks the
    # insertion left to it reads to a few tenths of a mm (the shadow's line, fitted to a mask cut
    # short near the tip, sets the spread: 0.13 mm median, 0.49 mm p90 here).
    err = np.abs(oracle.axis_meet_err_mm)
    assert len(err) >= 30 and np.median(err) < 0.25
    assert "lines' crossing" in oracle.report()


def test_the_axis_clears_tips_in_view_not_hidden_ones(near_frames, monkeypatch) -> None:
    """Where the shadow's axis crosses the light ray and its end agree beyond the needle's cover, the
    tip is in view: with true masks near the retina that clears tips in view the gap alone flags,
    and no hidden one."""
    frames = near_frames
    with_axis = FeatureEvaluator(OracleSegmenter())
    for smp in frames:
        with_axis.add(smp)
    monkeypatch.setattr(extract, "tip_clear_of_cover", lambda *a: False)
    gap_alone = FeatureEvaluator(OracleSegmenter())
    for smp in frames:
        gap_alone.add(smp)
    assert sum(with_axis.flagged[True]) < sum(gap_alone.flagged[True])
    assert sum(with_axis.flagged[False]) == sum(gap_alone.flagged[False]) > 0.9 * len(gap_alone.flagged[False])


def test_unknown_phase_is_refused() -> None:
    with pytest.raises(UserError, match="--phase"):
        next(heldout_frames(1, 0, phase="sideways"))
