"""A segmentation (+ the operator-marked static points) → one frame's :class:`Features`.

The target, its shadow and the light tip are static points an operator marks in the image (as in
the paper), so they come from the frame's key points; the needle and its shadow come only from
the masks.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, replace

import cv2
import numpy as np

from app.perception.blobs import disc
from app.perception.candidates import Candidate, ChoiceConfig, angle_deg, choose_needle
from app.perception.features import Features, Line2D
from app.perception.lit import tip_light_share
from app.perception.marks import Mark
from app.perception.mask_features import (
    MaskFeature,
    ShapeLimits,
    blobs,
    feature_from_contour,
    largest_blob,
    through_pivot,
)
from app.perception.segmentation import Segmentation
from app.perception.shadow_end import light_beyond_end
from app.perception.target_rim import apart_from_target_rim
from app.perception.target_shadow import apart_from_target_shadow
from app.perception.window import depth_in_hull_px, rim_span_share, window_hull

# The shadow's axis crosses the light ray at no shallower angle than this (sine) to place the tip
# there: nearer parallel, a px of error across the axis moves the crossing by more than two.
MIN_AXIS_SIN = 0.5
# A shadow tip read by both its end and the axis crossing, the two within AXIS_AGREE_PX of each other
# and both AXIS_CLEAR_PX or more beyond the needle's cover, is in view: no tip lies under the needle
# (`eyels feat-eval --phase near_shadow`: YOLO's hidden tips never read so; see tip_clear_of_cover).
AXIS_AGREE_PX = 8.0
AXIS_CLEAR_PX = 3.0


@dataclass(frozen=True)
class ExtractConfig:
    min_confidence: float = 0.25  # detections below this are treated as not seen (= YOLO predict conf)
    needle_limits: ShapeLimits = ShapeLimits(min_area_px=150.0, min_elongation=2.0, min_length_px=25.0)
    # A needle just inside the window: the rim cuts its shaft, so a short stub shows (yolo seeds
    # 839848226, 1927500810: stubs 1.4-2.0 times as long as wide, lost in their first frames).
    rim_stub_limits: ShapeLimits = ShapeLimits(min_area_px=150.0, min_elongation=1.0, min_length_px=25.0)
    # Long enough that the dark bore at the needle's open end is not taken for a shadow.
    shadow_limits: ShapeLimits = ShapeLimits(min_area_px=1200.0, min_elongation=1.5, min_length_px=70.0)
    shadow_tip_window_px: float = 120.0  # first pass; then shadow_window_widths × its width
    # Stretches behind the shadow tip, in shadow widths, for its tip and for its direction.
    shadow_window_widths: tuple[float, float] | None = (3.0, 1.5)
    needle_tip_window_px: float = 200.0
    touch_px: int = 3  # shadow contour points this close to the needle are its occlusion edge
    needle_end_offset: float = 0.95  # half-widths from the needle blob's end back to its axis tip
    shadow_end_offset: float = 0.8  # the same for the shadow (measured on oracle masks)
    # The shadow tip: the centre of the ellipse through its end cap, on full-resolution masks only
    # (a coarse mask's staircase makes that fit worse than the offset rule: measured on YOLO's).
    shadow_cap_fit: bool = True
    # Where the cap is looked for: a shadow end less occluded than this must show it to be the tip.
    cut_end_share: float = 0.3
    shadow_pull_per_step: float = 2.0  # coarse masks: shadow tip pulled toward the needle tip, per mask step
    unknown_mask_step_px: float = 4.0  # a segmenter that does not say (YOLO's masks unrefined: 320 of 1024 px)
    trocar_reach_px: float = 1000.0  # beyond the needle's back end, toward its trocar
    max_ray_offset_px: float = 60.0  # a shadow tip this far off the light ray is not the needle's
    # ... nor one this far on the light's side of the needle tip (classical read shaft shadows
    # 270-325 px behind the tip as tips, which the ray then put on the needle tip: gap 0, safety)
    max_behind_px: float = 12.0
    shadow_axis_tip: bool = True  # the shadow tip where the shadow's axis crosses the light ray (on_light_ray)
    check_light_beyond: bool = True  # a shadow end with no lit fundus beyond it is a cut, not the tip
    target_shadow_apart: bool = True  # a floating target's shadow cut out of the needle's (target_shadow)
    target_rim_apart: bool = True  # a retinal target's dark rim cut out of the needle's shadow (target_rim)
    rim_cut: bool = True  # a shadow cut along the window's rim is not the tip's (cut_along_rim)
    # A shadow blob whose outline runs on the window's rim (within rim_px) over more than
    # max_rim_span of its length is a cut stub (cut_along_rim).
    rim_px: float = 8.0
    max_rim_span: float = 0.5
    max_blobs: int = 4  # needle-class blobs considered (the light probe may be one of them)
    choice: ChoiceConfig = ChoiceConfig()  # which of them is the needle


def extract_needle_and_shadow(seg: Segmentation, trocar_px: np.ndarray | None,
                              cfg: ExtractConfig = ExtractConfig(), light_tip_px: np.ndarray | None = None,
                              prior: Line2D | None = None, image: np.ndarray | None = None,
                              target_shadow_px: np.ndarray | None = None,
                              ) -> tuple[MaskFeature | None, MaskFeature | None]:
    """The needle and shadow features of a segmentation (None where absent or implausible).

    ``light_tip_px`` (the operator-marked light tip) and ``image`` tell the light probe from the
    needle; ``prior`` is the previous frame's needle (tip and direction), for continuity;
    ``target_shadow_px`` (operator-marked, None where unseen) is a dark spot that cuts no shadow.
    """
    needle = None
    mask = seg.masks["needle"]
    if seg.confidence.get("needle", 0.0) >= cfg.min_confidence:
        prior_dir = None if prior is None else prior.direction
        cands = []
        # The window's rim: found only when a stub needs it, or while there is no trocar estimate to
        # orient the needle by. Then an end on the rim is the back (the needle enters the view
        # there) before the last frame's direction is asked: a stub's line may have had it backwards.
        rim_hull = None if trocar_px is not None else frame_window_hull(seg, image)
        rim = None if rim_hull is None else (rim_hull, cfg.rim_px)
        for c in blobs(mask, cfg.max_blobs, cfg.needle_limits.min_area_px):
            f = feature_from_contour(c, mask.shape, trocar_px, cfg.needle_limits, seg.confidence["needle"],
                                     cfg.needle_tip_window_px, cfg.needle_end_offset, prior_direction=prior_dir,
                                     window_rim=rim)
            if f is None:
                rim_hull = rim_hull if rim_hull is not None else frame_window_hull(seg, image)
                f = rim_stub(c, mask.shape, seg.confidence["needle"], rim_hull, cfg)
            if f is not None:
                cands.append(Candidate(f, c))
        chosen = choose_needle(cands, trocar_px, light_tip_px, prior, image, cfg.choice)
        needle = None if chosen is None else chosen.feature
        if chosen is not None and trocar_px is not None:
            needle = through_pivot(chosen.contour, needle, trocar_px, cfg.needle_end_offset) or needle
    shadow = None
    if seg.confidence.get("needle_shadow", 0.0) >= cfg.min_confidence:
        # The shaft's shadow runs back toward the trocar (points on the eye wall are their own
        # shadows), so the shadow's back end is the one nearer the trocar, far out along the needle.
        hint = trocar_px
        if hint is None and needle is not None:
            hint = needle.back_px - cfg.trocar_reach_px * needle.line.direction
        occluder = None
        if needle is not None:
            occluder = near_mask(mask, seg.masks["needle_shadow"], cfg.touch_px)
        shadow_mask = seg.masks["needle_shadow"]
        contour = largest_blob(shadow_mask)
        hull = None if contour is None else frame_window_hull(seg, image)
        rim = None if hull is None else (hull, cfg.rim_px)
        full_res = (seg.mask_step_px or np.inf) <= 1.0
        shadow = None if contour is None else feature_from_contour(
            contour, shadow_mask.shape, hint, cfg.shadow_limits, seg.confidence["needle_shadow"],
            cfg.shadow_tip_window_px, cfg.shadow_end_offset, occluder, cfg.shadow_window_widths,
            cap_fit=cfg.shadow_cap_fit and full_res, tip_ray=light_ray(needle, light_tip_px), window_rim=rim)
        if shadow is not None and not (cfg.shadow_axis_tip and full_res):
            # Like the cap, the axis just behind the end is read from full-resolution masks only (the
            # classical thresholds' upscaled ends put its crossing up to 9 px long at p95, near the retina).
            shadow = replace(shadow, axis=None)
        if shadow is not None and rim is not None and cfg.rim_cut and cut_along_rim(contour, shadow, rim, cfg.max_rim_span):
            shadow = None
        if shadow is not None and image is not None and cfg.check_light_beyond:
            occupied = mask | seg.masks["needle_shadow"]
            shadow = shadow if light_beyond_end(image, shadow, occupied, target_shadow_px) else None
    return needle, shadow


def frame_window_hull(seg: Segmentation, image: np.ndarray | None) -> np.ndarray | None:
    """The window's rim: the segmenter's, else found on ``image`` (None without either)."""
    if seg.window_hull is not None or image is None:
        return seg.window_hull
    return window_hull(image)


def rim_stub(contour: np.ndarray, shape_hw: tuple[int, ...], confidence: float, hull: np.ndarray | None,
             cfg: ExtractConfig) -> MaskFeature | None:
    """A needle blob too stubby for ``cfg.needle_limits`` that is a shaft cut by the window's rim:
    one end on the rim (the back: the needle enters the view there), the other inside it. None
    otherwise. Nothing else of the needle's class ends on the rim but the light probe, which is
    told apart at its marked tip (app.perception.candidates)."""
    if hull is None:
        return None
    f = feature_from_contour(contour, shape_hw, None, cfg.rim_stub_limits, confidence, cfg.needle_tip_window_px,
                             cfg.needle_end_offset, window_rim=(hull, cfg.rim_px))
    if f is None:
        return None
    back_depth_px, tip_depth_px = depth_in_hull_px(np.stack([f.back_px, f.tip_px]), hull)
    return f if back_depth_px <= cfg.rim_px < tip_depth_px else None


def cut_along_rim(contour: np.ndarray, shadow: MaskFeature, rim: tuple[np.ndarray, float], max_span: float) -> bool:
    """The shadow blob is what is left of a shadow the window's rim (hull, px) cut along its
    length: its line runs along the cut, not the shadow, and says nothing of where the shadow
    goes (measured in the closed loop: lens-shaped stubs at the rim read ~90° off, and the
    controllers stopped for a light move that could not help)."""
    return rim_span_share(contour, shadow.line.direction, *rim) > max_span


def light_ray(needle: MaskFeature | None, light_tip_px: np.ndarray | None) -> tuple[np.ndarray, np.ndarray] | None:
    """The half-line the needle tip's shadow lies on: from the tip, away from the light tip."""
    if needle is None or light_tip_px is None:
        return None
    u = _ray_direction(light_tip_px, needle.tip_px, min_px=1.0)
    return None if u is None else (needle.tip_px, u)


def frame_features(seg: Segmentation, kps: Mapping[str, Mark], target_type: str,
                   trocar_px: np.ndarray | None = None, cfg: ExtractConfig = ExtractConfig(),
                   prior: Line2D | None = None, image: np.ndarray | None = None,
                   gap_excess_px: float = 0.0) -> tuple[MaskFeature | None, Features]:
    """One frame's :class:`Features`, and the needle they were taken from (its unconstrained
    line is what the trocar estimator needs). ``gap_excess_px``: the segmenter's
    (:attr:`~app.perception.segmentation.Segmenter.gap_excess_px`)."""
    cfg = config_for(seg, cfg)
    ts, target = kps["target_shadow"], kps["target"]
    shadow = seg.masks["needle_shadow"]  # what the marked target itself put in it is taken out
    if image is not None and ts.visible and target_type == "floating" and cfg.target_shadow_apart:
        shadow = apart_from_target_shadow(shadow, seg.masks["needle"], image, ts.px)
    if target.visible and target_type == "retinal" and cfg.target_rim_apart:
        shadow = apart_from_target_rim(shadow, target.px)
    if shadow is not seg.masks["needle_shadow"]:
        seg = replace(seg, masks={**seg.masks, "needle_shadow": shadow})
    if seg.window_hull is None and image is not None:
        # Found once for every step below that asks for the rim (the needle's orientation, a stub,
        # the shadow's rim cut, the needle's rim depth); YOLO and classical give their own.
        seg = replace(seg, window_hull=window_hull(image))
    needle, shadow = extract_needle_and_shadow(seg, trocar_px, cfg, kps["light_tip"].px, prior, image,
                                               ts.px if ts.visible else None)
    f = assemble(needle, shadow, kps, target_type, cfg, shadow_pull_px(seg, cfg), gap_excess_px)
    if image is not None and needle is not None:
        mask = seg.masks.get("needle")
        share = tip_light_share(image, needle.tip_px, kps["light_tip"].px, 0.5 * needle.width_px,
                                mask if mask is not None and mask.shape == image.shape[:2] else None)
        hull = seg.window_hull
        rim_px = None if hull is None else float(depth_in_hull_px(np.stack([needle.tip_px, needle.back_px]), hull).max())
        f = replace(f, needle_tip_light_share=share, needle_rim_depth_px=rim_px)
    return needle, f


def features_from_segmentation(seg: Segmentation, kps: Mapping[str, Mark], target_type: str,
                               trocar_px: np.ndarray | None = None,
                               cfg: ExtractConfig = ExtractConfig(), prior: Line2D | None = None,
                               image: np.ndarray | None = None, gap_excess_px: float = 0.0) -> Features:
    return frame_features(seg, kps, target_type, trocar_px, cfg, prior, image, gap_excess_px)[1]


def config_for(seg: Segmentation, cfg: ExtractConfig = ExtractConfig()) -> ExtractConfig:
    """``cfg`` as it applies to ``seg``: a refined mask's end that is not a round cap is still
    taken for the shadow's tip (measured on held-out renders: rejecting them dropped the shadow
    recall from 0.91 to 0.63)."""
    return replace(cfg, cut_end_share=0.0) if seg.refined else cfg


def shadow_pull_px(seg: Segmentation, cfg: ExtractConfig = ExtractConfig()) -> float:
    """How far to move a coarse mask's shadow tip toward the needle tip, px (0 at full resolution).

    Coarse masks swell and their shadow tips lie too far beyond the needle tip (measured with the
    shipped YOLO weights: d(n, ns) 17.5 px seen where it was 6.7 px, as the tip touched the retina).
    A tip nearer its shadow than seen is the safe error: the safety rule fires early, not late.
    """
    step = seg.mask_step_px if seg.mask_step_px is not None else cfg.unknown_mask_step_px
    return 0.0 if step <= 1.0 else cfg.shadow_pull_per_step * step


def assemble(needle: MaskFeature | None, shadow: MaskFeature | None, kps: Mapping[str, Mark],
             target_type: str, cfg: ExtractConfig = ExtractConfig(), pull_px: float = 0.0,
             gap_excess_px: float = 0.0) -> Features:
    """One frame's :class:`Features` from its needle and shadow and the operator-marked points;
    ``pull_px``: see :func:`shadow_pull_px`; ``gap_excess_px``: how much longer than the truth the
    segmenter may read the tip–shadow gap (:attr:`Features.gap_excess_px`)."""
    shadow_tip = None if shadow is None else shadow.tip_px
    if shadow is not None and shadow.cap_seen is False and shadow.end_occluded < cfg.cut_end_share:
        shadow_tip = None  # an end in plain view that is no round cap: cut by the light's cone, not the tip
    end_px = shadow_tip
    if shadow_tip is not None and needle is not None:
        shadow_tip = on_light_ray(shadow_tip, kps["light_tip"].px, needle.tip_px, cfg.max_ray_offset_px, pull_px,
                                  cfg.max_behind_px, shadow.axis, 0.5 * shadow.width_px)
    maybe_hidden = False
    if shadow_tip is not None and needle is not None:
        # Read that much shorter, the tip's shadow may lie under the needle, out of sight: then the
        # end seen is where the shaft's shadow comes out from under the needle, and the true gap is
        # shorter (measured with YOLO near the retina: 18-21 px read where it was 5-9 px).
        gap_px = float(np.hypot(*(shadow_tip - needle.tip_px)))
        cover_px = needle_cover_px(needle, kps["light_tip"].px)
        maybe_hidden = (gap_px - gap_excess_px <= cover_px
                        and not tip_clear_of_cover(end_px, kps["light_tip"].px, needle.tip_px, shadow.axis, cover_px))
    if shadow_tip is None:
        shadow = None
    ts = kps["target_shadow"]
    return Features(
        target_px=kps["target"].px,
        light_tip_px=kps["light_tip"].px,
        target_shadow_px=ts.px if ts.visible else None,
        needle_tip_px=None if needle is None else needle.tip_px,
        needle_line=None if needle is None else needle.line,
        needle_shadow_tip_px=shadow_tip,
        needle_shadow_line=None if shadow is None else Line2D(shadow_tip, shadow.line.direction),
        target_type=target_type,
        confidence={"needle": 0.0 if needle is None else needle.confidence,
                    "needle_shadow": 0.0 if shadow is None else shadow.confidence},
        needle_shadow_maybe_hidden=maybe_hidden,
        gap_excess_px=gap_excess_px,
    )


def needle_cover_px(needle: MaskFeature, light_tip_px: np.ndarray) -> float:
    """How far beyond the needle tip, along the light ray, the needle's silhouette covers the
    fundus (px): the tip's shadow nearer the tip than that is out of sight.

    The silhouette is the shaft's band, ``width_px`` wide, ending in a round cap. A ray that runs
    forward from the tip leaves it after the cap's radius; one that runs back across the shaft
    (the light beyond the tip) only where it is half a width from the axis.
    """
    half_px = 0.5 * needle.width_px
    ray = light_ray(needle, light_tip_px)
    if ray is None:  # the light over the tip: no direction, only the cap
        return half_px
    u, d = ray[1], needle.line.direction
    if float(u @ d) >= 0.0:
        return half_px
    sin = abs(float(u[0] * d[1] - u[1] * d[0]))
    return min(half_px / max(sin, 1e-9), needle.length_px)


def on_light_ray(shadow_tip_px: np.ndarray, light_tip_px: np.ndarray, needle_tip_px: np.ndarray,
                 max_offset_px: float, pull_px: float = 0.0, max_behind_px: float = np.inf,
                 axis: Line2D | None = None, max_shift_px: float = 0.0) -> np.ndarray | None:
    """The shadow tip moved onto the image ray light tip → needle tip, where it must lie.

    The shadow of the tip is on the 3D ray from the light through the tip, and a ray stays a ray
    in the image (the paper's prior for the target and its shadow). A mask estimate off the ray
    by more than ``max_offset_px``, or more than ``max_behind_px`` on the light's side of the tip,
    is not the needle's shadow (None); one nearer behind it is taken as at the tip (met).

    The shadow's ``axis`` (the centre line just behind its end) is the cast of the needle's axis, so
    it crosses the ray at the tip's shadow too, with no end cap needed: where the needle covers half
    the cap (near the retina) the cap's fit reads long. Where the axis crosses at a clear angle and
    within ``max_shift_px`` of the estimate, the nearer of the two is the tip: near the retina, with
    YOLO's masks, the gap then reads p95 3.1 px long instead of 6.8, and a tip hidden under the
    needle is read no farther than before (the safe side).
    """
    u = _ray_direction(light_tip_px, needle_tip_px)
    if u is None:
        return shadow_tip_px
    rel = np.asarray(shadow_tip_px, float) - needle_tip_px
    along = float(rel @ u)
    if abs(float(rel[0] * u[1] - rel[1] * u[0])) > max_offset_px or along < -max_behind_px:
        return None
    at = _axis_crossing_px(needle_tip_px, u, axis)
    if at is not None and abs(at - along) <= max_shift_px:
        along = min(at, along)
    return needle_tip_px + max(along - pull_px, 0.0) * u  # beyond the tip, never on the light's side


def tip_clear_of_cover(end_px: np.ndarray, light_tip_px: np.ndarray, needle_tip_px: np.ndarray,
                       axis: Line2D | None, cover_px: float) -> bool:
    """The shadow's end (``end_px``, off the ray) and its axis crossing both put the tip's shadow
    ``AXIS_CLEAR_PX`` or more beyond the needle's cover (``cover_px`` along the light ray) and agree
    within ``AXIS_AGREE_PX``: it is in view, not under the needle.

    Where the tip is under the needle, the end seen is where the shaft's shadow comes out from under
    it, while the axis still crosses the ray at the hidden tip's shadow, inside the cover: the two
    part. Measured near the retina (``eyels feat-eval --phase near_shadow``): with YOLO's masks this
    clears 41 of the 135 in-view tips the gap alone flags and no hidden tip read beyond σ_app;
    with true masks 19 of 212, and again none.
    """
    u = _ray_direction(light_tip_px, needle_tip_px)
    at = None if u is None else _axis_crossing_px(needle_tip_px, u, axis)
    if at is None:
        return False
    along = float((np.asarray(end_px, float) - needle_tip_px) @ u)
    return min(at, along) >= cover_px + AXIS_CLEAR_PX and abs(at - along) <= AXIS_AGREE_PX


def _ray_direction(light_tip_px: np.ndarray, needle_tip_px: np.ndarray, min_px: float = 1e-6) -> np.ndarray | None:
    """Unit direction of the image ray light tip → needle tip (None where they are nearer than ``min_px``)."""
    ray = np.asarray(needle_tip_px, float) - np.asarray(light_tip_px, float)
    n = float(np.hypot(*ray))
    return None if n < min_px else ray / n


def _axis_crossing_px(needle_tip_px: np.ndarray, u: np.ndarray, axis: Line2D | None) -> float | None:
    """How far beyond the needle tip (px, along the ray ``u``) the shadow's axis crosses the light
    ray; None without an axis or where it crosses at a sine below ``MIN_AXIS_SIN``."""
    if axis is None:
        return None
    crossing, sin = Line2D(np.asarray(needle_tip_px, float), u).intersect(axis)
    if crossing is None or abs(sin) < MIN_AXIS_SIN:
        return None
    return float((crossing - needle_tip_px) @ u)


line_angle_deg = angle_deg  # the name feat-eval and the tests use


def near_mask(mask: np.ndarray, region: np.ndarray, px: int) -> np.ndarray:
    """``mask`` dilated by ``px``, computed only around ``region``'s bounding box (for speed)."""
    out = np.zeros(mask.shape, bool)
    x, y, w, h = cv2.boundingRect(region.astype(np.uint8))
    if w == 0 or h == 0:
        return out
    y0, y1, x0, x1 = max(y - px, 0), y + h + px, max(x - px, 0), x + w + px
    out[y0:y1, x0:x1] = cv2.dilate(mask[y0:y1, x0:x1].astype(np.uint8), disc(px)).astype(bool)
    return out
