"""The retina guard: the last word on every command, for every controller.

Its one job: never let a motion through that could bring the needle to the retina. It sees the
same image features as the controller and keeps its own, deliberately simple, evidence:

- the tip–shadow gap of this frame minus ``Z_FRAME`` times the image noise it measures itself
  (:mod:`app.control.gap`), with no filtering that could lag behind a descending tip, and, with a
  measured gain, minus the perception's calibrated excess (``Features.gap_excess_px``): a bias that
  no frame-to-frame noise shows;
- a gap-per-height gain ``k``: the controller's upper confidence bound when it has measured one
  (``safety_model()``) from a perception whose gap is nearly unbiased, else a fixed, calibrated
  upper bound (``PRIOR_K_PX_PER_MM``, the steepest light ray the trocar geometry allows), which
  makes its floor (~14 px) the paper's σ_app rule.

Rules, in order, each stated in the decision's explanation:
1. the conservative height is at the floor (needle radius + margin): a descending command becomes
   a small retreat (back off and rotate up);
2. the worst-case descent of the command (the robot may overshoot by ``STEP_OVERSHOOT``) would cross
   the floor: its descending part is shrunk to what fits (only when the controller tells the
   needle's elevation; without it rule 1 alone applies, so "paper" is never slowed);
3. the shadow vanished while the tip was near the floor: no descent until it is seen again;
4. the shadow tip seen, near the tip, may not be the tip's, which may be under the needle
   (:func:`~app.control.overlap.maybe_met`): no descent, and rule 3 holds after it;
5. no shadow seen, the tip near the target, and the retina where its shadow must fall too dark to
   show one (:func:`~app.control.overlap.dark_near_target`): no descent (both controllers ask for the
   light there first; this holds for any other).
6. the tip stood still in the image over the last insertions, at a floating target
   (:mod:`app.control.hidden_tip`): the target hides it, and a descending command becomes a small
   retreat, as in rule 1.
A non-descending command (retreat, rotation up, a stop, the landing) always passes unchanged.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

from app.control.base import Controller, Decision, Filter
from app.control.config import ControllerConfig
from app.control.gap import GapNoise, read_gap
from app.control.hidden_tip import TipMotion
from app.control.overlap import dark_near_target, maybe_met
from app.perception.features import Features
from app.sim.state import NeedleCommand

# Gap px per mm of tip height, above what the light geometry gives (the light is placed at an
# incidence tan ≤ 0.45 at the target, app.sim.sampling; 19–30 px/mm seen near the retina). At a true
# gain k it leaves 14 − 0.35·k px at the floor for a gap that image perception reads too long in view:
# classical's and YOLO's (p95 2.5 and 3.1 px, `eyels feat-eval --phase near_shadow`) fit at every gain
# seen. (Features.gap_excess_px, what they declare, is larger: it also covers tips under the needle.)
PRIOR_K_PX_PER_MM = 40.0
MAX_EXCESS_FOR_GAIN_PX = 1.0  # a perception's gap excess (px) above which no measured gain is used
MARGIN_MM = 0.03  # kept between the needle's surface and the retina by the guard alone
Z_FRAME = 3.0  # noise standard deviations taken off one frame's gap
STEP_OVERSHOOT = 0.5  # the robot may move this much more than commanded
NEAR_FLOORS = 2.0  # a shadow lost within this many floors of the tip blocks descents
LOST_MEMORY_FRAMES = 30
MAX_REACH_MM = 24.0  # the longest horizontal lever a ΔV rotation can have, before a trocar estimate


@dataclass(frozen=True)
class SafetyModel:
    """What a controller may tell the guard (all upper bounds, so that trusting them is safe)."""

    k_high_px_per_mm: float | None  # gap px per mm of clearance, upper bound (None: not measured)
    descent_per_mm_high: float | None  # clearance lost per mm of insertion, upper bound (None: unknown)
    lever_mm_high: float | None = None  # trocar-to-tip distance, upper bound (a ΔV rotation's lever)


def _descending(cmd: NeedleCommand) -> tuple[float, float]:
    """The parts of a command that can lower the tip: insertion (the needle points down) and ΔV < 0."""
    return max(cmd.dr_mm, 0.0), max(-cmd.dv_deg, 0.0)


def gain_measurable(f: Features) -> bool:
    """Whether this frame's perception reads the gap true enough to measure a gain from its slope
    (its calibrated excess within ``MAX_EXCESS_FOR_GAIN_PX``): the guard and eyels+ both go by it."""
    return f.gap_excess_px <= MAX_EXCESS_FOR_GAIN_PX


def gain_bound(controller, f: Features) -> tuple[float, SafetyModel | None, bool]:
    """The gap-per-height gain bound (px/mm) for this frame, the controller's safety model, and
    whether a measured gain is used (see :meth:`RetinaGuard._k_high`)."""
    model = controller.safety_model(f)
    k = model.k_high_px_per_mm if model is not None else None
    # A measured bound above the prior says the measurement is noisy, not that the light is steeper.
    measured = k is not None and 0 < k < PRIOR_K_PX_PER_MM and gain_measurable(f)
    return (k if measured else PRIOR_K_PX_PER_MM), model, measured


def height_low_mm(f: Features, gap_px: float, sigma_px: float, k_high_px_per_mm: float, measured: bool) -> float:
    """A conservative tip height above the retina (mm) from one frame's gap: the gap less
    ``Z_FRAME`` noise deviations and, with a measured gain, the perception's calibrated excess,
    over the gain's upper bound. (The prior gain has that slack built in, see ``PRIOR_K_PX_PER_MM``.)"""
    excess_px = f.gap_excess_px if measured else 0.0
    return (gap_px - Z_FRAME * sigma_px - excess_px) / k_high_px_per_mm


def _excess_words(excess_px: float) -> str:
    return f", up to {excess_px:.1f} px too long as perceived" if excess_px > 0 else ""


class RetinaGuard(Filter):
    """Has the last word on every command of the controller it wraps."""

    part = "guard"

    def __init__(self, inner: Controller, config: ControllerConfig | None = None) -> None:
        super().__init__(inner)
        self.config = config or ControllerConfig()
        self.noise = GapNoise()
        self.motion = TipMotion()
        self.reset()

    def reset(self) -> None:
        self.inner.reset()
        self.noise.reset()
        self.motion.reset()
        self._near_lost = 0  # frames since a shadow near the floor vanished (0: none)
        self.interventions = 0

    def _k_high(self, f: Features) -> tuple[float, SafetyModel | None, bool]:
        """The gain bound, the controller's safety model, and whether the measured gain is used.

        A gain is measured from how the gap changes over a few small moves (a few px). A gap that
        may read several px long, and longer the shorter it is, bends that slope: with the YOLO
        masks eyels+ measured 8 px/mm where the truth was 20, and touched the retina. So a measured
        gain is used only from a perception whose gap excess is within ``MAX_EXCESS_FOR_GAIN_PX``.
        """
        return gain_bound(self.inner, f)

    def decide(self, f: Features) -> Decision:
        self.motion.update(f)
        d = self._check(f, self.inner.decide(f))
        self.motion.sent(d.command)
        self.inner.notify_sent(d.command)  # a controller that learns from its moves must know the one sent
        return d

    def sent_instead(self, cmd: NeedleCommand) -> None:
        """The retina shield sent ``cmd`` in place of this frame's command."""
        self.motion.sent(cmd)
        self.inner.sent_instead(cmd)

    def _check(self, f: Features, d: Decision) -> Decision:
        c = self.config
        reading = read_gap(f)
        sigma_px = self.noise.update(reading) if reading is not None else self.noise.sigma_px
        dr_down, dv_down = _descending(d.command)
        if (dr_down or dv_down) and self.motion.hidden(f):
            return self._retreat(d, {"guard_inserted_mm": self.motion.inserted_mm()},
                                 f"the needle tip has hardly moved in the image over the last "
                                 f"{self.motion.inserted_mm():.2f} mm of insertion: the floating target may hide it, "
                                 "and the tip seen be where it went out of sight")
        k_hi, model, measured = self._k_high(f)
        floor_mm = c.needle_radius_mm + MARGIN_MM
        if reading is None:
            if self._near_lost:
                self._near_lost += 1
                if self._near_lost > LOST_MEMORY_FRAMES:
                    self._near_lost = 0
            if self._near_lost and (dr_down or dv_down):
                return self._block(d, 0.0, "the needle shadow vanished next to the tip near the retina", {})
            if (dr_down or dv_down) and dark_near_target(f, c.sigma_close_px):
                return self._block(d, 0.0, "no needle shadow seen, and the retina where it must fall is too dark "
                                   "to show one", {})
            return d
        # A measured gain is the gain and its error bars, with no slack for a gap that reads long:
        # the perception's calibrated excess comes off the gap. The prior has that slack built in
        # (see PRIOR_K_PX_PER_MM), so the paper's σ_app rule stands as it is.
        excess_px = f.gap_excess_px if measured else 0.0
        h_low_mm = height_low_mm(f, reading.gap_px, sigma_px, k_hi, measured)
        gap_low_px = h_low_mm * k_hi
        met = maybe_met(f, reading.gap_px, c.sigma_app_px)
        self._near_lost = 1 if h_low_mm <= NEAR_FLOORS * floor_mm or met else 0
        if not (dr_down or dv_down):
            return d
        if met:
            return self._block(d, 0.0, f"the shadow's end, {reading.gap_px:.1f} px from the tip, may not be the tip's "
                               "(that may be under the needle, the gap down to 0)", {})
        numbers = {"guard_gap_low_px": gap_low_px, "guard_sigma_px": sigma_px, "guard_k_high_px_per_mm": k_hi,
                   "guard_h_low_mm": h_low_mm, "guard_gap_excess_px": excess_px,
                   "guard_measured_gain": float(measured)}
        if h_low_mm <= floor_mm:
            return self._retreat(d, numbers,
                                 f"the needle may be only {h_low_mm - c.needle_radius_mm:.2f} mm clear of the retina "
                                 f"(tip–shadow gap {reading.gap_px:.1f} px, image noise {sigma_px:.1f} px"
                                 f"{_excess_words(excess_px)}, at most {k_hi:.0f} px per mm)")
        if model is None or model.descent_per_mm_high is None:
            return d
        # Worst-case descent: the insertion at the steepest rate the controller allows for, the
        # rotation about the longest lever (the whole displacement taken as toward the retina).
        lever_mm = model.lever_mm_high if model.lever_mm_high is not None else MAX_REACH_MM
        drop_mm = (1.0 + STEP_OVERSHOOT) * (dr_down * model.descent_per_mm_high + math.radians(dv_down) * lever_mm)
        room_mm = h_low_mm - floor_mm
        if drop_mm <= room_mm:
            return d
        return self._block(d, max(room_mm, 0.0) / drop_mm,
                           f"a full step could drop the tip {drop_mm:.2f} mm with only {room_mm:.2f} mm to spare",
                           {**numbers, "guard_drop_mm": drop_mm})

    def _retreat(self, d: Decision, numbers: dict[str, float], why: str) -> Decision:
        """A small retreat (back off and rotate up) instead of ``d``."""
        self.interventions += 1
        c = self.config
        cmd = NeedleCommand(-0.5 * c.step_r_mm, 0.0, 0.5 * c.step_v_deg)
        return replace(d, phase="safety", situation="safety", command=cmd, numbers={**d.numbers, **numbers},
                       explanation=f"Retina guard: {why}: backing off instead of '{d.explanation}'")

    def _block(self, d: Decision, fraction: float, why: str, numbers: dict[str, float]) -> Decision:
        """Shrink the descending part of the command to ``fraction`` (0: none); the rest passes."""
        self.interventions += 1
        cmd = d.command
        dr = cmd.dr_mm * fraction if cmd.dr_mm > 0 else cmd.dr_mm
        dv = cmd.dv_deg * fraction if cmd.dv_deg < 0 else cmd.dv_deg
        verb = "holding the descent" if fraction <= 0 else f"shrinking the descent to {100 * fraction:.0f} %"
        return replace(d, command=NeedleCommand(dr, cmd.dh_deg, dv),
                       numbers={**d.numbers, **numbers, "guard_fraction": fraction},
                       explanation=f"{d.explanation} Retina guard: {why}, {verb}.")
