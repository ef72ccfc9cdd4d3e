"""The needle tip's height above the retina from image cues, with honest error bars.

Near the retina the tip–shadow gap g (px) is about proportional to the tip's clearance h (its
distance to the retina, R − |tip|): g ≈ k·h. k is not known in advance (it depends on where the
light is), so it is measured: a pure axial move of ΔR mm brings the tip δ·ΔR closer to the retina
and changes the gap by −q·ΔR, so k = q/δ. δ is not just sin θv: the retina is a bowl, so moving
along the axis also moves over a rising or falling retina. δ = −(axis · tip)/R, the axis from the
needle's image direction and θv (s·cos θv is the tip's image motion per mm of insertion, s the
calibrated scale), the tip from its image position over the calibrated eye centre.

Nothing here rests on one noisy number:
- q is a least-squares fit over several pure axial moves, each with its own error; its standard
  error comes from the scatter of the moves (which the robot's step error inflates) and is never
  below what the measured image noise implies (see :mod:`app.control.gap`);
- the gap is Kalman-filtered over frames, predicted through each commanded move, so a still or
  slowly moving tip is averaged over many frames while a clean image is taken as it is;
- every bound is one-sided and conservative: ``h_low`` uses the lower gap bound and the upper
  gain bound, ``h_high`` the reverse.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

Z_GAP = 2.5  # one-sided standard errors taken off the filtered gap
Z_GAIN = 2.0  # ... added to the gain q
MIN_PROBE_SAMPLES = 2  # one move cannot show the robot's step error; two can
TRUSTED_REL_SE = 0.12  # q is trusted once its standard error is this small relative to itself
COS_REL_MARGIN = 0.04  # perspective and the fit's lag in s·cos θv
MAX_SAMPLES = 30
MODEL_REL = 0.12  # what a noise-free fit still misses (g ∝ h and the descent rate are models): ~10 % seen


@dataclass(frozen=True)
class HeightBounds:
    h_mm: float
    h_low_mm: float
    h_high_mm: float
    k_px_per_mm: float
    k_high_px_per_mm: float


class GapFilter:
    """1-D Kalman filter on the gap: predicted through each move, corrected by each frame."""

    def __init__(self) -> None:
        self.reset()

    def reset(self) -> None:
        self.gap_px: float | None = None
        self.var_px2 = 0.0

    def predict(self, change_px: float, sd_px: float) -> None:
        if self.gap_px is not None:
            self.gap_px += change_px
            self.var_px2 += sd_px * sd_px

    def update(self, gap_px: float, noise_px: float) -> None:
        r = noise_px * noise_px
        if self.gap_px is None or r <= 1e-12:
            self.gap_px, self.var_px2 = gap_px, r
            return
        gain = self.var_px2 / (self.var_px2 + r)
        self.gap_px += gain * (gap_px - self.gap_px)
        self.var_px2 *= 1.0 - gain

    @property
    def sd_px(self) -> float:
        return math.sqrt(self.var_px2)


class GainFit:
    """q (gap px per mm of insertion) from one run of consecutive pure axial moves.

    The gap is regressed on the commanded cumulative insertion over the run: the command is known
    exactly, so image noise only scatters the gap (averaged over the run's frames) and the robot's
    step error shows up as scatter too, widening the standard error instead of biasing q. A move
    that is not purely axial ends the run; its fit stays usable while the gap is near it.
    """

    def __init__(self) -> None:
        self.reset()

    def reset(self) -> None:
        self.run: list[tuple[float, float]] = []  # (cumulative commanded insertion mm, gap px)
        self.open = False
        self.moves = 0

    def add_move(self, dr_mm: float, gap_before_px: float, gap_after_px: float) -> None:
        if not self.open:
            self.run, self.moves, self.open = [(0.0, gap_before_px)], 0, True
        x = self.run[-1][0] + dr_mm
        self.run.append((x, gap_after_px))
        self.moves += 1
        del self.run[:-MAX_SAMPLES]

    def close(self) -> None:
        self.open = False

    def fit(self, gap_px: float | None, noise_px: float, abs_tol_px: float) -> tuple[float, float, int] | None:
        """(q, its standard error, moves in the run), or None without a run near this gap."""
        pts = self.run
        if len(pts) < 2 or gap_px is None:
            return None
        lo, hi = min(g for _, g in pts), max(g for _, g in pts)
        tol = 0.25 * abs(gap_px) + abs_tol_px
        if not lo - tol <= gap_px <= hi + tol:
            return None
        line = line_fit(pts, noise_px)
        if line is None:
            return None
        slope, se, _ = line
        return -slope, se, self.moves


def line_fit(pts, noise_px: float) -> tuple[float, float, float] | None:
    """The least-squares slope of ``(x, y)`` points, its standard error (the residual scatter, never
    below the measured noise ``noise_px`` in y) and the spread Σ(x − x̄)²; None when x does not vary."""
    n = len(pts)
    mx, my = sum(x for x, _ in pts) / n, sum(g for _, g in pts) / n
    sxx = sum((x - mx) ** 2 for x, _ in pts)
    if sxx <= 1e-12:
        return None
    slope = sum((x - mx) * (g - my) for x, g in pts) / sxx
    floor = noise_px * noise_px
    if n >= 3:
        resid = sum((g - my - slope * (x - mx)) ** 2 for x, g in pts) / (n - 2)
        var = max(resid, floor)
    else:
        var = floor
    return slope, math.sqrt(var / sxx), sxx


def descent_rate(motion_ratio: float, tip_px: tuple[float, float], dir_px: tuple[float, float],
                 centre_px: tuple[float, float], s_px_per_mm: float, radius_mm: float,
                 camera_height_mm: float = 50.0) -> float:
    """δ: how much closer to the retina 1 mm of insertion takes the tip (image y is down).

    ``motion_ratio`` is the tip's image motion per mm of insertion over the scale s. The camera
    sees a descending tip move toward the image centre too (perspective), so the image shows
    w = a_xy + p_xy·a_z/Z (a the axis, p the tip, Z its depth from the camera), not a_xy: the axis
    is solved back from w (a few fixed-point steps on a_z = −√(1 − |a_xy|²)).
    """
    x = (tip_px[0] - centre_px[0]) / s_px_per_mm
    y = -(tip_px[1] - centre_px[1]) / s_px_per_mm
    z = -math.sqrt(max(radius_mm * radius_mm - x * x - y * y, 0.25 * radius_mm * radius_mm))
    depth = camera_height_mm - z
    wx, wy = motion_ratio * dir_px[0], -motion_ratio * dir_px[1]
    az = -math.sqrt(max(1.0 - min(motion_ratio, 0.98) ** 2, 0.0))  # the needle points down
    for _ in range(4):
        ax, ay = wx - x * az / depth, wy - y * az / depth
        az = -math.sqrt(max(1.0 - min(ax * ax + ay * ay, 0.98**2), 0.0))
    ax, ay = wx - x * az / depth, wy - y * az / depth
    return (ax * x + ay * y + az * z) / radius_mm


def rate_bounds(cos: tuple[float, float, float], tip_px: tuple[float, float], dir_px: tuple[float, float],
                centre_px: tuple[float, float], s_px_per_mm: float, radius_mm: float,
                camera_height_mm: float = 50.0) -> tuple[float, float, float]:
    """(δ, a lower and an upper bound) over the range of the motion ratio; never below a small rate."""
    rates = [max(descent_rate(c, tip_px, dir_px, centre_px, s_px_per_mm, radius_mm, camera_height_mm), 0.05)
             for c in cos]
    return rates[0], min(rates), max(rates)


def cos_bounds(tip_px_per_mm: float, image_px_per_mm: float, tip_rel_se: float) -> tuple[float, float, float]:
    """(cos θv, a lower and an upper bound) from the tip's image motion per mm of insertion."""
    c = min(max(tip_px_per_mm / image_px_per_mm, 0.15), 0.98)
    rel = COS_REL_MARGIN + 2.0 * tip_rel_se
    return c, max(c * (1.0 - rel), 0.1), min(c * (1.0 + rel), 0.98)


def height_bounds(gap: GapFilter, noise_px: float, fit: tuple[float, float, int] | None,
                  rate: tuple[float, float, float], motion_rel_sd: float = 0.0) -> HeightBounds | None:
    """h with its one-sided bounds, or None while there is no gain measurement or no gap.

    ``motion_rel_sd``: the robot's relative step error as the image shows it. A probe's moves may
    all overshoot alike (a few moves cannot show that in their scatter), so q's bounds widen by it.
    """
    if fit is None or gap.gap_px is None:
        return None
    q, se, moves = fit
    if q <= 0.5:
        return None
    d, d_lo, d_hi = rate
    robot = Z_GAIN * motion_rel_sd / math.sqrt(max(moves, 1))
    k = q / d
    k_hi = (q + Z_GAIN * se) * (1.0 + robot) * (1.0 + MODEL_REL) / d_lo
    k_lo = max(q - Z_GAIN * se, 0.25 * q) * max(1.0 - robot, 0.25) / ((1.0 + MODEL_REL) * d_hi)
    sd = math.hypot(gap.sd_px, 0.0)
    g = gap.gap_px
    return HeightBounds(g / k, max(g - Z_GAP * sd, 0.0) / k_hi, (g + Z_GAP * sd) / k_lo, k, k_hi)


def trusted(fit: tuple[float, float, int] | None) -> bool:
    return fit is not None and fit[2] >= MIN_PROBE_SAMPLES and fit[0] > 0.5 and fit[1] <= TRUSTED_REL_SE * fit[0]
