"""How well masks → features recover the ground truth: tip errors (px) and line angles (deg)."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from app.perception.extract import features_from_segmentation, line_angle_deg
from app.perception.heldout import HeldOut
from app.perception.oracle import oracle_features
from app.perception.segmentation import Segmenter


@dataclass
class StreamStats:
    """Errors of one feature stream (needle or shadow) over frames."""

    tip_err_px: list[float] = field(default_factory=list)
    angle_err_deg: list[float] = field(default_factory=list)
    truth_visible: int = 0
    found_when_visible: int = 0
    found_when_hidden: int = 0
    frames: int = 0

    def summary(self) -> dict[str, float]:
        tips, angs = np.asarray(self.tip_err_px), np.asarray(self.angle_err_deg)

        def q(a: np.ndarray, p: float) -> float:
            return float(np.percentile(a, p)) if a.size else float("nan")

        hidden = self.frames - self.truth_visible
        return {"n": float(tips.size), "tip_median_px": q(tips, 50), "tip_p95_px": q(tips, 95),
                "angle_median_deg": q(angs, 50), "angle_p95_deg": q(angs, 95),
                "recall": self.found_when_visible / max(self.truth_visible, 1),
                "false_rate": self.found_when_hidden / max(hidden, 1)}


class FeatureEvaluator:
    """Accumulates, frame by frame, the errors of ``segmenter``'s features against the oracle's."""

    def __init__(self, segmenter: Segmenter) -> None:
        self.segmenter = segmenter
        self.stats = {"needle": StreamStats(), "needle_shadow": StreamStats()}
        self.mask_iou: dict[str, list[float]] = {"needle": [], "needle_shadow": []}

    def add(self, smp: HeldOut) -> None:
        seg = self.segmenter.segment(smp.frame.image, smp.frame.masks)
        for name, ious in self.mask_iou.items():
            truth_mask = smp.frame.masks[name]
            if truth_mask.any():
                union = np.count_nonzero(truth_mask | seg.masks[name])
                ious.append(np.count_nonzero(truth_mask & seg.masks[name]) / union)
        f = features_from_segmentation(seg, smp.frame.keypoints, smp.state.target_type, image=smp.frame.image)
        truth = oracle_features(smp.state)
        for name, tip, line, tip_t, line_t in (
            ("needle", f.needle_tip_px, f.needle_line, truth.needle_tip_px, truth.needle_line),
            ("needle_shadow", f.needle_shadow_tip_px, f.needle_shadow_line, truth.needle_shadow_tip_px,
             truth.needle_shadow_line),
        ):
            st = self.stats[name]
            st.frames += 1
            if tip_t is None:
                st.found_when_hidden += tip is not None
                continue
            st.truth_visible += 1
            if tip is None:
                continue
            st.found_when_visible += 1
            st.tip_err_px.append(float(np.linalg.norm(tip - tip_t)))
            if line_t is not None and line is not None:
                st.angle_err_deg.append(line_angle_deg(line, line_t))

    def report(self) -> str:
        rows = [f"{'stream':<14} {'n':>4} {'tip med':>8} {'tip p95':>8} {'ang med':>8} {'ang p95':>8} "
                f"{'recall':>7} {'false':>6} {'mask IoU':>8}"]
        for name, st in self.stats.items():
            s = st.summary()
            iou = float(np.median(self.mask_iou[name])) if self.mask_iou[name] else float("nan")
            rows.append(f"{name:<14} {int(s['n']):>4} {s['tip_median_px']:8.2f} {s['tip_p95_px']:8.2f} "
                        f"{s['angle_median_deg']:8.2f} {s['angle_p95_deg']:8.2f} {s['recall']:7.3f} "
                        f"{s['false_rate']:6.3f} {iou:8.3f}")
        return "\n".join(rows) + "\n(tip errors px at full resolution, angles deg; recall: found when the " \
            "truth is visible; false: found when it is not; mask IoU median over frames with the class)"
