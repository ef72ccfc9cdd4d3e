"""Masks → a line and a tip, the paper's way, with a confidence and a plausibility check.

The line is ``cv2.fitLine`` through the contour of the largest blob (the centre line of a bar,
by symmetry); the tip is where that line leaves the blob's box on the far side from the trocar —
the box aligned with the line, i.e. the farthest contour point projected on the line.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import cv2
import numpy as np

from app.perception.features import Line2D
from app.perception.window import depth_in_hull_px

OCCLUDED_END = 0.8  # share of a blob's end bordering an occluder at which the end is wholly a cut
CAP_DEPTH = 0.8  # half-widths behind the end taken as the end cap (tuned on oracle masks: 0.6-1.0)
CAP_GATE = 0.75  # a cap centre farther than this (half-widths) from the offset estimate is a bad fit


@dataclass(frozen=True)
class ShapeLimits:
    """What a needle (or its shadow) may look like; blobs outside these are rejected."""

    min_area_px: float = 60.0
    min_elongation: float = 2.5  # length / width of the blob
    min_length_px: float = 12.0


@dataclass(frozen=True)
class MaskFeature:
    """One instrument (or shadow) found in a mask."""

    tip_px: np.ndarray  # (2,) u, v
    line: Line2D  # through the tip, directed back end → tip
    back_px: np.ndarray  # (2,) the other end of the blob on the centre line
    length_px: float
    width_px: float
    confidence: float
    free_line: Line2D | None = None  # before a constraint through the trocar (None: unconstrained)
    cap_seen: bool | None = None  # the end is a round cap (None: not looked for)
    end_occluded: float = 0.0  # share of the end's outline bordering an occluder
    # The centre line fitted over the short stretch just behind the end (shadows, with window
    # widths): the shadow of the needle's axis near its tip, which passes through the tip's shadow.
    axis: Line2D | None = None


def blobs(mask: np.ndarray, max_blobs: int = 4, min_area_px: float = 0.0) -> list[np.ndarray]:
    """Contours (N, 2) of the largest 8-connected blobs of a boolean mask, largest first.

    A segmenter may give the light probe (or a vessel) the needle's class too, so callers choose
    among the blobs instead of trusting the largest one.
    """
    m = np.ascontiguousarray(mask, dtype=np.uint8)
    contours, _ = cv2.findContours(m, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)
    areas = [cv2.contourArea(c) for c in contours]
    order = [i for i in np.argsort(areas)[::-1][:max_blobs] if areas[i] >= min_area_px]
    return [contours[i].reshape(-1, 2).astype(np.float64) for i in order]


def largest_blob(mask: np.ndarray) -> np.ndarray | None:
    """The contour (N, 2) of the largest 8-connected blob of a boolean mask, or None."""
    found = blobs(mask, 1)
    return found[0] if found else None


def _fit(points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    vx, vy, x0, y0 = cv2.fitLine(points.astype(np.float32), cv2.DIST_L2, 0, 0.01, 0.01).ravel()
    return np.array([x0, y0], dtype=float), np.array([vx, vy], dtype=float)


def _sections(contour: np.ndarray, tip: np.ndarray, direction: np.ndarray, window_px: float,
              occluded: np.ndarray | None = None, bin_px: float = 4.0) -> tuple[np.ndarray, ...] | None:
    """Cross-sections of the blob over ``window_px`` behind ``tip``: their position along the
    line ``s``, mid-point offset ``p`` and half-width, in the frame (tip, direction); None if < 4.

    ``occluded`` flags contour points that border an occluder (a shadow's edge along the needle
    that covers it): a cross-section whose edge is such a point has no true mid-point and is
    skipped.
    """
    normal = np.array([-direction[1], direction[0]])
    rel = contour - tip
    s, p = rel @ direction, rel @ normal
    sel = (s >= -window_px) & (s <= 0.0)
    occ = np.zeros(s.shape, bool) if occluded is None else occluded
    s, p, occ = s[sel], p[sel], occ[sel]
    if s.size < 10:
        return None
    bins = np.floor(s / bin_px).astype(int)
    order = np.argsort(bins, kind="stable")
    bins, s, p, occ = bins[order], s[order], p[order], occ[order]
    starts = np.flatnonzero(np.r_[True, np.diff(bins) != 0])
    counts = np.diff(np.r_[starts, bins.size])
    p_max, p_min = np.maximum.reduceat(p, starts), np.minimum.reduceat(p, starts)
    # A section whose extreme point borders the occluder has no true edge there.
    free_max = np.maximum.reduceat(np.where(occ, -np.inf, p), starts)
    free_min = np.minimum.reduceat(np.where(occ, np.inf, p), starts)
    ok = (counts >= 2) & (p_max - p_min > 1.0) & (free_max >= p_max - 0.5) & (free_min <= p_min + 0.5)
    if ok.sum() < 4:
        return None
    return (np.add.reduceat(s, starts) / counts)[ok], 0.5 * (p_max + p_min)[ok], 0.5 * (p_max - p_min)[ok]


def _shaft(s_mid: np.ndarray, half: np.ndarray) -> np.ndarray:
    """The sections whose width is near the shaft's (the cap rounds the last stretch; a window
    edge or an occluder cuts others short)."""
    full = half >= 0.8 * np.median(half)
    return full if full.sum() >= 4 else np.ones(half.shape, bool)


def _half_width(s_mid: np.ndarray, half: np.ndarray) -> float:
    """The shaft's half-width just behind the end cap."""
    behind = half[s_mid < -2 * np.median(half)]
    return float(np.median(behind)) if behind.size else float(np.median(half))


def _midline(contour: np.ndarray, tip: np.ndarray, direction: np.ndarray, window_px: float,
             occluded: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray, float] | None:
    """Refit the centre line through the mid-points between the two edges, near the tip.

    Returns the new tip (the blob's end on that line), direction and the half-width just behind
    the end cap; None if too few cross-sections.
    """
    secs = _sections(contour, tip, direction, window_px, occluded)
    if secs is None:
        return None
    s_mid, p_mid, half = secs
    full = _shaft(s_mid, half)
    slope, icpt = np.polyfit(s_mid[full], p_mid[full], 1)
    normal = np.array([-direction[1], direction[0]])
    new_dir = direction + slope * normal
    new_dir /= np.linalg.norm(new_dir)
    origin = tip + icpt * normal
    # The tip: the farthest contour point along the refitted line (the end of the blob's box).
    t_end = float(((contour - origin) @ new_dir).max())
    return origin + t_end * new_dir, new_dir, _half_width(s_mid, half)


def through_pivot(contour: np.ndarray, f: MaskFeature, pivot_px: np.ndarray, end_offset: float = 0.0,
                  ) -> MaskFeature | None:
    """The blob's centre line constrained through ``pivot_px`` (the needle's trocar estimate).

    Every needle axis passes through the trocar, so only its angle is unknown; fitted over the
    whole visible shaft from that far point, it is far steadier than a free fit near the tip
    (a coarse mask's staircase moves a free line by pixels between frames). None if the blob has
    too few clean cross-sections.
    """
    pivot = np.asarray(pivot_px, float)
    secs = _sections(contour, f.tip_px, f.line.direction, f.length_px + f.width_px)
    if secs is None:
        return None
    s_mid, p_mid, half = secs
    full = _shaft(s_mid, half)
    normal = np.array([-f.line.direction[1], f.line.direction[0]])
    mids = f.tip_px + s_mid[full, None] * f.line.direction + p_mid[full, None] * normal
    rel = mids - pivot
    base = float(np.arctan2(*f.line.direction[::-1]))
    ang = (np.arctan2(rel[:, 1], rel[:, 0]) - base + np.pi) % (2 * np.pi) - np.pi
    w = np.einsum("ij,ij->i", rel, rel)  # least squares on the offsets r·sin(θ) ≈ r·θ
    theta = base + float(ang @ w / max(float(w.sum()), 1e-12))
    u = np.array([np.cos(theta), np.sin(theta)])
    hw = _half_width(s_mid, half)
    tip = pivot + (float(((contour - pivot) @ u).max()) - end_offset * hw) * u
    return replace(f, tip_px=tip, line=Line2D(tip, u), free_line=f.line)


def _cap_centre(contour: np.ndarray, occluded: np.ndarray | None, end_px: np.ndarray, direction: np.ndarray,
                half_width: float, guess_px: np.ndarray) -> np.ndarray | None:
    """The centre of the ellipse through the blob's free end cap, or None if it is not sane.

    A shadow's end is the cast of the tip's round cap: near enough an ellipse around the tip's
    shadow, whatever the wedge or curve of the shaft's shadow behind it. Its front (the points
    within CAP_DEPTH half-widths of the end, not bordering an occluder) pins that centre down
    where a fixed offset back from the end cannot (the ellipse is stretched along the light).
    """
    front = (contour - end_px) @ direction >= -CAP_DEPTH * half_width
    if occluded is not None:
        front &= ~occluded
    pts = contour[front].astype(np.float32)
    if len(pts) < 6:
        return None
    (cx, cy), axes, _ = cv2.fitEllipse(pts)
    centre = np.array([cx, cy], dtype=float)
    lo, hi = 0.5 * min(axes), 0.5 * max(axes)
    sane = (np.linalg.norm(centre - guess_px) < CAP_GATE * half_width and 0.4 * half_width < lo < 1.6 * half_width
            and hi < 3.0 * half_width)
    return centre if sane else None


def feature_from_mask(mask: np.ndarray, back_hint_px: np.ndarray | None = None,
                      limits: ShapeLimits = ShapeLimits(), mask_confidence: float = 1.0,
                      tip_window_px: float | None = None, end_offset: float = 0.0,
                      occluder: np.ndarray | None = None,
                      window_widths: tuple[float, float] | None = None, cap_fit: bool = False,
                      tip_ray: tuple[np.ndarray, np.ndarray] | None = None) -> MaskFeature | None:
    """:func:`feature_from_contour` of the largest blob of ``mask`` (None if there is none)."""
    contour = largest_blob(mask)
    if contour is None:
        return None
    return feature_from_contour(contour, mask.shape, back_hint_px, limits, mask_confidence, tip_window_px,
                                end_offset, occluder, window_widths, cap_fit=cap_fit, tip_ray=tip_ray)


def ray_distance_px(p_px: np.ndarray, ray: tuple[np.ndarray, np.ndarray]) -> float:
    """Distance from a point to a half-line (origin, unit direction)."""
    origin, u = ray
    d = np.asarray(p_px, float) - origin
    along = float(d @ u)
    return float(np.hypot(*d)) if along <= 0.0 else abs(float(d[0] * u[1] - d[1] * u[0]))


def feature_from_contour(contour: np.ndarray, shape_hw: tuple[int, ...], back_hint_px: np.ndarray | None = None,
                         limits: ShapeLimits = ShapeLimits(), mask_confidence: float = 1.0,
                         tip_window_px: float | None = None, end_offset: float = 0.0,
                         occluder: np.ndarray | None = None,
                         window_widths: tuple[float, float] | None = None,
                         prior_direction: np.ndarray | None = None, cap_fit: bool = False,
                         tip_ray: tuple[np.ndarray, np.ndarray] | None = None,
                         window_rim: tuple[np.ndarray, float] | None = None) -> MaskFeature | None:
    """The line and tip of one blob's contour (N, 2), or None if it is implausible.

    The line is refitted through the blob's mid-points over ``tip_window_px`` behind the tip (a
    shadow on the curved retina is a curved wedge; the stretch next to the tip says where it goes
    next). ``end_offset`` (in half-widths) moves the tip back from the blob's end to the axis end:
    a shaft's silhouette ends in a cap that reaches past the end of its axis. ``occluder``: a
    (H, W) bool mask of what may cover the blob (the needle over its shadow), dilated a little.

    ``back_hint_px`` is a point on the trocar side (the trocar estimate, or the needle's back end
    for its shadow, whose shaft shadow also runs toward the trocar). Without it, the blob is
    oriented like ``prior_direction`` (the previous frame's, where there is one: a needle does not
    turn round between frames); failing both, the end farther from the image centre is the back:
    the needle enters the view at the limbus rim. ``tip_ray`` (origin, unit direction) goes first:
    the half-line the tip lies on (a needle shadow's: light tip → needle tip, beyond it), which
    picks the end nearer it when the two ends' distances differ by more than the blob's width. A
    wide shadow cut by the window's edge may reach nearer the trocar than its own tip does.
    ``window_rim`` (the window's hull, px) goes before all: an end within that of the rim is where
    the window cuts the blob, so it is the back, whenever the other end is not.
    """
    if len(contour) < 5:
        return None
    area = float(cv2.contourArea(contour.astype(np.float32)))
    if area < limits.min_area_px:
        return None
    c, d = _fit(contour)
    t = (contour - c) @ d
    t_min, t_max = float(t.min()), float(t.max())
    length = t_max - t_min
    width = area / max(length, 1e-9)
    if length < limits.min_length_px or length / max(width, 1e-9) < limits.min_elongation:
        return None
    end_a, end_b = c + t_min * d, c + t_max * d
    off_a, off_b = (0.0, 0.0) if tip_ray is None else (ray_distance_px(e, tip_ray) for e in (end_a, end_b))
    cut_a, cut_b = (False, False) if window_rim is None else (
        depth_in_hull_px(np.stack([end_a, end_b]), window_rim[0]) <= window_rim[1])
    if cut_a != cut_b:
        back_is_a = bool(cut_a)
    elif abs(off_a - off_b) > width:
        back_is_a = off_a > off_b
    elif back_hint_px is None and prior_direction is not None:
        back_is_a = float(d @ np.asarray(prior_direction, float)) >= 0.0  # a → b runs the prior's way
    elif back_hint_px is None:
        centre = np.array([shape_hw[1], shape_hw[0]], dtype=float) / 2.0
        back_is_a = np.linalg.norm(end_a - centre) >= np.linalg.norm(end_b - centre)
    else:
        h = np.asarray(back_hint_px, dtype=float)
        back_is_a = np.linalg.norm(end_a - h) <= np.linalg.norm(end_b - h)
    back, tip = (end_a, end_b) if back_is_a else (end_b, end_a)
    direction = (tip - back) / max(length, 1e-9)
    window = length if tip_window_px is None else min(tip_window_px, length)
    occluded = None
    if occluder is not None:
        h, w = occluder.shape
        u = np.clip(np.round(contour[:, 0]).astype(int), 0, w - 1)
        v = np.clip(np.round(contour[:, 1]).astype(int), 0, h - 1)
        occluded = occluder[v, u]
    refined = _midline(contour, tip, direction, window, occluded)
    axis = None
    if refined is not None and window_widths is not None:
        # Second passes over stretches proportional to the blob's width near the tip (a shadow's
        # size scales with its magnification, so this is a fixed stretch of shaft): a longer one
        # places the tip, a shorter one gives the direction the shadow has at its tip.
        width_px = 2.0 * refined[2]
        for_tip = _midline(contour, tip, direction, min(window_widths[0] * width_px, length), occluded)
        for_dir = _midline(contour, tip, direction, min(window_widths[1] * width_px, length), occluded)
        refined = for_tip or refined
        if for_dir is not None:
            refined = (refined[0], for_dir[1], refined[2])
            axis = Line2D(for_dir[0], for_dir[1])
    # Without clean cross-sections (an occluder along one edge) the whole-blob line and mean
    # width stand in: the end cap may still be in plain view.
    end_px, direction, half_width = refined if refined is not None else (tip, direction, 0.5 * width)
    end = (contour - end_px) @ direction >= -half_width
    # An end cut by an occluder is not the rounded cap: the tip lies under the occluder, at
    # least as far as the cut, so it is not pulled back (the safe side for a shadow tip).
    cut = 0.0 if occluded is None else float(occluded[end].mean())
    tip = end_px - end_offset * half_width * float(np.clip(1.0 - cut / OCCLUDED_END, 0.0, 1.0)) * direction
    cap = _cap_centre(contour, occluded, end_px, direction, half_width, tip) if cap_fit else None
    width = 2.0 * half_width
    # Confidence: the segmenter's, lowered for stubby blobs (a bar is much longer than wide).
    shape = float(np.clip((length / max(area / max(length, 1e-9), 1e-9) - limits.min_elongation) / 4.0, 0.0, 1.0))
    conf = mask_confidence * (0.5 + 0.5 * shape)
    if cap is not None:
        tip = cap
    return MaskFeature(tip, Line2D(tip, direction), back, length, width, conf,
                       cap_seen=None if not cap_fit else cap is not None, end_occluded=cut, axis=axis)
