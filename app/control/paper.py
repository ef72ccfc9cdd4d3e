"""The EyeLS controller as the paper states it (Sections Method, Decision Making, Algorithm 1).

With no part switched on (:mod:`app.control.parts`) it is Algorithm 1 as the paper writes it: one
fixed-size motion per step, the priority order below, and a stop for the light in the paper's
Fig. diffcase. Each rule added since (traced on image episodes) is a named part, consulted only
when on. Priority order, top first:
  1. no needle in view                   → stop (nothing to steer by)
  2. Algo-1 line 3: tip and shadow both on theirs → hand off to iOCT (Fig. e / f)
  3. Algo-1 lines 6–7, safety: ‖p_n − p_ns‖ ≤ σ_app → retract and rotate up
  4. Algo-1 line 1, horizontal alignment kept throughout (angle-based far, distance-based close)
  5. shadow enabling (Fig. a): insert to σ_close, then rotate down; insertions compensate
  6. shadow alignment: p_esp vs p_ts along the light→target line (Fig. b, c), insertion (Fig. d)
"""

from __future__ import annotations

import math
from dataclasses import replace

from app.control.base import LIGHT_NEEDED, STOP, STUCK, ControllerHooks, Decision
from app.control.config import ControllerConfig
from app.control.measure import Measures, measure
from app.control.overlap import (
    OVERLAP_WHY,
    esp_ill_conditioned,
    maybe_met,
    overlap_case,
    tip_in_dark,
)
from app.control.parts import ALL
from app.perception.features import Features
from app.sim.state import NeedleCommand

MIN_STEP_SCALE = 1 / 16
# Frames of retreat on a shadow taken to be under the needle tip (inferred_overlap) before the
# light is asked for: by then (~1.3 mm back and up) a shadow that was under the tip is out again.
# One that is not was never the tip's (yolo seed 1190382222: the shaft's shadow, read 28 px from a
# tip 7 mm above the retina, vanished, and the needle backed out of view).
MAX_INFERRED_FRAMES = 8
# After those frames, with the retina where the tip's shadow must fall too dark to show one and the
# tip far from the target, the shadow seen was never the tip's (yolo seed 708591124, traced: a
# one-frame false mask on the tip itself, where the truth had no shadow in view; five more stopped
# so, 4-6 mm above the retina, 240-620 px from the target). No light move can show a phantom: it
# is forgotten instead.
PHANTOM_WHY = ("The shadow seen beside the tip did not come back while the needle backed away, and the retina "
               "where the tip's shadow must fall is too dark to show one, far from the target: it was not the "
               "tip's shadow, and the approach goes on as if none had been seen. ")
MAX_HANDOFF_SCALE = 2.0
# Where inserting while rotating did not end the cycle either, σ_app of the hand-off keeps widening
# up to this: 45 px, the paper's own σ_app in its model test, and a tip that near the target is
# "within the 1 mm-radius surrounding area" the paper hands to the iOCT. Traced on yolo seed
# 669652943: a read tip-shadow gap of 24 px may hide the tip's shadow under the needle, so safety
# fired there, with the tip 33.7 px from the target, 3.7 px outside the hand-off, for 1000 steps.
LAST_HANDOFF_SCALE = 3.0
# Periods of a two-frame cycle through a safety retreat that "paper" goes on with once every
# tuning above is spent; then it stops for the surgeon. Traced on yolo seeds 1440696407, 1923481260
# and 1927747983: two poses 1/16 step apart read the tip–shadow gap 12 / 30, 21 / 38 and 20 / 35 px
# (the truth 23, 28 and 18), and safety and shadow alignment undid each other's step for the last
# 950–1050 of their 1500 steps, 45–62 px from the target. So near the needle a YOLO mask's end may
# be the shaft's shadow coming out from under it (held-out renders: 23 px read where the truth was
# 2), which no finer step or light turn resolves (the light was already square to the needle).
STUCK_PERIODS = 100
# Tips this near (px) make the same frame of that cycle: its poses drift ~0.1 px in 500 steps.
SAME_FRAME_PX = 0.5
# A hover that repeats no frame: image noise makes every frame new, so a tip that neither lands nor
# backs off is caught by what it does not do instead. This many frames in a row with both shadows
# in view that bring the hand-off's larger distance (tip → target, shadow → target shadow) no
# nearer than STALL_GAIN_PX below its best count as one frame seen again (the tuning above).
STALL_FRAMES = 100
STALL_GAIN_PX = 1.0
# A halved step doubles again (up to the full step) each time that distance has come this much
# nearer since the step last changed: the cycle that halved it is over, and back at the full step
# the hand-off is σ_app again. Without it a cycle far from the target left the rest of the approach
# at 1/16 step, too slow to arrive, and the hand-off it widened there landed the tip wide.
RECOVER_GAIN_PX = 20.0


def _rounded_px(*points_px) -> tuple[float, ...]:
    """Image points as one key, to 0.01 px."""
    return tuple(round(float(v), 2) for p in points_px for v in p)


def _sign(x: float) -> float:
    return 1.0 if x >= 0 else -1.0


class PaperController(ControllerHooks):
    name = "paper"
    # Whether the part hover_tuning can act (STALL_FRAMES, RECOVER_GAIN_PX). eyels+ says no: it
    # has a no-progress retry and a step recovery of its own.
    hover_tuning = True

    def __init__(self, config: ControllerConfig | None = None, parts: frozenset[str] = ALL) -> None:
        self.config = config or ControllerConfig()
        self.parts = frozenset(parts)  # the added rules that run (app.control.parts)
        self.reset()

    def reset(self) -> None:
        # The one thing remembered: how far the shadow tip was from the needle tip when last
        # seen. A shadow that vanishes right beside the tip has slid under the needle, i.e. tip
        # and shadow meet: the safety rule must still fire (see :meth:`inferred_overlap`).
        self._last_d_n_ns_px: float | None = None
        self._inferred_frames = 0  # frames in a row with tip and shadow taken as met, unseen
        self._shadow_seen = False  # a shadow never seen yet is not enabled, not hidden
        self._probe_sign = 0.0  # direction of the pre-trocar turns, kept so the lines spread
        # The paper tuned its motion steps in the cases that got stuck; here that is automatic:
        # a frame seen before means a limit cycle, and every step is halved (down to 1/16).
        self.step_scale = 1.0
        self.handoff_scale = 1.0  # σ_app of the iOCT hand-off, widened only in a persistent cycle
        self.insert_while_rotating = False
        self._visited: set[tuple[float, ...]] = set()
        self._minimizing_sign = 0.0  # the heading error's sign while an angle correction runs (0: none)
        # The last two frames' (key, phase, tip–shadow gap), and how many frames in a row have
        # repeated the one two back with a safety retreat between (:meth:`_spent_cycle`).
        self._recent: list[tuple[tuple[float, ...], str, float | None]] = []
        self._cycle_frames = 0
        self._stall_best_px = math.inf  # the least hand-off distance since the last tuning, px
        self._stall_frames = 0  # frames since it last came STALL_GAIN_PX nearer
        self._recover_from_px: float | None = None  # that distance when the step last changed, px

    @staticmethod
    def _frame_key(f: Features) -> tuple[float, ...] | None:
        """What makes two frames the same frame for cycle detection (None without the shadow)."""
        if f.needle_shadow_tip_px is None:
            return None
        return _rounded_px(f.needle_tip_px, f.needle_shadow_tip_px)

    def _track_cycle(self, f: Features) -> None:
        # Only frames with the shadow count: without it the tip's depth is invisible, and a tip
        # that descends while its image stands still is progress, not a cycle.
        key = self._frame_key(f)
        if key is None:
            return
        if key in self._visited:
            self._tune()
        self._visited.add(key)

    def _tune(self) -> None:
        """One stage of the tuning for a limit cycle: a finer step, then a wider hand-off."""
        tuning = "step_tuning" in self.parts
        finest = self.step_scale == MIN_STEP_SCALE or not tuning
        if finest and "handoff_widening" in self.parts:  # finer steps did not help: tune the threshold
            if self.insert_while_rotating:  # nor did that: widen the hand-off further
                self.handoff_scale = min(self.handoff_scale * 1.25, LAST_HANDOFF_SCALE)
            else:
                self.insert_while_rotating = self.handoff_scale == MAX_HANDOFF_SCALE
                self.handoff_scale = min(self.handoff_scale * 1.25, MAX_HANDOFF_SCALE)
        if tuning:
            self.step_scale = max(self.step_scale / 2, MIN_STEP_SCALE)
        self._visited.clear()
        self._stall_best_px, self._stall_frames, self._recover_from_px = math.inf, 0, None

    @staticmethod
    def _handoff_far_px(f: Features) -> float | None:
        """The hand-off's larger distance, tip → target or shadow tip → target shadow (None unless
        both shadows are in view)."""
        if f.needle_shadow_tip_px is None or f.target_shadow_px is None:
            return None
        return max(math.hypot(*(f.needle_tip_px - f.target_px)),
                   math.hypot(*(f.needle_shadow_tip_px - f.target_shadow_px)))

    def _recover_step(self, far_px: float) -> None:
        """Double a halved step once the hand-off came :data:`RECOVER_GAIN_PX` nearer; back at the
        full step, undo the hand-off's widening too (see there)."""
        if self._recover_from_px is None or self.step_scale == 1.0:
            self._recover_from_px = far_px
        elif far_px <= self._recover_from_px - RECOVER_GAIN_PX:
            self.step_scale = min(2 * self.step_scale, 1.0)
            self._recover_from_px = far_px
            if self.step_scale == 1.0:
                self.handoff_scale, self.insert_while_rotating = 1.0, False

    def _track_hover(self, f: Features) -> None:
        """The part hover_tuning on one frame: a hover tunes (:meth:`_stalled`), progress recovers
        the step (:meth:`_recover_step`); frames without both shadows count for neither."""
        far_px = self._handoff_far_px(f)
        if far_px is None:
            return
        if self._stalled(far_px):
            self._tune()
        elif "step_tuning" in self.parts:
            self._recover_step(far_px)

    def _stalled(self, far_px: float) -> bool:
        """Whether this frame ends :data:`STALL_FRAMES` frames with both shadows in view that came
        no nearer the hand-off (see there); the count starts again after a tuning."""
        if far_px < self._stall_best_px - STALL_GAIN_PX:
            self._stall_best_px, self._stall_frames = far_px, 0
            return False
        self._stall_frames += 1
        return self._stall_frames >= STALL_FRAMES

    def inferred_overlap(self, f: Features, m: Measures) -> Measures:
        """Measures with ``d_n_ns_px = 0`` when the shadow just disappeared under the needle tip."""
        if m.d_n_ns_px is not None:
            self._last_d_n_ns_px = m.d_n_ns_px
            self._shadow_seen = True
            self._inferred_frames = 0
            return m
        if "inferred_overlap" not in self.parts:  # Algorithm 1: no shadow seen is no shadow
            return m
        last = self._last_d_n_ns_px
        if last is not None and last <= 4 * self.config.sigma_app_px:
            self._inferred_frames += 1
            return replace(m, d_n_ns_px=0.0)
        self._last_d_n_ns_px = None
        self._inferred_frames = 0
        return m

    # -- the rules, each returning a Decision or None when it does not apply -----------------
    def landing(self, f: Features, m: Measures, sigma_app_px: float) -> Decision | None:
        if m.d_ns_ts_px is None or m.d_n_t_px > sigma_app_px or m.d_ns_ts_px > sigma_app_px:
            return None
        retinal = f.target_type == "retinal"
        widened = (f" The hand-off radius is {sigma_app_px:.1f} px, widened from σ_app = {self.config.sigma_app_px:.1f} px "
                   "because finer steps alone did not end a limit cycle." if sigma_app_px > self.config.sigma_app_px
                   else "")
        return Decision(
            "landed", "f" if retinal else "e", STOP, m.numbers(),
            f"Tip on the target and its shadow on the target's shadow: handing off to iOCT "
            f"({'retinal' if retinal else 'floating'} target).{widened}",
            done=True,
        )

    def safety(self, m: Measures, sigma_app_px: float, may_have_met: bool = False) -> Decision | None:
        """Algo-1 lines 6-7; ``may_have_met`` (:func:`~app.control.overlap.maybe_met`): the shadow tip
        seen may not be the tip's, which may lie under the needle, so tip and shadow may have met."""
        near = m.d_n_ns_px is not None and m.d_n_ns_px <= sigma_app_px
        if not near and not may_have_met:
            return None
        c = self.config
        why = ("Tip is about to meet its shadow before the target: retracting and rotating up." if near else
               f"The shadow's end, {m.d_n_ns_px:.1f} px from the tip, is so near it that the tip's own shadow "
               "may be under the needle and the end seen where the shaft's shadow comes out: taking tip and "
               "shadow as met, retracting and rotating up.")
        return Decision("safety", "safety", NeedleCommand(-c.step_r_mm, 0.0, c.step_v_deg), m.numbers(), why)

    def alignment_band_px(self) -> float:
        """The distance-based alignment band σ_align^dis, px."""
        return self.config.sigma_align_dis_px

    def horizontal(self, m: Measures) -> Decision | None:
        c = self.config
        angle_stage = m.trocar_based and m.d_n_t_px > c.sigma_close_px
        if not angle_stage:
            self._minimizing_sign = 0.0
        if not m.trocar_based:
            why = "No trocar estimate yet: a small horizontal turn along the tip-based heading."
        elif angle_stage:
            # Paper, Horizontal Alignment: the alignment is "achieved by minimizing the intersection
            # angle ... within the angle threshold σ_align^ang": turn while the angle is outside it.
            if "angle_minimising" not in self.parts:
                if abs(m.angle_deg) <= c.sigma_align_ang_deg:
                    return None
                return self._turn(m, f"Needle heads {m.angle_deg:+.1f}° off the target: rotating horizontally.")
            # The part angle_minimising: σ_align^ang says when the heading needs a correction; the
            # correction then minimises the angle (until it is within half a Δ_H step or changes
            # sign) rather than stopping at the edge of the band, which left every approach 3° off
            # at the trocar, ~50 px beside a target 1000 px away (docs/closed-loop.md).
            sign_now = _sign(m.angle_deg)
            if abs(m.angle_deg) > c.sigma_align_ang_deg and not self._minimizing_sign:
                self._minimizing_sign = sign_now
            done = abs(m.angle_deg) <= 0.5 * c.step_h_deg * self.step_scale or sign_now != self._minimizing_sign
            if not self._minimizing_sign or done:
                self._minimizing_sign = 0.0
                return None
            why = f"Needle heads {m.angle_deg:+.1f}° off the target: rotating horizontally."
        else:
            if abs(m.line_offset_px) <= self.alignment_band_px():
                return None
            why = f"Target is {m.line_offset_px:+.1f} px off the needle line: rotating horizontally."
        return self._turn(m, why)

    def _turn(self, m: Measures, why: str) -> Decision:
        """One Δ_H turn toward the target (the heading's sign, or the pre-trocar probing direction)."""
        c = self.config
        err = m.angle_deg if m.d_n_t_px > c.sigma_close_px or not m.trocar_based else m.line_offset_px
        sign = _sign(err)
        if not m.trocar_based:  # keep turning one way until two needle lines locate the trocar
            self._probe_sign = self._probe_sign or sign
            sign = self._probe_sign
        return Decision("horizontal_alignment", None, NeedleCommand(0.0, sign * c.step_h_deg, 0.0),
                        m.numbers(), why)

    def shadow_enabling(self, f: Features, m: Measures) -> Decision:
        c = self.config
        if m.d_n_t_px > c.sigma_close_px:
            cmd = NeedleCommand(_sign(m.ahead_px) * c.step_r_mm, 0.0, 0.0)
            why = "No needle shadow yet: moving the tip toward the target along its axis."
        else:
            cmd = NeedleCommand(0.0, 0.0, -c.step_v_deg)
            why = "No needle shadow yet and the tip is close: rotating down to bring the shadow out."
        return Decision("shadow_enabling", "a", cmd, m.numbers(), why)

    def light_correction(self, m: Measures, why: str) -> Decision:
        # Hook for issue 7: a manual or automatic light move resumes the approach from here.
        return Decision(LIGHT_NEEDED, None, STOP, m.numbers(), why)

    def shadow_alignment(self, f: Features, m: Measures) -> Decision:
        c = self.config
        if esp_ill_conditioned(m, c.collinear_sin):
            return self.light_correction(m, OVERLAP_WHY["collinear"])
        diff = m.d_lp_esp_px - m.d_lp_ts_px
        if abs(diff) <= c.sigma_app_px:
            ahead = self.behind_target(f, m)
            cmd = NeedleCommand((1.0 if ahead else -1.0) * c.step_r_mm, 0.0, 0.0)
            why = ("Shadow trajectory passes the target shadow: inserting." if ahead
                   else "Shadow trajectory passes the target shadow, tip past the target: retracting.")
            return Decision("insertion", "d", cmd, m.numbers(), why)
        # Last resort of the threshold tuning: MoveNeedle(J_n, Δ_R) read as "keep inserting while
        # rotating", which walks the tip out of a rotate-only cycle.
        dr = ((1.0 if self.behind_target(f, m) else -1.0) * c.step_r_mm) if self.insert_while_rotating else 0.0
        if diff > 0:  # d_lp_ts < d_lp_esp: the trajectory passes above the target
            return Decision("shadow_alignment", "c", NeedleCommand(dr, 0.0, -c.step_v_deg), m.numbers(),
                            "Needle trajectory passes above the target: rotating down.")
        return Decision("shadow_alignment", "b", NeedleCommand(dr, 0.0, c.step_v_deg), m.numbers(),
                        "Needle trajectory passes below the target: rotating up.")

    @staticmethod
    def behind_target(f: Features, m: Measures) -> bool:
        """Algo-1 line 9: d(nrcm→n) < d(nrcm→t), or the tip-based test before a trocar estimate."""
        if f.needle_trocar_px is None:
            return m.ahead_px > 0
        c, n, t = f.needle_trocar_px, f.needle_tip_px, f.target_px
        return math.hypot(*(n - c)) < math.hypot(*(t - c))

    def decide(self, f: Features) -> Decision:
        if not f.needle_visible:
            return Decision("no_needle", None, STOP, {}, "The needle tip is not in view: stopping.", done=True)
        self._track_cycle(f)
        if self.hover_tuning and "hover_tuning" in self.parts:
            self._track_hover(f)
        d = self.rules(f)
        if "cycle_stop" in self.parts and self._spent_cycle(f, d):
            return self.stuck_in_cycle(d)
        if self.step_scale != 1.0 and not d.command.is_zero():
            d = replace(d, command=d.command.scaled(self.step_scale),
                        numbers={**d.numbers, "step_scale": self.step_scale, "handoff_scale": self.handoff_scale})
        return d

    def _spent_cycle(self, f: Features, d: Decision) -> bool:
        """Whether this frame ends :data:`STUCK_PERIODS` periods of a two-frame cycle through a
        safety retreat, at the last stage of the tuning (the widest hand-off, inserting while rotating).

        A frame without the shadow is the same frame by its tip alone: in yolo seed 1927747983 the
        shadow, read 42.9 px from the tip at one pose, was gone at the other (taken as under the tip),
        with the tip at one pixel, for its last 400 steps."""
        key = self._frame_key(f) or _rounded_px(f.needle_tip_px)
        prev = self._recent
        back = prev[0][0] if len(prev) == 2 else None
        repeats = (back is not None and len(key) == len(back) and "safety" in (d.phase, prev[1][1])
                   and max(abs(a - b) for a, b in zip(key, back, strict=True)) <= SAME_FRAME_PX
                   and self._tuning_spent())
        self._cycle_frames = self._cycle_frames + 1 if repeats else 0
        gap = d.numbers.get("d_n_ns_px") if f.needle_shadow_tip_px is not None else None  # 0 if inferred
        self._recent = [*prev[-1:], (key, d.phase, gap)]
        return self._cycle_frames >= 2 * STUCK_PERIODS

    def _tuning_spent(self) -> bool:
        """Every tuning that is on has reached its last stage (the widest hand-off, inserting while
        rotating; or, without the widening, the finest step)."""
        if "handoff_widening" in self.parts:
            return self.handoff_scale == LAST_HANDOFF_SCALE and self.insert_while_rotating
        return "step_tuning" not in self.parts or self.step_scale == MIN_STEP_SCALE

    def stuck_in_cycle(self, d: Decision) -> Decision:
        """Stop for the surgeon: the shadow cannot tell the tip's height where it is."""
        gaps = [g for _, _, g in self._recent]
        seen = [g for g in gaps if g is not None]
        if seen and len(seen) == len(gaps):
            read = "read " + " and ".join(f"{g:.1f}" for g in seen) + " px from the tip"
        elif seen:
            read = f"read {seen[0]:.1f} px from the tip at one and was gone at the other"
        else:
            read = "was not seen"
        n = d.numbers
        where = f", the tip {n['d_n_t_px']:.0f} px from the target" if "d_n_t_px" in n else ""
        return Decision(
            STUCK, None, STOP, {**n, "step_scale": self.step_scale, "handoff_scale": self.handoff_scale},
            f"{STUCK_PERIODS} times over the same two poses have come back, one 1/{1 / MIN_STEP_SCALE:.0f} step "
            f"apart, the tip's shadow {read}: safety backs off at one and shadow alignment goes down again at the "
            f"other, with the finest steps and the widest hand-off ({self.config.sigma_app_px * self.handoff_scale:.0f} "
            f"px) already tried. So near the needle the shadow cannot tell the tip's height: stopping for the "
            f"surgeon{where} (move the light, or hand off to iOCT by hand).",
            done=True,
        )

    def rules(self, f: Features) -> Decision:
        c = self.config
        m = self.inferred_overlap(f, measure(f))
        if self._inferred_frames > MAX_INFERRED_FRAMES:
            if not ("phantom_shadow" in self.parts and tip_in_dark(f) and m.d_n_t_px > c.sigma_close_px):
                return self.light_correction(m, OVERLAP_WHY["stays_hidden"])
            m = self.forget_shadow(m)
            d = self.rules_on(f, m)
            return replace(d, explanation=PHANTOM_WHY + d.explanation)
        return self.rules_on(f, m)

    def forget_shadow(self, m: Measures) -> Measures:
        """Drop a shadow taken as under the tip: no longer met, and never seen."""
        self._last_d_n_ns_px, self._inferred_frames, self._shadow_seen = None, 0, False
        return replace(m, d_n_ns_px=None)

    def rules_on(self, f: Features, m: Measures) -> Decision:
        """The rules in their priority order, on this frame's measures."""
        c = self.config
        for rule in (lambda: self.landing(f, m, c.sigma_app_px * self.handoff_scale),
                     lambda: self.safety(m, c.sigma_app_px, "maybe_met" in self.parts
                                         and maybe_met(f, m.d_n_ns_px, c.sigma_app_px)),
                     lambda: self.horizontal(m)):
            d = rule()
            if d is not None:
                return d
        case = overlap_case(f, m, c.collinear_sin, self._shadow_seen, c.sigma_close_px, "dark_retina" in self.parts)
        if case is not None:  # the paper's Fig. diffcase (shared with eyels+): stop, ask for the light
            return self.light_correction(m, OVERLAP_WHY[case])
        if m.d_n_ns_px is None:
            return self.shadow_enabling(f, m)
        return self.shadow_alignment(f, m)
