"""eyels+'s view of the tip height: the pieces of :mod:`app.control.height`, fed once per frame.

It learns from what the last command did to the image: a pure axial move is one sample of the
gain q (gap px per mm of insertion); every move predicts the gap's change for the Kalman filter.

The gain is fitted to the gap relative to the light-to-tip distance LP in the image, ρ = gap/LP:
light, tip and shadow are collinear, so ρ ≈ h/(H − h) with H the light's height above the
retina, which does not depend on where the tip is seen. The plain gap does: with the light almost
over the tip (small LP) it changes with every sideways move, and a gain fitted to it is wrong.
"""

from __future__ import annotations

import math

from app.control.config import ControllerConfig
from app.control.gap import GapNoise, GapReading, read_gap
from app.control.height import (
    Z_GAP,
    GainFit,
    GapFilter,
    HeightBounds,
    cos_bounds,
    height_bounds,
    rate_bounds,
    trusted,
)
from app.control.overlap import light_tip_distance_px
from app.perception.features import Features
from app.sim.state import NeedleCommand

PREDICT_REL_SD = 0.35  # how far off a predicted gap change may be (relative), and at least:
PREDICT_MIN_SD_PX = 0.5
# A measured gain stays usable below where it was measured: k ≈ LP/(H − h) (LP the light-to-tip
# distance in the image, H the light's height) only falls as the tip descends, so k/LP measured
# higher up bounds k lower down. Carried, it gets this margin for the model's own error.
CARRY_MARGIN = 1.1
MAX_RHO = 0.12  # "near the retina": gap/LP ≈ h/H this small, where g ∝ h holds well
MEASURE_MAX_RHO = 1.0  # no gain is measured higher up than this (the tip halfway to the light)
CARRY_MAX_PX = 120.0  # ... within this distance (image) of where it was measured


class TipHeight:
    def __init__(self, config: ControllerConfig) -> None:
        self.config = config
        self.noise = GapNoise()
        self.gap = GapFilter()
        self.gain = GainFit()
        self.reset()

    def reset(self) -> None:
        self.noise.reset()
        self.gap.reset()
        self.gain.reset()
        self.reading: GapReading | None = None
        self._last_reading: GapReading | None = None
        self.cos = (0.7, 0.6, 0.8)
        self.rate = (0.7, 0.6, 0.8)  # δ, clearance lost per mm of insertion, and its bounds
        self._fit: tuple[float, float, int] | None = None
        self.motion_rel_sd = 0.0
        self._ratio: tuple[float, float] | None = None  # (k/LP, k_high/LP) of the last trusted fit
        self._ratio_at_px: tuple[float, float] | None = None  # where the tip was seen then
        self._lp_px: float | None = None
        self._prev_lp_px: float | None = None
        self._tip_px: tuple[float, float] | None = None

    @property
    def sigma_px(self) -> float:
        return self.noise.sigma_px

    def observe(self, f: Features, cmd: NeedleCommand | None, predicted_change_px: float,
                tip_px_per_mm: float, tip_rel_se: float, motion_rel_sd: float = 0.0) -> None:
        """This frame, after ``cmd`` (the move since the last frame, None on the first)."""
        r = read_gap(f)
        prev, self._last_reading = self._last_reading, r
        self._prev_lp_px = self._lp_px
        self._lp_px = None if f.needle_tip_px is None else max(light_tip_distance_px(f), 1.0)
        self._tip_px = None if f.needle_tip_px is None else (float(f.needle_tip_px[0]), float(f.needle_tip_px[1]))
        self.reading = r
        self.motion_rel_sd = motion_rel_sd
        c = self.config
        self.cos = cos_bounds(tip_px_per_mm, c.image_px_per_mm, tip_rel_se)
        if self._tip_px is not None and f.needle_line is not None:
            d = f.needle_line.direction
            self.rate = rate_bounds(self.cos, self._tip_px, (float(d[0]), float(d[1])), c.eye_centre_px,
                                    c.image_px_per_mm, c.eye_radius_mm, c.camera_height_mm)
        if r is None:
            self.gap.reset()  # a shadow that comes back may be anywhere
            self._fit = None
            return
        sigma = self.noise.update(r)
        moved = cmd is not None and not cmd.is_zero()
        fit_before = self._fit_px(self.gap.gap_px)
        axial = moved and cmd.dv_deg == 0.0 and cmd.dh_deg == 0.0 and prev is not None and self._prev_lp_px
        if axial and max(prev.gap_px / self._prev_lp_px, r.gap_px / self._lp_px) <= MEASURE_MAX_RHO:
            self.gain.add_move(cmd.dr_mm, prev.gap_px / self._prev_lp_px, r.gap_px / self._lp_px)
        elif moved:
            self.gain.close()
        if moved:
            change = predicted_change_px
            if fit_before is not None and cmd.dv_deg == 0.0:
                change = -fit_before[0] * cmd.dr_mm
            self.gap.predict(change, PREDICT_REL_SD * abs(change) + PREDICT_MIN_SD_PX)
        self.gap.update(r.gap_px, sigma)
        self._fit = self._fit_px(self.gap.gap_px)
        b = self.bounds() if self.trusted else None
        if b is not None:
            self._ratio = (b.k_px_per_mm / self._lp_px, b.k_high_px_per_mm / self._lp_px)
            self._ratio_at_px = self._tip_px

    def _fit_px(self, gap_px: float | None) -> tuple[float, float, int] | None:
        """The ρ fit, in px of gap at the present LP."""
        lp = self._lp_px
        if gap_px is None or lp is None:
            return None
        sigma = self.noise.sigma_px
        fit = self.gain.fit(gap_px / lp, sigma / lp, (2.0 + 2.0 * sigma) / lp)
        if fit is None:
            return None
        # ρ = h/(H − h) is slightly convex: its local slope overstates ρ/h by (1 + ρ).
        scale = lp / (1.0 + max(gap_px, 0.0) / lp)
        return fit[0] * scale, fit[1] * scale, fit[2]

    @property
    def near_retina(self) -> bool:
        """Near enough for a gain measurement to mean something (ρ = gap/LP small)."""
        r, lp = self.reading, self._lp_px
        return r is not None and lp is not None and r.gap_px / lp <= MAX_RHO

    @property
    def fit(self) -> tuple[float, float, int] | None:
        return self._fit

    @property
    def trusted(self) -> bool:
        return trusted(self._fit)

    def bounds(self) -> HeightBounds | None:
        return height_bounds(self.gap, self.noise.sigma_px, self._fit, self.rate, self.motion_rel_sd)

    def carried(self) -> HeightBounds | None:
        """Bounds from the fresh fit when trusted, else from the last trusted one carried down here
        (a lower bound only: ``h_high_mm`` is infinite, so nothing lands on it)."""
        if self.trusted:
            return self.bounds()
        if self._ratio is None or self._lp_px is None or self.gap.gap_px is None or self._tip_px is None:
            return None
        at = self._ratio_at_px
        if at is None or math.hypot(self._tip_px[0] - at[0], self._tip_px[1] - at[1]) > CARRY_MAX_PX:
            return None  # measured over another part of the (curved) retina
        k, k_hi = (CARRY_MARGIN * v * self._lp_px for v in self._ratio)
        g, sd = self.gap.gap_px, self.gap.sd_px
        return HeightBounds(g / k, max(g - Z_GAP * sd, 0.0) / k_hi, math.inf, k, k_hi)

    def k_high(self) -> float | None:
        """An upper bound on the gap per mm of height: measured here, or carried from above."""
        b = self.carried()
        return None if b is None else b.k_high_px_per_mm

    def descent_high(self) -> float:
        """Clearance lost per mm of insertion, upper bound."""
        return self.rate[2]

    def lever_high_mm(self, f: Features) -> float | None:
        """The trocar-to-tip distance, upper bound: a ΔV rotation of 1 rad moves the tip this far."""
        if f.needle_trocar_px is None or f.needle_tip_px is None:
            return None
        return 1.1 * math.hypot(*(f.needle_tip_px - f.needle_trocar_px)) / (self.config.image_px_per_mm * self.cos[1])
