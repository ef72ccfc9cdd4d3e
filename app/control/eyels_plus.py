"""eyels+: the paper's principle with better engineering.

- Combined moves: ΔH, ΔV and ΔR in one step (the paper moves one joint at a time); shadow enabling
  runs alongside the heading turn.
- Steps proportional to the error, never larger than the paper's Δ_H, Δ_V, Δ_R; the gains come
  from what the last steps did to the image (:mod:`plus_estimates`), so no 3D truth is needed.
- Coarse-to-fine overlap: σ_app while far, σ_app_fine for the hand-off.
- A stand-off above retinal targets from image cues only: probes (pure axial moves) measure how the
  tip–shadow gap follows the tip's clearance, with error bars (:mod:`height`, :mod:`tip_height`);
  the trajectory is aimed ``needle_radius + standoff`` above the target, and the hand-off needs
  both bounds of the clearance inside the band.
- Limit cycles halve the steps; no progress for ``stuck_steps`` → back off and retry, then give up.
- Every command then passes the retina guard (:mod:`guard`), which this controller tells only
  upper bounds (:meth:`~app.control.plus_estimates.PlusEstimates.safety_model`).
- On a perception whose gap may read long (``Features.gap_excess_px`` above what the guard takes a
  measured gain from: YOLO, classical), the paper's rules decide: everything eyels+ adds rests on
  gap slopes over a few px, which such a gap bends (with YOLO masks it measured 8 px/mm where the
  truth was 20, and touched the retina on 5 of 30 seeds).
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import replace

from app.control.base import STOP, STUCK, Decision
from app.control.config import ControllerConfig
from app.control.gap import GapReading, read_gap
from app.control.guard import gain_bound, gain_measurable, height_low_mm
from app.control.measure import Measures, measure
from app.control.overlap import OVERLAP_WHY, esp_ill_conditioned, overlap_case
from app.control.paper import PaperController
from app.control.plus_estimates import NOISY_PX, PlusEstimates
from app.perception.features import Features
from app.sim.state import NeedleCommand

ESCAPE_RETRACT_STEPS = 6
NOISY_MOTION = 0.05  # relative robot step error above which the hand-off trusts the estimate
SAFETY_MARGIN_MM = 0.05
HIDDEN_BACKOFF_STEPS = 15
RECOVER_AFTER_FRAMES = 40  # new frames without a repeat before a halved step doubles again
ENABLING_APPROACH = 0.3  # shadow enabling keeps the tip this many σ_close short of the target
LAND_CLEARANCE_MM = (0.06, 0.15)  # clearance bounds accepted at hand-off: [min, standoff + this] (0.05–0.30)
INCONCLUSIVE_MOVES = 4  # a probe whose gap does not shrink with insertion after this many moves stops
MAX_PROBE_MOVES = 40  # a probe goes on (once started) until its gain is trusted, or this many moves
BLIND_DESCENT_NEAR = 2.0  # shadow enabling runs alongside the heading turn within this many σ_close (blind descent far away once met the retina: seed 220808120)
NOISY_RETINAL_PX = 0.5  # gap noise (px) above which a retinal target is approached by the paper's rules
NOISE_FRAMES = 8  # frames of gap readings before the noise estimate is believed
ALIGN_Z = 2.0  # tip noise deviations the paper's distance-based alignment band widens to
HELD_WINDOW = 10  # frames over which the shield's changes to the commands are counted
HELD_TO_LAND = 3  # changes in that window that leave a noisy retinal approach no descent to make
SAFE_LIMIT_MM = 0.06  # a noisy retinal approach hands off once the clearance known falls to this
OVERLAP_Z = 2.5  # tip noise deviations (the gap's over √2) an overlap window widens to in a noisy image
FLOAT_SHADOW_FRACTION = 0.7  # a floating hand-off wants tip and shadows this much closer (depth error)


def _clip(x: float, bound: float) -> float:
    return max(-bound, min(bound, x))


class EyeLSPlusController(PlusEstimates, PaperController):
    name = "eyels+"
    hover_tuning = False  # its own retry and step recovery handle no progress (_escape_or_rules)

    def __init__(self, config: ControllerConfig | None = None) -> None:
        super().__init__(config)

    def reset(self) -> None:
        super().reset()
        self.reset_estimates()
        self._hidden_steps = 0
        self._probe_given_up_gap: float | None = None  # where the last inconclusive probe stopped
        self._best = math.inf
        self._since_best = 0
        self.escapes = 0
        self._escaping = 0
        self._noisy_retinal = ""  # why the paper's rules decide at this retinal target ("": they do not)
        self._held: deque[bool] = deque(maxlen=HELD_WINDOW)  # per recent frame: the shield changed its command

    def _paper_rules_why(self, f: Features) -> str | None:
        """Why the paper's rules decide this frame instead of eyels+'s (None: eyels+ decides).

        eyels+'s additions rest on gap slopes over a few px: a perception whose gap may read long
        bends them, and so does image noise at a retinal target, whose hand-off band (0.06 to
        ``standoff`` + 0.15 mm) needs the gain to a few per cent, more than the probes of a noisy
        image (or a robot with step error) give in the steps there are. Once seen noisy, it stays."""
        if not gain_measurable(f):
            return (f"this perception's tip–shadow gap may read up to {f.gap_excess_px:.1f} px long, too much "
                    "for its height estimates")
        noise = self.tip_h.noise
        if f.target_type == "retinal" and noise.frames >= NOISE_FRAMES and not self._noisy_retinal:
            if noise.sigma_px >= NOISY_RETINAL_PX:
                self._noisy_retinal = "the image is too noisy at this retinal target for its stand-off estimate"
            elif self.motion_rel_sd >= NOISY_MOTION:
                self._noisy_retinal = "the robot's steps vary too much at this retinal target for its stand-off estimate"
            elif self.escapes > 0:
                self._noisy_retinal = "its stand-off estimate did not settle at this retinal target (a retry made no progress)"
        return self._noisy_retinal or None

    def _noisy(self) -> bool:
        """A noisy image (gap noise ≥ ``NOISY_PX`` once known) or a noisy robot."""
        settled = self.tip_h.noise.frames >= NOISE_FRAMES
        return settled and (self.tip_h.sigma_px >= NOISY_PX or self.motion_rel_sd >= NOISY_MOTION)

    def alignment_band_px(self) -> float:
        """The paper's distance-based alignment band, widened to the tip's image noise (a band
        narrower than the noise is met only by chance, and the needle turns to and fro). Only the
        paper's rules read it: eyels+'s own align on the heading."""
        tip_noise_px = self.tip_h.noise.sigma_px / math.sqrt(2.0)
        return max(self.config.sigma_align_dis_px, ALIGN_Z * tip_noise_px)

    def sent_instead(self, cmd: NeedleCommand) -> None:
        super().sent_instead(cmd)
        if self._held:
            self._held[-1] = True

    def _safe_limit_landing(self, f: Features, reading: GapReading | None, sigma_px: float, blocked_why: str | None,
                            rules: str) -> Decision | None:
        """The hand-off of an approach in a noisy image once no safe descent is left: the tip on the
        target (the paper's window σ_app) and the clearance known from this frame (the retina
        guard's conservative reading) down to ``SAFE_LIMIT_MM``, the shield changing
        ``HELD_TO_LAND`` of the recent commands, or ``blocked_why`` (eyels+'s own bound stopping the
        descent). Nearer would take a better gain than a noisy image gives in the steps there are;
        iOCT takes the rest. ``reading``: this frame's gap (:func:`read_gap`); ``rules`` names the
        rules that brought the tip here (for the reason)."""
        if reading is None or not f.needle_visible:
            return None
        c = self.config
        m = measure(f)
        if m.d_n_t_px > c.sigma_app_px:
            return None
        k_hi, _, measured = gain_bound(self, f)
        low_mm = height_low_mm(f, reading.gap_px, sigma_px, k_hi, measured) - c.needle_radius_mm
        held = sum(self._held)
        if held >= HELD_TO_LAND:
            why = f"the retina shield changed {held} of the last {len(self._held)} commands"
        elif low_mm <= SAFE_LIMIT_MM:
            why = f"the image noise ({sigma_px:.1f} px) leaves only {max(low_mm, 0.0):.2f} mm of clearance known"
        elif blocked_why is not None:
            why = blocked_why
        else:
            return None
        return Decision(
            "landed", "f" if f.target_type == "retinal" else "e", STOP,
            {**m.numbers(), "clearance_low_mm": low_mm, "gap_noise_px": sigma_px, "shield_held": float(held),
             "safe_limit": 1.0},
            f"Tip on the target ({m.d_n_t_px:.1f} px) and no safe descent left: {why}, so handing off "
            f"to iOCT here (eyels+ on {rules} at a noisy {f.target_type} target).",
            done=True,
        )

    # -- what the last step did to the image ----------------------------------------------------
    def inferred_overlap(self, f: Features, m: Measures) -> Measures:
        """The paper's rule (a shadow that vanished beside the tip means tip and shadow met), for a
        bounded time: after the back-offs it triggers, the shadow is simply not in view."""
        out = super().inferred_overlap(f, m)
        if self._inferred_frames > HIDDEN_BACKOFF_STEPS:  # the paper's own count of such frames
            self._last_d_n_ns_px = None
            return m
        return out

    # -- the decision ---------------------------------------------------------------------------
    def decide(self, f: Features) -> Decision:
        self._held.append(False)
        paper_why = self._paper_rules_why(f)
        if paper_why is not None:
            d = None
            if self._noisy_retinal:
                reading = read_gap(f)  # eyels+'s estimates are not fed on this path
                seen = reading is not None and f.needle_visible
                sigma_px = self.tip_h.noise.update(reading) if seen else self.tip_h.sigma_px
                d = self._safe_limit_landing(f, reading, sigma_px, None, "the paper's rules")
            if d is not None:
                return d
            d = PaperController.decide(self, f)
            return replace(d, numbers={**d.numbers, "paper_rules": 1.0},
                           explanation=f"{d.explanation} (eyels+ on the paper's rules: {paper_why})")
        if not f.needle_visible:
            return Decision("no_needle", None, STOP, {}, "The needle tip is not in view: stopping.", done=True)
        m = self.inferred_overlap(f, measure(f))
        self._learn(m, f)
        if not self._probing_now:  # a probe goes back and forth on purpose: not a limit cycle
            self._track_cycle(f)
        if self.step_scale < 1.0 and len(self._visited) > RECOVER_AFTER_FRAMES:  # the cycle is over
            self.step_scale = min(1.0, 2 * self.step_scale)
            self._visited.clear()
        d = self._escape_or_rules(f, m)
        if self.step_scale != 1.0 and not d.command.is_zero() and d.phase != STUCK and not self._probing_now:
            d = replace(d, command=d.command.scaled(self.step_scale))
        k = self.gap_px_per_mm_height(m)
        extra = {"step_scale": self.step_scale, "tip_px_per_mm": self.tip_px_per_mm,
                 "motion_rel_sd": self.motion_rel_sd}
        if k is not None:
            extra["gap_px_per_mm"] = k
            h = self.height_mm(m)
            if h is not None:
                extra["tip_height_mm"] = h
        b = self.tip_h.bounds()
        if b is not None:
            extra.update(tip_height_low_mm=b.h_low_mm, tip_height_high_mm=b.h_high_mm,
                         gap_noise_px=self.tip_h.sigma_px)
        d = replace(d, numbers={**d.numbers, **extra})
        self._prev = (m, d.command)
        self._decided = True
        return d

    def _escape_or_rules(self, f: Features, m: Measures) -> Decision:
        c = self.config
        progress = m.d_n_t_px + (abs(m.d_lp_esp_px - m.d_lp_ts_px) if m.d_lp_esp_px is not None else 0.0)
        if progress < self._best - 0.5 - 3.0 * self.tip_h.sigma_px:  # image noise is not progress
            self._best, self._since_best = progress, 0
        else:
            self._since_best += 1
        if self._escaping:
            self._escaping -= 1
            return Decision("safety", "safety", NeedleCommand(-c.step_r_mm, 0.0, c.step_v_deg), m.numbers(),
                            "No progress: backing off to retry the approach.")
        if self._since_best > c.stuck_steps:
            if self.escapes >= c.max_escapes:
                return Decision(STUCK, None, STOP, m.numbers(),
                                "No progress after several retries: stopping for the surgeon.", done=True)
            self.escapes += 1
            self._escaping = ESCAPE_RETRACT_STEPS
            self._best, self._since_best = math.inf, 0
            self.step_scale = 1.0
            return self._escape_or_rules(f, m)
        return self.plus_rules(f, m)

    def plus_rules(self, f: Features, m: Measures) -> Decision:
        c = self.config
        retinal = f.target_type == "retinal"
        dh = _clip(m.angle_deg, c.step_h_deg) if m.trocar_based else 0.0
        if not m.trocar_based:
            self._probe_sign = self._probe_sign or (1.0 if m.angle_deg >= 0 else -1.0)
            dh = self._probe_sign * c.step_h_deg
        to_close = (m.ahead_px - 0.7 * c.sigma_close_px) / self.tip_px_per_mm
        if not m.trocar_based:
            near = abs(m.angle_deg) <= 3 * c.sigma_align_ang_deg  # no blind insertion far off heading
            dr = _clip(max(to_close, 0.0), c.step_r_mm) if near else 0.0
            # Shadow enabling alongside, once the tip is over the target's lit neighbourhood.
            blind_ok = near and m.d_n_ns_px is None and m.d_n_t_px <= BLIND_DESCENT_NEAR * c.sigma_close_px
            dv = -c.step_v_deg if blind_ok and f.target_shadow_px is not None else 0.0
            return Decision("horizontal_alignment", None, NeedleCommand(dr, dh, dv), m.numbers(),
                            "No trocar estimate yet: turning a little to locate it while approaching.")
        heading_ok = abs(m.angle_deg) <= c.sigma_align_ang_deg
        near = abs(m.angle_deg) <= 3 * c.sigma_align_ang_deg  # close enough for the shadow cues
        if not near and m.d_n_ns_px is None:
            # Far off heading and no shadow yet: shadow enabling runs alongside the turn, with the
            # insertion only holding the tip's distance from the trocar in the image (its depth
            # drops by rotation, while it stays where it is seen).
            c_px, n_px = f.needle_trocar_px, f.needle_tip_px
            radial_px = math.hypot(*(f.target_px - c_px)) - math.hypot(*(n_px - c_px)) - 0.7 * c.sigma_close_px
            dr = _clip(radial_px / self.tip_px_per_mm, c.step_r_mm)
            over_lit = f.target_shadow_px is not None and m.d_n_t_px <= BLIND_DESCENT_NEAR * c.sigma_close_px
            dv = -c.step_v_deg if over_lit else 0.0  # blind descent only near the target's lit area
            dr = dr if over_lit else 0.0
            return Decision("horizontal_alignment", None, NeedleCommand(dr, dh, dv), m.numbers(),
                            f"Needle heads {m.angle_deg:+.1f}° off the target: rotating horizontally.")
        if f.target_shadow_px is None:
            return self.light_correction(m, OVERLAP_WHY["unlit"])
        h = self.height_mm(m)
        if m.d_n_ns_px is not None:
            self._hidden_steps = 0
        floor_mm = c.needle_radius_mm + SAFETY_MARGIN_MM
        if m.d_n_ns_px is not None:
            # coarse σ_app away from the target, the estimated height near it (coarse-to-fine)
            coarse = (h is None or m.d_n_t_px > c.sigma_close_px) and m.d_n_ns_px <= c.sigma_app_px
            h_low_now = self.height_low_mm(m)
            # The running fit alone is only believed near the target (far off it is often wild).
            believed = self.tip_h.carried() is not None or m.d_n_t_px <= c.sigma_close_px
            unsafe = coarse or (believed and h_low_now is not None and h_low_now < floor_mm)
            landing = self.plus_landing(f, m, h)
            if landing is None and not retinal and self._noisy():
                landing = self._safe_limit_landing(
                    f, read_gap(f), self.tip_h.sigma_px, "its own bound on the tip height is at its floor" if unsafe else None,
                    "its own rules")
            if landing is not None:
                return landing
            if unsafe:
                return Decision("safety", "safety", NeedleCommand(-c.step_r_mm, 0.0, c.step_v_deg),
                                m.numbers(), "Tip is too close to the retina: retracting and rotating up.")
        if m.d_n_ns_px is None:
            case = overlap_case(f, m, c.collinear_sin, self._shadow_seen, c.sigma_close_px)
            if case == "hidden":
                # A way out before asking for the light: backing off and up moves the shadow.
                self._hidden_steps += 1
                if self._hidden_steps <= HIDDEN_BACKOFF_STEPS:
                    return Decision("safety", "safety", NeedleCommand(-c.step_r_mm, 0.0, c.step_v_deg),
                                    m.numbers(), "Needle shadow lost near the needle: backing off to find it.")
                return self.light_correction(m, OVERLAP_WHY["hidden"])
            if case == "dark":
                return self.light_correction(m, OVERLAP_WHY["dark"])
            # Insertion descends far faster than rotation: bring the tip closer before the shadow.
            to_near = (m.ahead_px - ENABLING_APPROACH * c.sigma_close_px) / self.tip_px_per_mm
            if m.d_n_t_px > BLIND_DESCENT_NEAR * c.sigma_close_px:  # not over the target's lit area yet: no blind descent
                return Decision("horizontal_alignment", None,
                                NeedleCommand(_clip(to_near, c.step_r_mm), dh, 0.0), m.numbers(),
                                "Approaching the target before bringing the shadow out.")
            return Decision("shadow_enabling", "a",
                            NeedleCommand(_clip(to_near, c.step_r_mm), dh, -c.step_v_deg), m.numbers(),
                            "No needle shadow yet: rotating down while keeping the tip near the target.")
        if esp_ill_conditioned(m, c.collinear_sin):
            if m.d_n_t_px > c.sigma_close_px and m.ahead_px > 0:  # often passes: approach meanwhile
                return Decision("shadow_alignment", None,
                                NeedleCommand(_clip(max(to_close, 0.0), c.step_r_mm), dh, 0.0), m.numbers(),
                                "Shadow line almost along the light ray here: approaching before aligning.")
            return self.light_correction(m, OVERLAP_WHY["collinear"])
        k = self.gap_px_per_mm_height(m)
        if retinal:  # aim the trajectory at the stand-off point above the target, not at the retina
            offset = k * (c.needle_radius_mm + c.standoff_mm) if k is not None else 2.0 * c.sigma_app_px
        else:
            offset = 0.0
        diff = m.d_lp_esp_px - m.d_lp_ts_px - offset
        dv = _clip(-diff / self.diff_px_per_deg, c.step_v_deg)
        aligned = abs(diff) <= c.sigma_app_px
        ahead_mm = m.ahead_px / self.tip_px_per_mm
        if aligned:
            dr = _clip(ahead_mm, c.step_r_mm)
        elif m.d_n_t_px > c.sigma_close_px and diff > 0:  # above the target: approaching is safe
            dr = _clip(to_close, c.step_r_mm)
        elif diff > 0:  # above it and close: go on no faster than the rotation down ends
            rot_steps = diff / self.diff_px_per_deg / c.step_v_deg
            dr = max(_clip(ahead_mm / (rot_steps + 1.0), c.step_r_mm), 0.0)
        else:  # below it, the trajectory meets the retina first: rotate up before going on
            dr = 0.0
        # The running fit's h can be far too high (see _secant_height); a fresh probe's is not. Only a
        # retinal target brings the tip that near the retina, and only there is a probe at hand.
        # The secant's convexity argument holds near the retina only (ρ small); higher up it collapses.
        fit_only = retinal and self.secant_height_mm is not None and not self.probe_fresh(m) \
            and self.tip_h.near_retina
        h_low = self.height_low_mm(m)
        h_low = min(math.inf if h_low is None else h_low, self.secant_height_mm) if fit_only else h_low
        secant_capped = False
        if h_low is not None and dr > 0:  # never let one insertion take the tip below the stand-off band
            drop_ok = h_low - (c.needle_radius_mm + 0.5 * c.standoff_mm)
            capped = min(dr, max(drop_ok, 0.0) / self.tip_h.rate[2])
            secant_capped = fit_only and capped < 0.1 * dr
            dr = capped
        situation = "d" if aligned else ("c" if diff > 0 else "b")
        phase = "insertion" if aligned else "shadow_alignment"
        if not heading_ok:  # still turning: none at all far off; near, no faster than the turn ends
            turn_steps = abs(m.angle_deg) / c.step_h_deg
            in_step = _clip(ahead_mm / (turn_steps + 1.0), c.step_r_mm)  # arrive as the heading is right
            dr = min(dr, max(_clip(to_close, c.step_r_mm), in_step, 0.0)) if near else 0.0
        why = {"d": "Shadow trajectory on the target shadow: inserting, correcting as it goes.",
               "c": "Trajectory passes above the target: rotating down (proportional step).",
               "b": "Trajectory passes below the target: rotating up (proportional step)."}[situation]
        over = m.d_n_t_px <= 4 * c.sigma_app_fine_px
        probing, self._probing_now = self._probing_now, False
        # Far off the target, or high above the retina, a gain would not be used (or not mean much).
        near_target = m.d_n_t_px <= 2 * c.sigma_close_px and self.tip_h.near_retina
        # Over a retinal target only a gain can tell how high the tip is: always measure it there.
        # Near the guard's floor without a gain, the guard stops every descent: measure one.
        near_floor = m.d_n_t_px <= 2 * c.sigma_close_px and self.near_prior_floor()
        wanted = (retinal and over and aligned) or near_floor or (near_target and retinal and secant_capped)
        fit = self.tip_h.fit
        if probing and (self._probe_moves >= MAX_PROBE_MOVES or (
                self._probe_moves >= INCONCLUSIVE_MOVES and (fit is None or fit[0] <= 0.5))):
            self._probe_given_up_gap = m.d_n_ns_px  # the gap does not follow the height here
            probing = False
        given_up = self._probe_given_up_gap
        if given_up is not None and m.d_n_ns_px is not None and abs(m.d_n_ns_px - given_up) > 0.25 * given_up + 2.0:
            given_up = self._probe_given_up_gap = None  # moved on: a new probe may tell more
        wanted = wanted and given_up is None
        if (wanted or probing) and not self.probe_fresh(m):
            # The height needs k, which only pure axial moves show: probe by backing off and back in.
            dr, dh, dv = self._probe_move(probing), 0.0, 0.0
            self._probing_now = True
            why = (f"Measuring how the tip–shadow gap follows pure insertions (move {dr:+.3f} mm; "
                   f"image noise {self.tip_h.sigma_px:.1f} px).")
        return Decision(phase, situation, NeedleCommand(dr, dh, dv), {**m.numbers(), "v_error_px": diff}, why)

    def plus_landing(self, f: Features, m: Measures, h: float | None) -> Decision | None:
        c = self.config
        retinal = f.target_type == "retinal"
        # Tighter for a floating target in a clean image (depth error); in a noisy one a tighter
        # window is only hit by chance.
        fine_px = c.sigma_app_fine_px * (FLOAT_SHADOW_FRACTION if self.tip_h.sigma_px < NOISY_PX else 1.0)
        # A tip read with noise is on the target within the noise's reach, not within a clean window.
        tip_px = max(c.sigma_app_fine_px, OVERLAP_Z * self.tip_h.sigma_px / math.sqrt(2.0))
        if m.d_n_t_px > (tip_px if retinal else max(fine_px, tip_px)):
            return None
        b = self.tip_h.bounds()
        if retinal:  # both bounds of the clearance inside the band, not just the estimate
            if b is None or not self.probe_fresh(m):
                return None
            low, high = b.h_low_mm - c.needle_radius_mm, b.h_high_mm - c.needle_radius_mm
            est = b.h_mm - c.needle_radius_mm
            # Safety rests on the lower bound alone; the upper one keeps the hand-off within the band,
            # which image noise or step error may widen past it: then the estimate must be well inside.
            faulty = self.tip_h.sigma_px >= NOISY_PX or self.motion_rel_sd >= NOISY_MOTION
            top = c.standoff_mm + LAND_CLEARANCE_MM[1]
            if not (LAND_CLEARANCE_MM[0] <= low and (high <= top or (faulty and est <= top - 0.03))):
                return None
        elif m.d_ns_ts_px is None or m.d_ns_ts_px > fine_px:
            return None
        return Decision(
            "landed", "f" if retinal else "e", STOP, m.numbers(),
            "Tip on the target" + (f", {low:.2f}–{high:.2f} mm clear of the retina" if retinal
                                   else " and its shadow on the target's shadow") + ": handing off to iOCT.",
            done=True,
        )
