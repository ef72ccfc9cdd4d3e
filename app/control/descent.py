"""Does a tip–shadow gap shrink with the height as the tip's own shadow must? The retina shield's
test against a shadow end that stands still while the needle comes down.

The needle tip P, its shadow S and the light tip L are collinear, and for a point light at height H
over a flat retina seen from above ``q = gap / (LP + gap) = h / H`` (h the tip's height, LP the
light tip to needle tip in the image). On the curved retina H is an effective height, and between
two tip positions it changes the less the nearer they are sideways: the one's H over the other's
stayed within 1.11, 1.21, 1.28 and 1.37 (either way) with the tips at most 1, 2, 3 and 4 mm apart
sideways (exact projections in 300 scenes, ``python -m app.eval.gain_spread --pairs``). So for two
readings, ``q_low / q_high`` lies within ρ(d)^±1 of ``h_low / h_high`` (:func:`ratio_allowance`).

The heights come from the robot's joints through the registered eye: ``h = c + r + e``, with c the
registered clearance, r the shaft radius and e the registration's offset, unknown but the same for
nearby tips (to the centre tolerance's slack per mm) and at most the eye's tolerance. Each pair of
readings then bounds e from one side or both. The check keeps the interval of offsets that every
reading so far allows; the tip's own shadow leaves the true offset in it, or near it with an image
perception's steady error (``OFFSET_MISS_MM``). A reading that would empty it by more than that is
not the tip's shadow (or an earlier one was not): the shield does not trust it and
does not remember it, nor any later reading under the same light (:attr:`DescentCheck.caught`).
A shadow end that stands still while the needle comes down needs a larger
offset the lower the needle goes, while the earlier descent, where the gap did shrink, pinned the
offset near its true value. A moved light casts other shadows, so the readings are forgotten then;
the offsets, the eye's, are kept.

A light placement after the approach's first has no readings below its own to test them against,
and the offsets may have been walked up by standing readings not yet refused; a standing end the
perception keeps reading stands under the next light too. So under any later placement
(:attr:`DescentCheck.moved`), and for the rest of an approach in which a reading was refused
(:attr:`DescentCheck.doubted`), readings are tested and remembered, but each is trusted only if it
and another of them at most ``PROOF_BAND_MM`` away show the gap shrinking with the descent by more
than both readings' noise, which no standing end does (:attr:`DescentCheck.proof_needed`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

NEAR_XY_MM = 4.0  # readings compared: those taken with the tips this near sideways (view axis z)
MIN_APART_MM = 0.1  # and this far apart in registered clearance (less the slack): nearer, noise rules
# ρ(d): the most the light's effective height may differ (either way) between tips d mm apart sideways
RATIO_BASE = 1.15
RATIO_PER_MM = 0.1
Z_NOISE = 3.0  # noise deviations allowed on each gap
NOISE_FLOOR_PX = 0.5  # the least deviation taken: a steady reading can still be off
# How far the offsets the readings allow may miss the true one: the shares' model and a perception's
# steady error (a yolo descent pinned it to within 0.05–0.08 mm of the truth, on the wrong side).
OFFSET_MISS_MM = 0.2
MEMORY_CLEARANCE_MM = 3.0  # readings tested and remembered up to this registered clearance (ρ measured there)
MEMORY_FRAMES = 2000
# Where proof is needed, a reading is trusted only with the gap shown shrinking between it and one at
# most this far from it in registered clearance: a standing end reads shorter than the tip's shadow did
# higher up, so a pair far apart would let it pass well below where the two part.
PROOF_BAND_MM = 0.3


@dataclass(frozen=True)
class DescentReading:
    """One trusted frame as the descent test needs it."""

    tip_mm: np.ndarray
    clearance_reg_mm: float  # the registered eye's clearance at the frame's pose
    gap_px: float
    light_run_px: float  # LP: the light tip to the needle tip in the image
    sigma_px: float  # the gap's per-frame noise
    excess_px: float  # how much longer the perception may read the gap


def ratio_allowance(sideways_mm):
    """ρ(d): the most one tip's effective light height may exceed the other's, d mm apart sideways
    (above the largest seen at each distance)."""
    return RATIO_BASE + RATIO_PER_MM * sideways_mm


def _share(gap_px: float, light_run_px: float) -> float:
    """gap / (LP + gap): the tip's height over the light's, for a point light over a flat retina."""
    gap_px = max(gap_px, 0.0)
    total = light_run_px + gap_px
    return gap_px / total if total > 0.0 else 0.0


def _offsets_at_least(c_high, c_low, ratio, radius_mm):
    """Lower and upper bounds on the offsets e with ``(c_low + r + e) ≥ ratio · (c_high + r + e)``
    (arrays; ±inf where a side is free, lower > upper where none is)."""
    a, k = ratio * (c_high + radius_mm) - (c_low + radius_mm), 1.0 - ratio
    with np.errstate(divide="ignore", invalid="ignore"):
        lower = np.where(k > 0, a / k, np.where((k == 0) & (a > 0), np.inf, -np.inf))
        upper = np.where(k < 0, a / k, np.inf)
    return lower, upper


def _offsets_at_most(c_high, c_low, ratio, radius_mm):
    """The same for ``(c_low + r + e) ≤ ratio · (c_high + r + e)``."""
    b, m = ratio * (c_high + radius_mm) - (c_low + radius_mm), 1.0 - ratio
    with np.errstate(divide="ignore", invalid="ignore"):
        upper = np.where(m > 0, b / m, np.where((m == 0) & (b < 0), -np.inf, np.inf))
        lower = np.where(m < 0, b / m, -np.inf)
    return lower, upper


class DescentCheck:
    """Remembers the readings of the present light placement, and the registration offsets they allow."""

    def __init__(self, shaft_radius_mm: float, height_tol_mm: float, slack_rel: float) -> None:
        self.shaft_radius_mm = shaft_radius_mm
        self.height_tol_mm = height_tol_mm  # |e|: how far the true clearance may be from the registered
        self.slack_rel = slack_rel  # how much e may change per mm the tip moves
        self.refused = 0
        self.reset()

    def reset(self) -> None:
        """A new approach: forget the readings and the offsets they allowed."""
        self._lower: tuple[float, np.ndarray | None] = (-self.height_tol_mm, None)
        self._upper: tuple[float, np.ndarray | None] = (self.height_tol_mm, None)
        self.doubted = False  # a reading of this approach was refused: each later one needs proof
        self._kept_any = False  # a reading of this approach was remembered
        self.light_moved()

    def light_moved(self) -> None:
        """The light moved: its height and place change the shares, so the readings are forgotten.
        The registration offsets they allowed are the eye's, not the light's: they are kept."""
        # One row per remembered reading (tip x, y, z mm, registered clearance mm, q_low, q_high), a
        # ring: once full the oldest is overwritten (the test is over all rows, in any order).
        self._rows = np.empty((MEMORY_FRAMES, 6))
        self._kept = 0
        self.caught = False  # a reading of this light placement was refused
        self.moved = self._kept_any  # a light placement after the approach's first: its readings need proof

    @property
    def proof_needed(self) -> bool:
        """Whether each reading must show the gap shrinking near it to be trusted: in doubt, and under
        any light placement after the approach's first (its readings start with none below them)."""
        return self.doubted or self.moved

    @property
    def remembered(self) -> int:
        """How many readings of the present light placement are remembered."""
        return min(self._kept, MEMORY_FRAMES)

    def offsets_mm(self, tip_mm: np.ndarray) -> tuple[float, float]:
        """The registration offsets (true less registered clearance, mm) still allowed at ``tip_mm``."""
        (lo, lo_tip), (hi, hi_tip) = self._lower, self._upper
        lo = lo if lo_tip is None else lo - self.slack_rel * float(np.linalg.norm(tip_mm - lo_tip))
        hi = hi if hi_tip is None else hi + self.slack_rel * float(np.linalg.norm(tip_mm - hi_tip))
        return max(lo, -self.height_tol_mm), min(hi, self.height_tol_mm)

    def highest_offset_mm(self, tip_mm: np.ndarray) -> float:
        """The largest registration offset at ``tip_mm`` the readings allow, their miss included."""
        return min(self.offsets_mm(tip_mm)[1] + OFFSET_MISS_MM, self.height_tol_mm)

    def follows(self, r: DescentReading) -> bool:
        """Whether ``r`` is to be trusted: it leaves an offset that every remembered reading allows (to
        ``OFFSET_MISS_MM``), and one that does is remembered and narrows the interval. Once one is
        refused, no later reading of the same light placement follows (the shadow end seen is not the
        tip's, and a standing end read a little higher after each retraction would pass again). Where
        proof is needed (:attr:`proof_needed`), one that follows is remembered but trusted only with a
        reading at most ``PROOF_BAND_MM`` from it showing the gap shrinking."""
        if self.caught:
            return False
        if r.clearance_reg_mm > MEMORY_CLEARANCE_MM:  # above where ρ was measured: neither tested nor kept
            return True
        z = Z_NOISE * max(r.sigma_px, NOISE_FLOOR_PX)
        q_low = _share(r.gap_px - r.excess_px - z, r.light_run_px)
        q_high = _share(r.gap_px + z, r.light_run_px)
        lo, hi = self.offsets_mm(r.tip_mm)
        lo = max(lo, -(r.clearance_reg_mm + self.shaft_radius_mm))  # the tip is above the retina
        shrank = False
        if self._kept:
            rows = self._rows[:self.remembered]
            tips, clear, m_low, m_high = rows[:, :3], rows[:, 3], rows[:, 4], rows[:, 5]
            side = np.hypot(tips[:, 0] - r.tip_mm[0], tips[:, 1] - r.tip_mm[1])
            slack = self.slack_rel * np.linalg.norm(tips - r.tip_mm, axis=1)
            rho = ratio_allowance(side)
            use = (side <= NEAR_XY_MM) & (np.abs(clear - r.clearance_reg_mm) - slack >= MIN_APART_MM)
            if use.any():
                # Each pair as (higher, lower), the offset taken at the new reading's tip: the other's
                # differs by up to the slack, so its clearance is moved by that, the way that allows more.
                mem_higher = clear > r.clearance_reg_mm
                away = np.where(mem_higher, slack, -slack)  # moving the other's clearance this way loosens
                share_lo_low = np.where(mem_higher, q_low, m_low)
                share_lo_high = np.where(mem_higher, q_high, m_high)
                share_hi_low = np.where(mem_higher, m_low, q_low)
                share_hi_high = np.where(mem_higher, m_high, q_high)
                # h_low / h_high ≥ (q_low / q_high) / ρ at the least, ≤ ρ (q_low / q_high) at the most.
                ratio_min = share_lo_low / (rho * np.maximum(share_hi_high, 1e-9))
                ratio_max = rho * share_lo_high / np.maximum(share_hi_low, 1e-9)
                pairs = []
                for ratio, bounds, shift in ((ratio_min, _offsets_at_least, -away), (ratio_max, _offsets_at_most, away)):
                    other = clear + shift
                    c_high = np.where(mem_higher, other, r.clearance_reg_mm)
                    c_low = np.where(mem_higher, r.clearance_reg_mm, other)
                    pairs.append(bounds(c_high, c_low, ratio, self.shaft_radius_mm))
                lower = np.maximum(pairs[0][0], pairs[1][0])[use]
                upper = np.minimum(pairs[0][1], pairs[1][1])[use]
                lo = max(lo, float(lower.max()))
                hi = min(hi, float(upper.min()))
                # The lower reading's largest share under the higher one's smallest, the two at most
                # PROOF_BAND_MM apart: the gap shrank where the needle is (asked only where proof is
                # needed: the first light of an approach with no refusal trusts what the pairs allow).
                if self.proof_needed:
                    near = np.abs(clear - r.clearance_reg_mm) + slack <= PROOF_BAND_MM
                    shrank = bool(np.any(use & near & (share_lo_high < share_hi_low)))
        if lo > hi + OFFSET_MISS_MM:
            self.refused += 1
            self.caught = self.doubted = True
            return False
        tip = np.asarray(r.tip_mm, dtype=float)
        if lo > self._lower[0] or self._lower[1] is None:
            self._lower = (lo, tip)
        if hi < self._upper[0] or self._upper[1] is None:
            self._upper = (hi, tip)
        self._rows[self._kept % MEMORY_FRAMES] = (*tip, r.clearance_reg_mm, q_low, q_high)
        self._kept += 1
        self._kept_any = True
        return shrank or not self.proof_needed
