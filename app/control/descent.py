"""Does a tip–shadow gap shrink with the height as the tip's own shadow must? The retina shield's
test against a shadow end that stands still while the needle comes down.

The needle tip P, its shadow S and the light tip L are collinear, and for a point light at height H
over a flat retina seen from above ``q = gap / (LP + gap) = h / H`` (h the tip's height, LP the
light tip to needle tip in the image). On the curved retina H is an effective height, and between
two tip positions it changes the less the nearer they are sideways: the higher tip's H over the
lower's reached 1.08, 1.16, 1.25 and 1.35 with the tips at most 1, 2, 3 and 4 mm apart sideways
(exact projections in 300 scenes, ``python -m app.eval.gain_spread --pairs``). So a reading taken
after the needle came down by Δh must show ``q_now / q_then ≤ ρ(d) · h_now / (h_now + Δh)``, with
ρ(d) = 1.1 + 0.1 per mm sideways (:func:`ratio_allowance`). The registered eye bounds both heights from
the robot's joints whatever the image shows: h_now from above (the registration's tolerance) and Δh
from below (the registered loss less the centre's slack). A reading that breaks this against any
earlier one, beyond its noise and the perception's calibrated excess, is not the tip's shadow (or an
earlier one was not): the shield does not trust it and does not remember it.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass

import numpy as np

NEAR_XY_MM = 4.0  # earlier readings compared: those taken with the tip this near sideways (view axis z)
MIN_DROP_MM = 0.3  # and at least this much higher (registered, less the slack): below it noise rules
# ρ(d): how much more the light's effective height may be at the higher tip, d mm sideways of the lower
RATIO_BASE = 1.1
RATIO_PER_MM = 0.1
Z_NOISE = 3.0  # noise deviations allowed on each of the two gaps
MEMORY_CLEARANCE_MM = 3.0  # readings remembered up to this registered clearance (where ρ was measured)
MEMORY_FRAMES = 2000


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
    """ρ(d): the most the higher tip's effective light height may exceed the lower's (0.1 above the
    largest seen at each distance)."""
    return RATIO_BASE + RATIO_PER_MM * sideways_mm


def _share(gap_px: float, light_run_px: float) -> float:
    """gap / (LP + gap): the tip's height over the light's, for a point light over a flat retina."""
    gap_px = max(gap_px, 0.0)
    total = light_run_px + gap_px
    return gap_px / total if total > 0.0 else 0.0


class DescentCheck:
    """Remembers the readings of the present light placement and tests each new one against them."""

    def __init__(self, shaft_radius_mm: float, height_tol_mm: float, slack_rel: float) -> None:
        self.shaft_radius_mm = shaft_radius_mm
        self.height_tol_mm = height_tol_mm  # the true clearance may exceed the registered one by this
        self.slack_rel = slack_rel  # the registered loss of clearance is right to this per mm moved
        self.refused = 0
        self._tips: deque[np.ndarray] = deque(maxlen=MEMORY_FRAMES)
        self._clear: deque[float] = deque(maxlen=MEMORY_FRAMES)
        self._share_high: deque[float] = deque(maxlen=MEMORY_FRAMES)

    def reset(self) -> None:
        """The light moved (its height and place change the shares): forget the readings."""
        self._tips.clear()
        self._clear.clear()
        self._share_high.clear()

    def follows(self, r: DescentReading) -> bool:
        """Whether ``r`` shrank with the height as the tip's shadow must against every remembered
        reading; a reading that does is remembered."""
        z = Z_NOISE * r.sigma_px
        if self._tips:
            tips = np.array(self._tips)
            side = np.hypot(tips[:, 0] - r.tip_mm[0], tips[:, 1] - r.tip_mm[1])
            moved = np.linalg.norm(tips - r.tip_mm, axis=1)
            drop = np.array(self._clear) - r.clearance_reg_mm - self.slack_rel * moved
            near = (side <= NEAR_XY_MM) & (drop >= MIN_DROP_MM)
            if near.any():
                height_high = max(r.clearance_reg_mm + self.shaft_radius_mm + self.height_tol_mm, 1e-6)
                allowed = (ratio_allowance(side[near]) * np.array(self._share_high)[near]
                           * height_high / (height_high + drop[near]))
                if _share(r.gap_px - r.excess_px - z, r.light_run_px) > float(allowed.min()):
                    self.refused += 1
                    return False
        if r.clearance_reg_mm <= MEMORY_CLEARANCE_MM:
            self._tips.append(np.asarray(r.tip_mm, dtype=float))
            self._clear.append(r.clearance_reg_mm)
            self._share_high.append(_share(r.gap_px + z, r.light_run_px))
        return True
