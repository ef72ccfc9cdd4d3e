"""A needle seen on both sides of the light probe, joined into one bar.

The probe is nearer the camera than the needle wherever the needle works beneath the light, so
its shaft may cross the needle's image and cut it in two: the back part, usually the larger, and
the part with the tip beyond the probe (dimmer, far from the light, but still grey steel with its
bevel). Taking the largest grey blob for the needle then puts the tip at the probe's edge. A part
that lies in the bar's corridor, beyond one of its ends, across a gap that the probe covers (dark
grey, unlit pixels or the probe's glowing end) is the same needle: the gap is bridged.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np


@dataclass(frozen=True)
class JoinParams:
    max_gap_px: float = 60.0  # the probe's width across a slanted crossing (work px)
    min_part_area_px: float = 25.0
    corridor_tol_px: float = 3.0  # a part's points within the bar's half-width plus this
    min_cover_share: float = 0.6  # of the gap that the probe must explain
    max_turn_deg: float = 8.0  # an elongated part must run along the bar


def _axis(points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    vx, vy, x0, y0 = cv2.fitLine(points.astype(np.float32), cv2.DIST_L2, 0, 0.01, 0.01).ravel()
    return np.array([x0, y0], float), np.array([vx, vy], float)


def _bar_frame(main: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, float] | None:
    """A bar mask's axis: origin, direction, normal, each pixel's position along it, and the
    half-width (95th percentile across it); None for fewer than 10 pixels."""
    pts = cv2.findNonZero(main)
    if pts is None or len(pts) < 10:
        return None
    pts = pts.reshape(-1, 2).astype(float)
    o, d = _axis(pts)
    n = np.array([-d[1], d[0]])
    return o, d, n, (pts - o) @ d, float(np.percentile(np.abs((pts - o) @ n), 95))


def join_across_probe(main: np.ndarray, grey: np.ndarray, covered: np.ndarray,
                      p: JoinParams = JoinParams()) -> np.ndarray:
    """``main`` (a uint8 bar mask) with the parts of ``grey`` that continue it across a gap
    that ``covered`` (bool: where the probe hides what lies behind) explains, bridged."""
    frame = _bar_frame(main)
    if frame is None:
        return main
    o, d, n, s, half_w = frame
    lo, hi = float(s.min()), float(s.max())
    rest = cv2.subtract(grey, main)
    contours, _ = cv2.findContours(rest, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)
    out = main.copy()
    h, w = main.shape
    for c in contours:
        if cv2.contourArea(c) < p.min_part_area_px:
            continue
        q = c.reshape(-1, 2).astype(float)
        qs, qn = (q - o) @ d, (q - o) @ n
        if np.percentile(np.abs(qn), 90) > half_w + p.corridor_tol_px:
            continue
        if qs.min() > hi:
            a, b = hi, float(qs.min())
        elif qs.max() < lo:
            a, b = float(qs.max()), lo
        else:
            continue
        if not 0.0 < b - a <= p.max_gap_px:
            continue
        (_, _), (rw, rh), _ = cv2.minAreaRect(c.astype(np.float32))
        if max(rw, rh) > 2.0 * min(rw, rh) + 1.0:  # elongated: it must run along the bar
            _, dq = _axis(q)
            if np.degrees(np.arccos(min(abs(float(dq @ d)), 1.0))) > p.max_turn_deg:
                continue
        # The gap must be the probe's: sample it along the axis, across the bar's middle half.
        ts = np.arange(a, b, 1.0)
        g = o + ts[:, None, None] * d + np.array([-0.5, 0.0, 0.5])[None, :, None] * half_w * n
        gu, gv = np.rint(g[..., 0]).astype(int).ravel(), np.rint(g[..., 1]).astype(int).ravel()
        ok = (gu >= 0) & (gu < w) & (gv >= 0) & (gv < h)
        if ok.sum() < 3 or covered[gv[ok], gu[ok]].mean() < p.min_cover_share:
            continue
        cv2.drawContours(out, [c], -1, 1, cv2.FILLED)
        pa, pb = o + a * d, o + b * d
        cv2.line(out, tuple(int(round(x)) for x in pa), tuple(int(round(x)) for x in pb), 1,
                 max(int(round(2 * half_w)), 1))
    return out


def beyond_lumen_px(main: np.ndarray, value: np.ndarray, o: np.ndarray, d: np.ndarray, s_end: float,
                    half_w: float, dark_share: float = 0.45, min_px: int = 6) -> float | None:
    """How far the bar reaches past its bevel's open lumen toward the end at ``o + s_end·d``
    (px), or None when no lumen shows. The lumen is a dark hole in the steel ~1 diameter behind
    the tip: seen whole, with the rim and the round end beyond it, the tip is in view; cut off
    at the end, the tip lies beyond, hidden."""
    pts = cv2.findNonZero(main).reshape(-1, 2)
    rel = pts - o
    s = rel @ d
    n = np.array([-d[1], d[0]])
    behind = (s_end - s) if s_end >= s.mean() else (s - s_end)  # from the end back into the bar
    in_zone = (behind >= 0) & (behind <= 3.5 * half_w) & (np.abs(rel @ n) < 0.6 * half_w)
    if np.count_nonzero(in_zone) < 10:
        return None
    zone, zb = pts[in_zone], behind[in_zone]
    v = value[zone[:, 1], zone[:, 0]]
    dark = v < dark_share * np.median(v)
    if np.count_nonzero(dark) < min_px:
        return None
    return float(np.percentile(zb[dark], 5))


def extend_under_probe(main: np.ndarray, cut: np.ndarray, value: np.ndarray, light_px: np.ndarray,
                       end_offset: float = 0.95, lumen_lead: float = 0.55, beyond_light: float = 0.3,
                       max_px: float = 120.0) -> np.ndarray:
    """``main`` (a uint8 bar mask) carried into the probe's end where it runs under it and does
    not come out: the tip is then somewhere beneath the probe, and the middle of the hidden span
    along the bar is the guess with the least worst error. The bar is drawn to that point plus
    ``end_offset`` half-widths (the round end a visible tip would show, which mask → feature
    steps back from)."""
    frame = _bar_frame(main)
    if frame is None:
        return main
    o, d, n, s, half_w = frame
    h, w = main.shape
    steps = np.arange(1.0, max_px)

    def hidden_run(e: np.ndarray, out: np.ndarray) -> float:
        """How far the cut continues beyond the end ``e`` along ``out`` (0: the end is clear of it)."""
        q = np.rint(e + steps[:, None] * out).astype(int)
        ok = (q[:, 0] >= 0) & (q[:, 0] < w) & (q[:, 1] >= 0) & (q[:, 1] < h)
        inside = np.zeros(len(steps), bool)
        inside[ok] = cut[q[ok, 1], q[ok, 0]]
        if not inside[:4].any():
            return 0.0
        first = int(np.argmax(inside))
        gone = np.flatnonzero(~inside[first:])
        return float(steps[first + gone[0]] if gone.size else steps[-1])

    runs = [(hidden_run(o + s.max() * d, d), d, s.max()), (hidden_run(o + s.min() * d, -d), -d, s.min())]
    run, out, s_end = max(runs, key=lambda x: x[0])
    if run <= 0.0:
        return main
    e = o + s_end * d
    rim = beyond_lumen_px(main, value, o, d, s_end, half_w)
    if rim is not None:
        # The bevel shows: the tip is ~0.76 radii past the lumen's far edge (less the
        # foreshortening), so the cut has hidden what of that is not in view.
        tip = max(lumen_lead * half_w - rim, -end_offset * half_w)
    else:
        # Hidden: under the glowing end if the bar runs there (the needle works beneath the
        # light), else the middle of the hidden span.
        along = float((np.asarray(light_px) - e) @ out)
        tip = along + beyond_light * half_w if 0.0 < along <= run else 0.5 * run
    end = tip + end_offset * half_w  # where the bar's round end must be for that tip
    if end <= 0.0:
        return main
    result = main.copy()
    a, b = e - half_w * out, e + (end - half_w) * out  # a thick line's round end adds a half-width
    cv2.line(result, tuple(int(round(x)) for x in a), tuple(int(round(x)) for x in b), 1,
             max(int(round(2 * half_w)), 1))
    return result
