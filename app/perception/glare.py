"""The light probe's glowing tip and the stub of its shaft that the glow lights up, in the image.

The probe carries the light, so nothing lights it: it is a dark grey bar (8-bit value ≲ 30) while
the lit steel needle is ≳ 60. Its fibre end glows, though — a round, saturated white spot with a
wide halo scattered in the vitreous — and that glow lifts the last ~100 px of the probe's shaft to
the needle's grey. Where the needle tip is near the light (the paper's overlap case) the glow,
the lit stub and the needle merge into one grey blob whose far end is the probe's, not the needle's.

So: find the glow (the brightest round blob: a determinant-of-Hessian detector on the min-channel),
find the probe's axis from it (the direction along which the image is dark grey far from the
glow, where the halo has faded), and cut the probe's end — its cap and its lit stub — as a capsule.
All in work-scale px (the image resized to WORK_PX wide; the glare scales with the image).
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np


@dataclass(frozen=True)
class GlareParams:
    blob_sigma_px: float = 4.0  # at half the work scale: the glow core's scale (radius ≈ 9 work px)
    min_core_value: float = 220.0  # the fibre end is saturated white (its min-channel)
    ray_from_px: float = 36.0  # the probe's axis is looked for this far from the glow and beyond,
    ray_to_px: float = 80.0  # where the halo no longer lifts it to the needle's grey
    n_angles: int = 90
    probe_max_value: float = 50.0  # an unlit shaft (the probe) stays below; the lit needle is above
    probe_min_value: float = 9.0  # the black beyond the limbus is below
    min_probe_share: float = 0.6  # of the samples along the axis that look like the probe
    max_half_width_px: float = 20.0
    cut_length_px: float = 70.0  # the glow lifts the probe's shaft this far (at the brightest glow)
    cut_margin_px: float = 2.5  # beyond the probe's half-width (its blurred edge)


@dataclass(frozen=True)
class ProbeEnd:
    """The probe's glowing end in work px: the light tip, the axis toward the trocar, the half-width."""

    tip_px: np.ndarray  # (2,)
    axis: np.ndarray  # (2,) unit, from the tip back along the shaft
    half_width_px: float


def glow_centre(min_rgb: np.ndarray, p: GlareParams = GlareParams()) -> np.ndarray | None:
    """The light tip (work px) as the strongest bright round blob of the min-channel, or None.

    Blob strength: the smaller principal curvature of the smoothed image (both must bend down,
    so a bright bar — a saturated needle — scores low), weighted by brightness. Found at half
    the work scale, then refined at full work scale.
    """
    half = cv2.resize(min_rgb, (min_rgb.shape[1] // 2, min_rgb.shape[0] // 2), interpolation=cv2.INTER_AREA)
    b = cv2.GaussianBlur(half.astype(np.float32), (0, 0), p.blob_sigma_px)
    dxx = cv2.Sobel(b, cv2.CV_32F, 2, 0, ksize=3)
    dyy = cv2.Sobel(b, cv2.CV_32F, 0, 2, ksize=3)
    dxy = cv2.Sobel(b, cv2.CV_32F, 1, 1, ksize=3)
    tr = dxx + dyy
    disc = cv2.sqrt(cv2.max(tr * tr * 0.25 - (dxx * dyy - dxy * dxy), 0.0))
    score = cv2.max(-(tr * 0.5 + disc), 0.0) * b
    _, best, _, (x, y) = cv2.minMaxLoc(score)
    if best <= 0.0:
        return None
    # Sub-pixel: the score's centroid around its peak (the saturated core is a plateau, so the
    # brightest pixel is no better).
    x0, y0 = max(x - 2, 0), max(y - 2, 0)
    win = score[y0: y + 3, x0: x + 3]
    yy, xx = np.mgrid[y0: y0 + win.shape[0], x0: x0 + win.shape[1]]
    c_half = np.array([(win * xx).sum(), (win * yy).sum()]) / win.sum()
    c = 2.0 * c_half + 0.5  # half-scale px centre → work px
    u, v = int(round(c[0])), int(round(c[1]))
    if not (0 <= u < min_rgb.shape[1] and 0 <= v < min_rgb.shape[0]) or min_rgb[v, u] < p.min_core_value:
        return None
    return c


def probe_end(tip_px: np.ndarray, probe_like: np.ndarray, p: GlareParams = GlareParams()) -> ProbeEnd | None:
    """The probe's axis from its glowing tip: the ray along which ``probe_like`` (dark grey,
    unlit) pixels lie, beyond the halo; None when no ray is dark grey enough."""
    h, w = probe_like.shape
    ang = np.linspace(0.0, 2 * np.pi, p.n_angles, endpoint=False)
    rho = np.arange(p.ray_from_px, p.ray_to_px, 2.0)
    dirs = np.stack([np.cos(ang), np.sin(ang)], -1)
    pts = tip_px + rho[None, :, None] * dirs[:, None, :]  # (angles, radii, 2)
    u, v = np.rint(pts[..., 0]).astype(int), np.rint(pts[..., 1]).astype(int)
    inside = (u >= 0) & (u < w) & (v >= 0) & (v < h)
    hit = np.zeros(inside.shape, bool)
    hit[inside] = probe_like[v[inside], u[inside]]
    # Samples beyond the image count as unknown, not as evidence against.
    share = hit.sum(1) / np.maximum(inside.sum(1), 1)
    share[inside.sum(1) < 4] = 0.0
    k = int(np.argmax(share))
    if share[k] < p.min_probe_share:
        return None
    # Cross-sections along that ray: their mid-points give the axis, their spans the width.
    axis = dirs[k]
    normal = np.array([-axis[1], axis[0]])
    t = np.arange(-p.max_half_width_px * 1.5, p.max_half_width_px * 1.5 + 1.0)
    s_px = rho[::3]
    q = tip_px + s_px[:, None, None] * axis + t[None, :, None] * normal  # (sections, offsets, 2)
    qu, qv = np.rint(q[..., 0]).astype(int), np.rint(q[..., 1]).astype(int)
    ok = (qu >= 0) & (qu < w) & (qv >= 0) & (qv < h)
    on = np.zeros(ok.shape, bool)
    on[ok] = probe_like[qv[ok], qu[ok]]
    mids, spans = [], []
    for s, row in zip(s_px, on, strict=True):
        run = _run_through_centre(row)
        if run is not None:
            mids.append(tip_px + s * axis + 0.5 * (t[run[0]] + t[run[1]]) * normal)
            spans.append(t[run[1]] - t[run[0]] + 1.0)
    if not mids:
        return None
    d = np.mean(mids, 0) - tip_px
    axis = d / max(float(np.hypot(*d)), 1e-6)
    half = float(np.clip(0.5 * np.median(spans), 3.0, p.max_half_width_px))
    return ProbeEnd(np.asarray(tip_px, float), axis, half)


def _run_through_centre(on: np.ndarray) -> tuple[int, int] | None:
    """The run of True containing (or nearest to) the middle of a profile: [first, last]."""
    idx = np.flatnonzero(on)
    if idx.size == 0:
        return None
    c = len(on) // 2
    j = idx[np.argmin(np.abs(idx - c))]
    lo = hi = j
    while lo > 0 and on[lo - 1]:
        lo -= 1
    while hi < len(on) - 1 and on[hi + 1]:
        hi += 1
    return lo, hi


def probe_cut(shape_hw: tuple[int, int], end: ProbeEnd, p: GlareParams = GlareParams()) -> np.ndarray:
    """A (H, W) uint8 mask of the probe's end: a capsule from its tip back along the axis."""
    out = np.zeros(shape_hw, np.uint8)
    r = end.half_width_px + p.cut_margin_px
    a = end.tip_px
    b = end.tip_px + p.cut_length_px * end.axis
    cv2.line(out, tuple(int(round(x)) for x in a), tuple(int(round(x)) for x in b), 1, int(round(2 * r)))
    cv2.circle(out, tuple(int(round(x)) for x in a), int(round(r)), 1, -1)
    return out
