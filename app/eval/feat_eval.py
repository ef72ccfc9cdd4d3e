"""How well masks → features recover the ground truth: tip errors (px) and line angles (deg).

The needle-shadow tip can be lit and in view and still not be in the image: the needle shaft
covers it (the paper's overlap case). Such frames are counted apart ("hidden"): there, saying
"not visible" is the right answer, and a tip that is reported is an inference, not a measurement.

One height cue needs no shadow tip: the point where the needle's axis meets the retina is its own
shadow, so the needle's image line and its shadow's cross there. The insertion left to that point
is read from the lines (the crossing's distance from the tip over the tip's image motion per mm of
insertion, here the true one, so that only the lines' error shows) and set against the truth.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from app.control.config import ControllerConfig
from app.eval.oracle import oracle_features
from app.geometry.shadow import ray_sphere_far
from app.perception.extract import ExtractConfig, features_from_segmentation, line_angle_deg
from app.perception.features import Features
from app.perception.segmentation import Focus, Segmenter
from app.sim.heldout import HeldOut
from app.sim.state import SimState

SAFETY_REACH_PX = ControllerConfig().sigma_app_px  # a gap read within this, the paper's safety rule backs off
NEAR_GAP_PX = 40.0  # a true tip–shadow gap this small: the last ~1.5 mm, where the retina guard acts
MIN_CROSSING_SIN = 0.3  # lines crossing at a shallower angle put their crossing anywhere


def mask_iou(a: np.ndarray, b: np.ndarray) -> float:
    """Intersection over union of two boolean masks (0 where both are empty)."""
    return np.count_nonzero(a & b) / max(np.count_nonzero(a | b), 1)


IOU_THRESHOLDS = np.round(np.arange(0.50, 0.951, 0.05), 2)  # COCO's, as Ultralytics' validator uses


def mask_ap(scored: list[tuple[float, float]], n_truth: int, iou_threshold: float) -> float:
    """Average precision of class masks, one per frame: ``scored`` holds (confidence, IoU with the
    frame's truth, 0 where it has none) of every frame with a predicted mask; ``n_truth`` frames have
    one in truth. A prediction is right when its IoU reaches ``iou_threshold``; the area under the
    precision envelope is taken at 101 recall points (as Ultralytics and COCO do). NaN: no truth."""
    if n_truth == 0:
        return float("nan")
    order = sorted(scored, key=lambda ci: -ci[0])
    hit = np.array([iou >= iou_threshold for _, iou in order], dtype=float)
    tp = np.cumsum(hit)
    recall = tp / n_truth
    precision = tp / np.arange(1, len(hit) + 1) if len(hit) else np.zeros(0)
    envelope = np.maximum.accumulate(precision[::-1])[::-1] if len(hit) else np.zeros(0)
    at = np.linspace(0.0, 1.0, 101)
    idx = np.searchsorted(recall, at, side="left")  # the first rank reaching each recall point
    return float(np.mean([envelope[i] if i < len(envelope) else 0.0 for i in idx]))


def _q(a: list[float], p: float) -> float:
    return float(np.percentile(a, p)) if a else float("nan")


@dataclass
class StreamStats:
    """Errors of one feature stream (needle or shadow) over frames."""

    tip_err_px: list[float] = field(default_factory=list)  # frames whose tip is in the image
    angle_err_deg: list[float] = field(default_factory=list)
    truth_visible: int = 0
    found_when_visible: int = 0
    found_when_absent: int = 0
    absent: int = 0  # no tip in view (or unlit, for the shadow)
    hidden: int = 0  # in view and lit, but covered by the needle
    found_when_hidden: int = 0
    hidden_err_px: list[float] = field(default_factory=list)

    def summary(self) -> dict[str, float]:
        return {"n": float(len(self.tip_err_px)), "tip_median_px": _q(self.tip_err_px, 50),
                "tip_p95_px": _q(self.tip_err_px, 95), "angle_median_deg": _q(self.angle_err_deg, 50),
                "angle_p95_deg": _q(self.angle_err_deg, 95),
                "recall": self.found_when_visible / max(self.truth_visible, 1),
                "false_rate": self.found_when_absent / max(self.absent, 1),
                "hidden": float(self.hidden), "hidden_said_so": (self.hidden - self.found_when_hidden) / max(self.hidden, 1),
                "hidden_tip_median_px": _q(self.hidden_err_px, 50)}


class FeatureEvaluator:
    """Accumulates, frame by frame, the errors of ``segmenter``'s features against the oracle's."""

    def __init__(self, segmenter: Segmenter, cfg: ExtractConfig | None = None) -> None:
        self.segmenter = segmenter
        self.cfg = cfg or ExtractConfig()  # the closed loop's settings unless told otherwise
        self.stats = {"needle": StreamStats(), "needle_shadow": StreamStats()}
        self.mask_ious: dict[str, list[float]] = {"needle": [], "needle_shadow": []}
        # Per class, the segmenter's final masks (after its redraw and any fine pass) scored at full
        # resolution: (confidence, IoU) of each frame with a predicted mask, and the frames with one in truth.
        self.scored: dict[str, list[tuple[float, float]]] = {"needle": [], "needle_shadow": []}
        self.truth_frames: dict[str, int] = {"needle": 0, "needle_shadow": 0}
        self.gap_excess_px: list[float] = []  # measured − true tip–shadow gap, true gap ≤ NEAR_GAP_PX
        self.hidden_gap_excess_px: list[float] = []  # ... with the shadow tip under the needle
        # Features.needle_shadow_maybe_hidden over the same frames, shadow tip in view / hidden
        self.flagged: dict[bool, list[bool]] = {True: [], False: []}
        # Hidden shadow tips reported unflagged and farther than the safety rule's reach: the ones
        # the paper's rules would let the needle descend on (the flag's misses that matter).
        self.hidden_unflagged_far = 0
        self.axis_meet_err_mm: list[float] = []  # insertion left to the retina: from the lines − true

    def add(self, smp: HeldOut) -> None:
        light = smp.frame.keypoints["light_tip"]  # marked by the operator: the fine pass may use it
        seg = self.segmenter.segment(smp.frame.image, smp.frame.masks, Focus(light.px if light.visible else None))
        for name, ious in self.mask_ious.items():
            truth_mask, mask = smp.frame.masks[name], seg.masks[name]
            iou = mask_iou(truth_mask, mask)
            if truth_mask.any():
                ious.append(iou)
                self.truth_frames[name] += 1
            if mask.any():
                self.scored[name].append((float(seg.confidence.get(name, 0.0)), iou))
        kps = smp.frame.keypoints
        f = features_from_segmentation(seg, kps, smp.state.target_type, cfg=self.cfg, image=smp.frame.image,
                                       gap_excess_px=self.segmenter.gap_excess_px)
        truth = oracle_features(smp.state)
        self._add_gap(f, truth, kps["needle_shadow_tip"].visible)
        self._add_axis_meet(f, smp.state)
        for name, tip, line, tip_t, line_t, in_image in (
            ("needle", f.needle_tip_px, f.needle_line, truth.needle_tip_px, truth.needle_line, True),
            ("needle_shadow", f.needle_shadow_tip_px, f.needle_shadow_line, truth.needle_shadow_tip_px,
             truth.needle_shadow_line, kps["needle_shadow_tip"].visible),
        ):
            st = self.stats[name]
            if tip_t is None:
                st.absent += 1
                st.found_when_absent += tip is not None
                continue
            if not in_image:
                st.hidden += 1
                if tip is not None:
                    st.found_when_hidden += 1
                    st.hidden_err_px.append(float(np.linalg.norm(tip - tip_t)))
                continue
            st.truth_visible += 1
            if tip is None:
                continue
            st.found_when_visible += 1
            st.tip_err_px.append(float(np.linalg.norm(tip - tip_t)))
            if line_t is not None and line is not None:
                st.angle_err_deg.append(line_angle_deg(line, line_t))

    def _add_gap(self, f: Features, truth: Features, shadow_in_image: bool) -> None:
        """How much longer than the truth the gap reads near the retina: what the retina guard must
        allow for. Shadow tips hidden under the needle are kept apart: a tip reported there is inferred."""
        tips = (f.needle_tip_px, f.needle_shadow_tip_px, truth.needle_tip_px, truth.needle_shadow_tip_px)
        if any(t is None for t in tips):
            return
        true_px = float(np.linalg.norm(tips[2] - tips[3]))
        if true_px <= NEAR_GAP_PX:
            read_px = float(np.linalg.norm(tips[0] - tips[1]))
            (self.gap_excess_px if shadow_in_image else self.hidden_gap_excess_px).append(read_px - true_px)
            self.flagged[shadow_in_image].append(f.needle_shadow_maybe_hidden)
            if not shadow_in_image and not f.needle_shadow_maybe_hidden:
                self.hidden_unflagged_far += read_px > SAFETY_REACH_PX

    def _add_axis_meet(self, f: Features, state: SimState) -> None:
        """The insertion left until the needle's axis meets the retina, read from where its line and
        its shadow's cross (:data:`MIN_CROSSING_SIN` or steeper), against the truth."""
        if f.needle_tip_px is None or f.needle_line is None or f.needle_shadow_line is None:
            return
        crossing_px, sin = f.needle_line.intersect(f.needle_shadow_line)
        if crossing_px is None or abs(sin) < MIN_CROSSING_SIN:
            return
        tip_mm, axis = state.needle_tip_mm, state.needle.axis()
        left_mm = float(ray_sphere_far(tip_mm, axis, state.scene.eye_radius_mm))
        (tip_px, ahead_px), _ = state.scene.camera.project(np.stack([tip_mm, tip_mm + axis]))
        px_per_mm = float(np.linalg.norm(ahead_px - tip_px))
        read_mm = float(np.dot(crossing_px - f.needle_tip_px, f.needle_line.direction)) / px_per_mm
        self.axis_meet_err_mm.append(read_mm - left_mm)

    def mask_map(self) -> dict[str, dict[str, float]]:
        """``{class: {"mAP50", "mAP50-95"}}`` of the final masks at full resolution (:func:`mask_ap`)."""
        out = {}
        for name, scored in self.scored.items():
            aps = [mask_ap(scored, self.truth_frames[name], t) for t in IOU_THRESHOLDS]
            out[name] = {"mAP50": aps[0], "mAP50-95": float(np.mean(aps))}
        return out

    @staticmethod
    def gap_summary(a: list[float]) -> dict[str, float]:
        return {"n": float(len(a)), "median_px": _q(a, 50), "p95_px": _q(a, 95), "p99_px": _q(a, 99),
                "max_px": max(a) if a else float("nan")}

    def report(self) -> str:
        rows = [f"{'stream':<14} {'n':>4} {'tip med':>8} {'tip p95':>8} {'ang med':>8} {'ang p95':>8} "
                f"{'recall':>7} {'false':>6} {'mask IoU':>8} | {'hidden':>6} {'said so':>7} {'tip med':>8}"]
        for name, st in self.stats.items():
            s = st.summary()
            iou = float(np.median(self.mask_ious[name])) if self.mask_ious[name] else float("nan")
            hidden = (f"{st.hidden:>6} {s['hidden_said_so']:7.3f} {s['hidden_tip_median_px']:8.2f}" if st.hidden
                      else f"{0:>6} {'-':>7} {'-':>8}")
            rows.append(f"{name:<14} {int(s['n']):>4} {s['tip_median_px']:8.2f} {s['tip_p95_px']:8.2f} "
                        f"{s['angle_median_deg']:8.2f} {s['angle_p95_deg']:8.2f} {s['recall']:7.3f} "
                        f"{s['false_rate']:6.3f} {iou:8.3f} | {hidden}")
        for what, a, flags in (("in view", self.gap_excess_px, self.flagged[True]),
                               ("hidden", self.hidden_gap_excess_px, self.flagged[False])):
            g = self.gap_summary(a)
            share = f"{np.mean(flags):.3f}" if flags else "-"
            far = (f"; unflagged and read beyond σ_app ({SAFETY_REACH_PX:.0f} px) {self.hidden_unflagged_far}"
                   if what == "hidden" else "")
            rows.append(f"gap excess, shadow tip {what} (measured − true, true gap ≤ {NEAR_GAP_PX:.0f} px): "
                        f"n {int(g['n'])}, median {g['median_px']:.2f}, p95 {g['p95_px']:.2f}, "
                        f"p99 {g['p99_px']:.2f}, max {g['max_px']:.2f} px; flagged 'may be under the needle' {share}{far}")
        maps = self.mask_map()
        rows.append("final masks at full resolution (one per class and frame, as the controller gets them): mask "
                    + "; ".join(f"{n} mAP50 {m['mAP50']:.3f}, mAP50-95 {m['mAP50-95']:.3f}" for n, m in maps.items()))
        e = self.axis_meet_err_mm
        if e:
            rows.append(f"insertion left to the retina from the lines' crossing (read − true, |sin| ≥ {MIN_CROSSING_SIN:g}): "
                        f"n {len(e)}, median {_q(e, 50):+.3f}, p5 {_q(e, 5):+.3f}, p95 {_q(e, 95):+.3f} mm; "
                        f"|error| p95 {_q([abs(v) for v in e], 95):.3f} mm")
        return "\n".join(rows) + (
            "\n(tip errors px at full resolution, angles deg, over frames whose tip is in the image; recall: found"
            " when it is; false: found when there is no tip in view; mask IoU median over frames with the class;"
            "\n hidden: shadow tips lit and in view but covered by the needle, where 'not visible' is right — said so:"
            " the share reported so, tip med: error of those reported anyway)")
