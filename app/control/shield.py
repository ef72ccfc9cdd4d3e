"""The retina shield: the outermost part of the control stack, the last word on every needle motion.

Its guarantee does not need the needle's shadow. It keeps a lower bound on the needle's clearance
(needle surface to retina, mm) made of two lower bounds, taking the larger:

- **measured**: the last trusted tip–shadow readings (a conservative height from the gap, as the
  retina guard reads it: :func:`app.control.guard.conservative_height_mm`), each carried forward
  through every motion applied since (the robot's reported joint motion, its worst-case loss of
  clearance with the step error ``overshoot`` included); the smallest of the last ``memory`` is
  kept, so one reading that is too long cannot lift the bound;
- **anatomical**: the registered eye (a sphere about the trocars, known to ``radius_tol_mm`` and
  ``centre_tol_mm``; :class:`EyeModel`), which holds wherever the tip is, shadow or not.

Before a command is sent, its worst-case loss of clearance must fit in the bound minus the margin.
If it does not, the command is shrunk to what fits; when nothing fits (the budget is spent) the
shield retracts along the needle axis, and after ``ask_light_after`` such retractions with no
trusted reading in between it stops and asks for the light (a shadow in view gives the bound back).
Each intervention says which and why. Commands that gain clearance always pass.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass, replace

import numpy as np

from app.control.base import LIGHT_NEEDED, Decision
from app.control.descent import DescentCheck, DescentReading
from app.control.gap import GapNoise, read_gap
from app.control.height import MODEL_REL, line_fit
from app.control.overlap import maybe_met
from app.control.watchdog import WatchdogConfig, shadow_implausible
from app.perception.features import Features
from app.sim.state import NeedleCommand, Pose

MAX_AGE_FRAMES = 20  # the most camera latency (frames) a reading is carried over
NEAR_TARGET_PX = 220.0  # a gap reading counts only with the tip this near the target (~4 mm here)
READING_Z = 3.0  # noise deviations taken off one frame's gap
SETTLE_FRAMES = 10  # gap readings before the image noise is known well enough to trust one
MAX_TILT_DEG = 45.0  # and with the retina under the tip tilted at most this much from the view axis
# The gap per mm of height where those hold, above all the light placements allow: 49 px/mm seen at
# most over 2742 random tip positions of 300 scenes (docs/shield.md), the guard's 40 px/mm exceeded.
SHIELD_PRIOR_K_PX_PER_MM = 55.0
GAIN_FRAMES = 30  # frames the shield's own gain is fitted over
GAIN_MIN_FRAMES = 8
GAIN_RADIUS_MM = 0.25  # frames fitted: those captured with the tip this near where it is now
GAIN_MIN_SPREAD_MM = 0.03  # the fitted frames' clearances must spread this much (rms)
GAIN_MAX_ACROSS = 1.5  # and the tips at most this much more across than along the clearance
GAIN_Z = 3.0  # standard errors added to the fitted gain
AVG_FRAMES = 8  # trusted readings averaged (each carried to now)
AVG_MIN_FRAMES = 3
READ_CEILING_MM = 1.5  # a gap reading counts only for clearances below this (the gap is linear there)


@dataclass(frozen=True)
class ShieldConfig:
    margin_mm: float = 0.03  # kept between the needle's surface and the retina
    overshoot: float = 0.5  # the robot may move this much more than commanded (relative)
    jump_mm: float = 0.3  # a reading this much above the carried one waits for the next to confirm it
    radius_tol_mm: float = 0.5  # the retina may lie this much nearer than the registered sphere
    centre_tol_mm: float = 0.5  # and the sphere's centre this far from where it was registered
    retract_mm: float = 0.1  # one retraction along the axis when the budget is spent
    ask_light_after: int = 8  # retractions with no trusted reading between them before asking


@dataclass(frozen=True)
class EyeModel:
    """The eye as registered for the robot: a sphere (centre, radius, mm) with its tolerances."""

    centre_mm: tuple[float, float, float]
    radius_mm: float
    radius_tol_mm: float
    centre_tol_mm: float

    def clearance_mm(self, tip_mm: np.ndarray, shaft_radius_mm: float) -> float:
        """The registered sphere's clearance for a tip (no tolerance taken off)."""
        return self.radius_mm - float(np.linalg.norm(tip_mm - np.asarray(self.centre_mm))) - shaft_radius_mm

    @property
    def tolerance_mm(self) -> float:
        """How far the true clearance may be from the registered sphere's: both tolerances."""
        return self.radius_tol_mm + self.centre_tol_mm

    def clearance_low_mm(self, tip_mm: np.ndarray, shaft_radius_mm: float) -> float:
        """A lower bound on the true clearance: the registered one less both tolerances."""
        return self.clearance_mm(tip_mm, shaft_radius_mm) - self.tolerance_mm

    def loss_high_mm(self, tip_mm: np.ndarray, new_tip_mm: np.ndarray) -> float:
        """An upper bound on the clearance a tip motion can lose (negative: it surely gains).

        The true clearance changes by the change of the tip's distance from the true centre. With the
        centre known to ``centre_tol_mm``, that differs from the registered sphere's change by at most
        the motion's length times the angle the tolerance subtends at the tip (1 near the centre)."""
        centre = np.asarray(self.centre_mm)
        dist = float(np.linalg.norm(tip_mm - centre))
        step = float(np.linalg.norm(new_tip_mm - tip_mm))
        slack = 1.0 if dist <= 2.0 * self.centre_tol_mm else min(1.0, self.centre_tol_mm / (dist - self.centre_tol_mm))
        return float(np.linalg.norm(new_tip_mm - centre)) - dist + slack * step


@dataclass(frozen=True)
class ShieldState:
    """What the shield believes now (for the decision's numbers, the dashboard and the tests)."""

    bound_mm: float  # the clearance lower bound in force
    measured_mm: float | None  # the carried measured bound (None: no trusted reading yet)
    anatomical_mm: float  # the registered eye's bound
    trusted_now: bool  # this frame gave a trusted reading


@dataclass(frozen=True)
class GapSample:
    """One trusted frame's tip–shadow gap, as the shield reads it."""

    gap_px: float
    sigma_px: float  # the image's gap noise (one standard deviation)
    excess_px: float  # how much longer the perception may read the gap (its calibrated bias)
    light_run_px: float  # the light tip to the needle tip in the image


class ShieldReader:
    """The shield's own reading of a frame: a :class:`GapSample`, or None when it is not trusted.

    Trusted: the image noise known (``SETTLE_FRAMES`` readings), the tip within ``NEAR_TARGET_PX``
    of the target (where the light was placed for), a shadow tip on the light ray beyond the needle
    tip (the watchdog's plausibility test) that cannot be a shadow end under the needle
    (:func:`~app.control.overlap.maybe_met`). It reads the frame's raw features with its own noise
    estimate."""

    def __init__(self, sigma_app_px: float) -> None:
        self.sigma_app_px = sigma_app_px
        self.noise = GapNoise()
        self._plausible = WatchdogConfig()

    def reset(self) -> None:
        self.noise.reset()

    def sample(self, f: Features) -> GapSample | None:
        reading = read_gap(f)
        if reading is None:
            return None
        self.noise.update(reading)
        if self.noise.frames < SETTLE_FRAMES:  # the image's noise is not known yet
            return None
        # The gap-per-height gain bound holds where the light was placed for: at the target. Away
        # from it the light may graze the retina, and the gap then overstates the clearance.
        if float(np.linalg.norm(np.asarray(f.needle_tip_px) - np.asarray(f.target_px))) > NEAR_TARGET_PX:
            return None
        if maybe_met(f, reading.gap_px, self.sigma_app_px) or shadow_implausible(f, self._plausible, None):
            return None
        return GapSample(reading.gap_px, self.noise.settled_sigma_px, f.gap_excess_px, reading.light_run_px)


@dataclass(frozen=True)
class GainFits:
    """What a fitted gain must agree with to be the tip's own shadow's."""

    shaft_radius_mm: float
    highest_offset_mm: float  # the largest registration offset the descent allows here (mm)
    excess_px: float  # how much longer the perception may read the gap


class ShieldGain:
    """The gap per mm of clearance, measured by the shield itself: a line fitted to the gaps of the
    last frames captured near the tip's present position against the registered eye's clearance at
    their poses (the robot's joints, so clearance changes are known to the registration's slack,
    whatever moved the needle). The gain varies with where the tip is under the light, hence the
    neighbourhood. Its upper bound counts the fit's standard error, the model's miss and that slack."""

    def __init__(self, slack_rel: float) -> None:
        self.slack_rel = slack_rel
        self.points: deque[tuple[np.ndarray, float, float]] = deque(maxlen=GAIN_FRAMES)

    def reset(self) -> None:
        self.points.clear()

    def add(self, tip_mm: np.ndarray, clearance_reg_mm: float, gap_px: float) -> None:
        self.points.append((np.asarray(tip_mm, dtype=float), clearance_reg_mm, gap_px))

    def k_high(self, tip_mm: np.ndarray, sigma_px: float, fits: GainFits) -> float | None:
        """An upper bound on the gain (px/mm) at ``tip_mm``, or None without enough frames near it or
        where the frames do not read as the tip's own shadow (``fits``)."""
        near = [(t, c, g) for t, c, g in self.points if float(np.linalg.norm(t - tip_mm)) <= GAIN_RADIUS_MM]
        n = len(near)
        if n < GAIN_MIN_FRAMES:
            return None
        line = line_fit([(c, g) for _, c, g in near], sigma_px)
        if line is None:
            return None
        slope, se, sxx = line
        # The frames must differ mostly in clearance, not in where the tip is under the light: the
        # tip's spread off the clearance change (its total spread less the clearance part) is capped.
        tips = np.array([t for t, _, _ in near])
        spread = tips - tips.mean(axis=0)
        across = max(float(np.sum(spread * spread)) - sxx, 0.0)
        if sxx < n * GAIN_MIN_SPREAD_MM**2 or across > GAIN_MAX_ACROSS**2 * sxx:
            return None
        # The gap must be shown to follow the clearance: a slope whose lower bound is near zero is
        # no measurement of the gain (its upper bound would read a standing shadow end as height).
        if slope - GAIN_Z * se <= 1.0:
            return None
        k_hi = (slope + GAIN_Z * se) * (1.0 + MODEL_REL) * (1.0 + self.slack_rel)
        # The tip's own shadow meets the tip at zero height: the line through the frames must reach
        # a zero gap (less the perception's excess and noise) no lower than the highest registration
        # offset allowed. A local line of the convex gap-height curve reaches it higher, never lower.
        c_mean = float(np.mean([c for _, c, _ in near]))
        g_mean = float(np.mean([g for _, _, g in near]))
        offset_mm = (g_mean - fits.excess_px - READING_Z * sigma_px) / k_hi - c_mean - fits.shaft_radius_mm
        return None if offset_mm > fits.highest_offset_mm else k_hi


class RetinaShield:
    """Checks every needle command against a carried clearance bound, then carries the bound."""

    def __init__(self, eye: EyeModel, rcm_mm: np.ndarray, shaft_radius_mm: float,
                 config: ShieldConfig | None = None) -> None:
        self.eye = eye
        self.rcm_mm = np.asarray(rcm_mm, dtype=float)
        self.shaft_radius_mm = shaft_radius_mm
        self.config = config or ShieldConfig()
        self.reset()

    def reset(self) -> None:
        self._measured: float | None = None  # the measured bound, carried forward to now (mm)
        self._pending: float | None = None  # the last trusted reading, carried (confirms a jump)
        self._trusted_now = False
        self._retractions = 0  # budget-spent retractions since the last trusted reading
        self.interventions = 0
        self._pose: Pose | None = None
        self._poses: deque[Pose] = deque(maxlen=MAX_AGE_FRAMES + 1)  # the poses of the last frames
        self._recent: deque[tuple[Pose, float, float]] = deque(maxlen=AVG_FRAMES)  # (pose, estimate, noise) mm
        slack = self.eye.centre_tol_mm / max(self.eye.radius_mm - self.eye.centre_tol_mm, 1e-6)
        self.gain = ShieldGain(slack)
        self.descent = DescentCheck(self.shaft_radius_mm, self.eye.tolerance_mm, slack)

    # -- what the shield knows -------------------------------------------------------------------
    def _tip(self, pose: Pose) -> np.ndarray:
        return pose.tip_mm(self.rcm_mm)

    def observe(self, pose: Pose, sample: GapSample | None, age_frames: int = 0) -> ShieldState:
        """One frame: the robot's joint reading and this frame's trusted gap reading (None: none),
        captured ``age_frames`` frames ago (the camera's latency)."""
        captured = self._captured(pose, age_frames)
        low = None
        if sample is not None and self._tilt_deg(captured) <= MAX_TILT_DEG:
            low = self._clearance_low_mm(captured, sample)
        return self.observe_clearance(pose, low, age_frames)

    def _clearance_low_mm(self, captured: Pose, s: GapSample) -> float | None:
        """A conservative clearance (mm) at the captured pose from one gap reading: the gap less
        ``READING_Z`` noise deviations over the smaller gain bound at hand (the shield's own fit, else
        the prior), less the shaft's radius. None (not trusted) where the gap did not
        shrink with the descent as the tip's shadow must (:class:`~app.control.descent.DescentCheck`),
        where it would put the needle farther from the retina than the registration offsets the
        descent allows, and above ``READ_CEILING_MM``."""
        tip = self._tip(captured)
        registered = self.eye.clearance_mm(tip, self.shaft_radius_mm)
        if not self.descent.follows(DescentReading(tip, registered, s.gap_px, s.light_run_px, s.sigma_px,
                                                   s.excess_px)):
            return None
        self.gain.add(tip, registered, s.gap_px)
        # The shield's own fit, else the prior: a controller's gain bound is that controller's
        # estimate, and the shield relies on none.
        fitted = self._fitted_gain(tip, s)
        k_hi = SHIELD_PRIOR_K_PX_PER_MM if fitted is None else min(SHIELD_PRIOR_K_PX_PER_MM, fitted)
        excess_px = s.excess_px if k_hi < SHIELD_PRIOR_K_PX_PER_MM else 0.0  # the prior has that slack built in
        est_mm = (s.gap_px - excess_px) / k_hi - self.shaft_radius_mm
        noise_mm = READING_Z * s.sigma_px / k_hi
        # A gain fitted to a gap that hardly changes with the clearance (a shadow end standing still)
        # is small, and the clearance it reads large: no reading may claim more than the registered
        # clearance plus the largest registration offset the descent so far allows.
        if est_mm - noise_mm > registered + self.descent.highest_offset_mm(tip):
            return None
        # Far from the retina the gap follows the light ray's run to a curved retina, no longer the
        # clearance: such readings can overstate it, and the registered eye bounds it there anyway.
        if est_mm - noise_mm > READ_CEILING_MM:
            return None
        self._recent.append((captured, est_mm, noise_mm))
        return max(est_mm - noise_mm, self._averaged_low_mm(captured))

    def _fitted_gain(self, tip_mm: np.ndarray, s: GapSample) -> float | None:
        """The shield's own gain bound at the tip (px/mm), or None. None too where the descent asks each
        reading for proof (after a refusal, under a moved light): a line through a standing end's frames
        fits a small gain."""
        if self.descent.proof_needed:
            return None
        fits = GainFits(self.shaft_radius_mm, self.descent.highest_offset_mm(tip_mm), s.excess_px)
        return self.gain.k_high(tip_mm, s.sigma_px, fits)

    def _averaged_low_mm(self, at: Pose) -> float:
        """The recent readings, each carried to ``at``, averaged with outliers left out: image noise
        averages down over frames (its deviations over √n), the motions' worst case does not."""
        carried = [(est - self._worst_carry_mm(p, at), noise) for p, est, noise in self._recent]
        if len(carried) < AVG_MIN_FRAMES:
            return -math.inf
        mid = float(np.median([c for c, _ in carried]))
        kept = [(c, n) for c, n in carried if abs(c - mid) <= n]  # within READING_Z deviations of the median
        if len(kept) < AVG_MIN_FRAMES:
            return -math.inf
        return float(np.mean([c for c, _ in kept]) - np.mean([n for _, n in kept]) / math.sqrt(len(kept)))

    def _captured(self, pose: Pose, age_frames: int) -> Pose:
        """The pose ``age_frames`` frames before ``pose`` (this frame's), as far back as kept."""
        if age_frames <= 0 or not self._poses:
            return pose
        return self._poses[max(0, len(self._poses) - age_frames)]

    def light_moved(self) -> None:
        """The light moved: the gap per mm changes with it, so the gain is measured afresh and the
        descent's readings are forgotten (the registration offsets they allowed are kept)."""
        self.gain.reset()
        self.descent.light_moved()

    def observe_clearance(self, pose: Pose, clearance_low_mm: float | None, age_frames: int = 0) -> ShieldState:
        """One frame with a conservative clearance (mm, needle surface to retina) from any sensor,
        taken ``age_frames`` frames ago, or None; it is carried from that frame's pose to this one."""
        captured = self._captured(pose, age_frames)
        self._poses.append(pose)
        self._pose = pose
        self._trusted_now = clearance_low_mm is not None and math.isfinite(clearance_low_mm)
        if self._trusted_now:
            new = float(clearance_low_mm) - self._worst_carry_mm(captured, pose)
            prev = self._measured
            # A reading far above the last one, carried, must be confirmed by the next frame: one
            # shadow read too far along the light ray cannot lift the bound on its own.
            last = prev if self._pending is None or prev is None else max(prev, self._pending)
            self._measured = new if last is None or new <= last + self.config.jump_mm else prev
            self._pending = new
            self._retractions = 0
        return self.state()

    def _tilt_deg(self, pose: Pose) -> float:
        """The angle between the view axis (−z) and the retina's normal nearest the tip."""
        radial = self._tip(pose) - np.asarray(self.eye.centre_mm)
        norm = float(np.linalg.norm(radial))
        return 90.0 if norm == 0.0 else math.degrees(math.acos(max(-1.0, min(1.0, -radial[2] / norm))))

    def state(self) -> ShieldState:
        anat = -math.inf if self._pose is None else self.eye.clearance_low_mm(self._tip(self._pose), self.shaft_radius_mm)
        measured = self._measured
        bound = anat if measured is None else max(anat, measured)
        return ShieldState(bound, measured, anat, self._trusted_now)

    def _worst_carry_mm(self, before: Pose, after: Pose) -> float:
        """What a bound loses between two reported poses, step error included (negative: gains)."""
        if before == after:
            return 0.0
        loss = self.eye.loss_high_mm(self._tip(before), self._tip(after))
        return (1.0 + self.config.overshoot) * loss if loss > 0 else loss

    def moved(self, before: Pose, after: Pose) -> None:
        """Carry the measured readings through an applied motion (the robot's reported joints)."""
        self._pose = after
        if before == after or self._measured is None:
            return
        worst = self._worst_carry_mm(before, after)
        self._measured -= worst
        if self._pending is not None:
            self._pending -= worst

    # -- the check --------------------------------------------------------------------------------
    def worst_loss_mm(self, pose: Pose, cmd: NeedleCommand) -> float:
        """The most clearance ``cmd`` can cost from ``pose``, step error included (negative: a gain)."""
        loss = self.eye.loss_high_mm(self._tip(pose), self._tip(pose.moved(cmd)))
        return (1.0 + self.config.overshoot) * loss if loss > 0 else loss

    def check(self, pose: Pose, d: Decision) -> Decision:
        """``d`` as it may be sent from ``pose``: unchanged, shrunk, a retraction, or a stop for the light."""
        cmd = d.command
        if cmd.is_zero() or d.done:
            return d
        st = self.state()
        room_mm = st.bound_mm - self.config.margin_mm
        loss = self.worst_loss_mm(pose, cmd)
        if loss <= 0.0 or loss <= room_mm:
            return d
        numbers = {"shield_bound_mm": st.bound_mm, "shield_worst_loss_mm": loss,
                   "shield_anatomical_mm": st.anatomical_mm}
        if st.measured_mm is not None:
            numbers["shield_measured_mm"] = st.measured_mm
        source = ("the last trusted tip–shadow reading, carried through the motions since" if
                  st.measured_mm is not None and st.measured_mm >= st.anatomical_mm else "the registered eye")
        self.interventions += 1
        if room_mm > 0.0:
            frac = self._fitting_fraction(pose, cmd, room_mm)
            if frac > 0.0:
                return replace(d, command=cmd.scaled(frac), numbers={**d.numbers, **numbers, "shield_fraction": frac},
                               explanation=f"{d.explanation} Retina shield: the needle is at least "
                                           f"{st.bound_mm:.2f} mm clear ({source}); a full step could cost "
                                           f"{loss:.2f} mm, shrinking it to {100 * frac:.0f} %.")
        if self._retractions >= self.config.ask_light_after and not st.trusted_now:
            return Decision(LIGHT_NEEDED, "safety", NeedleCommand(), {**d.numbers, **numbers},
                            f"Retina shield: the clearance budget is spent ({st.bound_mm:.2f} mm known, from "
                            f"{source}) and {self._retractions} retractions brought no trusted shadow reading: "
                            "holding the needle and asking for the light to be moved.")
        self._retractions += 1
        back = NeedleCommand(-self.config.retract_mm, 0.0, 0.0)
        if self.worst_loss_mm(pose, back) > 0.0:  # a retraction that cannot gain clearance: hold instead
            return replace(d, phase="safety", situation="safety", command=NeedleCommand(),
                           numbers={**d.numbers, **numbers},
                           explanation=f"Retina shield: only {st.bound_mm:.2f} mm of clearance is known "
                                       f"({source}): holding the needle instead of '{d.explanation}'")
        return replace(d, phase="safety", situation="safety", command=back, numbers={**d.numbers, **numbers},
                       explanation=f"Retina shield: only {st.bound_mm:.2f} mm of clearance is known ({source}), "
                                   f"not enough for a step that could cost {loss:.2f} mm: retracting "
                                   f"{self.config.retract_mm:g} mm along the needle instead of '{d.explanation}'")

    def _fitting_fraction(self, pose: Pose, cmd: NeedleCommand, room_mm: float) -> float:
        """The largest fraction of ``cmd`` (to 1/64) whose worst-case loss fits in ``room_mm``."""
        lo, hi = 0.0, 1.0
        for _ in range(6):
            mid = 0.5 * (lo + hi)
            if self.worst_loss_mm(pose, cmd.scaled(mid)) <= room_mm:
                lo = mid
            else:
                hi = mid
        return lo


def shield_for(scene, config: ShieldConfig | None = None) -> RetinaShield:
    """The shield of a simulated scene: the eye registered as the scene's sphere, with tolerances."""
    cfg = config or ShieldConfig()
    eye = EyeModel((0.0, 0.0, 0.0), float(scene.eye_radius_mm), cfg.radius_tol_mm, cfg.centre_tol_mm)
    return RetinaShield(eye, scene.needle_rcm_mm, float(scene.needle_radius_mm), cfg)
