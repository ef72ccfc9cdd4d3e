"""eyels+'s view of the tip height: the pieces of :mod:`app.control.height`, fed once per frame.

It learns from what the last command did to the image: a pure axial move is one sample of the
gain q (gap px per mm of insertion); every move predicts the gap's change for the Kalman filter.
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
    trusted,
)
from app.perception.features import Features
from app.sim.state import NeedleCommand

PREDICT_REL_SD = 0.35  # how far off a predicted gap change may be (relative), and at least:
PREDICT_MIN_SD_PX = 0.5
# A measured gain stays usable below where it was measured: k ≈ LP/(H − h) (LP the light-to-tip
# distance in the image, H the light's height) only falls as the tip descends, so k/LP measured
# higher up bounds k lower down. Carried, it gets this margin for the model's own error.
CARRY_MARGIN = 1.1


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
        self._fit: tuple[float, float, int] | None = None
        self.motion_rel_sd = 0.0
        self._ratio: tuple[float, float] | None = None  # (k/LP, k_high/LP) of the last trusted fit
        self._lp_px: float | None = None

    @property
    def sigma_px(self) -> float:
        return self.noise.sigma_px

    def observe(self, f: Features, cmd: NeedleCommand | None, predicted_change_px: float,
                tip_px_per_mm: float, tip_rel_se: float, motion_rel_sd: float = 0.0) -> None:
        """This frame, after ``cmd`` (the move since the last frame, None on the first)."""
        r = read_gap(f)
        prev, self._last_reading = self._last_reading, r
        self._lp_px = None if f.needle_tip_px is None else max(math.hypot(*(f.needle_tip_px - f.light_tip_px)), 1.0)
        self.reading = r
        self.motion_rel_sd = motion_rel_sd
        self.cos = cos_bounds(tip_px_per_mm, self.config.image_px_per_mm, tip_rel_se)
        if r is None:
            self.gap.reset()  # a shadow that comes back may be anywhere
            self._fit = None
            return
        sigma = self.noise.update(r)
        moved = cmd is not None and not cmd.is_zero()
        fit_before = self.gain.fit(self.gap.gap_px, sigma)
        if moved and cmd.dv_deg == 0.0 and cmd.dh_deg == 0.0 and prev is not None:
            self.gain.add_move(cmd.dr_mm, prev.gap_px, r.gap_px)
        elif moved:
            self.gain.close()
        if moved:
            change = predicted_change_px
            if fit_before is not None and cmd.dv_deg == 0.0:
                change = -fit_before[0] * cmd.dr_mm
            self.gap.predict(change, PREDICT_REL_SD * abs(change) + PREDICT_MIN_SD_PX)
        self.gap.update(r.gap_px, sigma)
        self._fit = self.gain.fit(self.gap.gap_px, sigma)
        b = self.bounds() if self.trusted else None
        if b is not None:
            self._ratio = (b.k_px_per_mm / self._lp_px, b.k_high_px_per_mm / self._lp_px)

    @property
    def fit(self) -> tuple[float, float, int] | None:
        return self._fit

    @property
    def trusted(self) -> bool:
        return trusted(self._fit)

    def bounds(self) -> HeightBounds | None:
        return height_bounds(self.gap, self.noise.sigma_px, self._fit, self.cos, self.motion_rel_sd)

    def carried(self) -> HeightBounds | None:
        """Bounds from the fresh fit when trusted, else from the last trusted one carried down here
        (a lower bound only: ``h_high_mm`` is infinite, so nothing lands on it)."""
        if self.trusted:
            return self.bounds()
        if self._ratio is None or self._lp_px is None or self.gap.gap_px is None:
            return None
        k, k_hi = (CARRY_MARGIN * v * self._lp_px for v in self._ratio)
        g, sd = self.gap.gap_px, self.gap.sd_px
        return HeightBounds(g / k, max(g - Z_GAP * sd, 0.0) / k_hi, math.inf, k, k_hi)

    def k_high(self) -> float | None:
        """An upper bound on the gap per mm of height: measured here, or carried from above."""
        b = self.carried()
        return None if b is None else b.k_high_px_per_mm

    def sin_v_high(self) -> float:
        c_lo = self.cos[1]
        return (1.0 - c_lo * c_lo) ** 0.5
