"""eyels+'s image gains: what each command did to the image, learned online, and the tip height.

A mixin of :class:`~app.control.eyels_plus.EyeLSPlusController` (its decision rules live there):
- the tip's image motion per (ΔR, ΔV) and the gap's, by recursive least squares (:mod:`rls`);
- the robot's step error as the image shows it, from runs of pure axial moves;
- the tip height from probes (:mod:`tip_height`), a secant lower bound between probes, and what
  the retina guard may rely on (:meth:`safety_model`: upper bounds only).
"""

from __future__ import annotations

import math
from collections import deque

from app.control.config import ControllerConfig
from app.control.guard import MARGIN_MM, PRIOR_K_PX_PER_MM, Z_FRAME, SafetyModel
from app.control.measure import Measures
from app.control.rls import RLS2
from app.control.tip_height import TipHeight
from app.perception.features import Features
from app.sim.state import NeedleCommand

DEFAULT_TIP_PX_PER_MM = 30.0  # before the first insertion shows it
DEFAULT_DIFF_PX_PER_DEG = 8.0  # change of d_lp_esp − d_lp_ts per degree up, before measured
MIN_SAMPLES = 3  # steps before a learned gain replaces the default
TIP_RLS_SAMPLES = 20.0  # about how many steps the tip-gain fit averages (forgetting 0.95)
MOTION_EMA = 0.1
NOISY_PX = 0.5  # gap noise above which a probe uses full, repeated axial moves


class PlusEstimates:
    config: ControllerConfig

    def reset_estimates(self) -> None:
        c = self.config
        self._prev: tuple[Measures, NeedleCommand] | None = None
        self.tip_px_per_mm = DEFAULT_TIP_PX_PER_MM
        self._tip = RLS2((-DEFAULT_TIP_PX_PER_MM * c.step_r_mm, 0.0))  # Δahead per (ΔR, ΔV) in steps
        self._gap = RLS2()  # Δ(tip–shadow gap) per (ΔR, ΔV) in steps
        self.gap_px_per_mm_ins: float | None = None  # Δgap per mm of insertion (running fit)
        self.tip_h = TipHeight(c)  # the gap-per-height gain from probes, with error bars (see height.py)
        self._probe_leg = 0  # moves made in the present probe direction
        self._probe_dir = -1.0  # a probe starts by backing off
        self._probing_now = False  # the last decision was a probe move
        self._probe_moves = 0
        self._motion_n = 0
        self._axial: deque[tuple[float, float]] = deque(maxlen=12)  # (ΔR, Δahead) of this run of axial moves
        self._motion_var = 0.0  # running mean square of the relative motion error (see _track_motion_error)
        self._decided = False  # whether the last command sent was this controller's own
        self.secant_height_mm: float | None = None  # a lower bound on the tip height (see _learn)
        self.diff_px_per_deg = DEFAULT_DIFF_PX_PER_DEG

    def notify_sent(self, cmd: NeedleCommand) -> None:
        """The command really sent after this controller's decision (the retina guard may shrink it);
        a move sent without a decision (the watchdog's) leaves nothing to learn from."""
        if self._decided and self._prev is not None:
            self._prev = (self._prev[0], cmd)
        else:
            self._prev = None
        self._decided = False

    def sent_instead(self, cmd: NeedleCommand) -> None:
        """The retina shield sent ``cmd`` in place of this frame's command: learn from that one."""
        if self._prev is not None:
            self._prev = (self._prev[0], cmd)

    def _learn(self, m: Measures, f: Features) -> None:
        """Refine the image gains from what the last command did (ΔR, ΔV → Δahead, Δgap, Δesp)."""
        c = self.config
        cmd = None if self._prev is None else self._prev[1]
        x_r = 0.0 if cmd is None else cmd.dr_mm / c.step_r_mm  # scaled for conditioning
        x_v = 0.0 if cmd is None else cmd.dv_deg / c.step_v_deg
        # The tip gain averages ~TIP_RLS_SAMPLES steps, each as noisy as the gap (two tips' jitter).
        tip_rel_se = (self.tip_h.sigma_px / (self.tip_px_per_mm * c.step_r_mm) + self.motion_rel_sd) \
            / math.sqrt(TIP_RLS_SAMPLES)
        predicted = self._gap.theta[0] * x_r + self._gap.theta[1] * x_v
        self.tip_h.observe(f, cmd, predicted, self.tip_px_per_mm, tip_rel_se, self.motion_rel_sd)
        if self._prev is None:
            return
        pm, cmd = self._prev
        if cmd.dr_mm == 0.0 and cmd.dv_deg == 0.0:
            return
        self.secant_height_mm = self._secant_height(pm, m, cmd)
        if cmd.dv_deg == 0.0 and cmd.dh_deg == 0.0:  # a pure axial move: how far off was it?
            self._track_motion_error(cmd.dr_mm, m.ahead_px - pm.ahead_px)
        else:
            self._axial.clear()
        self._tip.update(x_r, x_v, m.ahead_px - pm.ahead_px)
        if self._tip.n >= MIN_SAMPLES:  # s·cos θv lies between a steep and a level needle
            s_px = c.image_px_per_mm
            self.tip_px_per_mm = min(max(-self._tip.theta[0] / c.step_r_mm, 0.15 * s_px), 0.98 * s_px)
        if pm.d_n_ns_px is not None and m.d_n_ns_px is not None and m.d_n_ns_px > 0 and pm.d_n_ns_px > 0:
            self._gap.update(x_r, x_v, m.d_n_ns_px - pm.d_n_ns_px)
            q = -self._gap.theta[0] / c.step_r_mm
            if self._gap.n >= MIN_SAMPLES and q > 0.5:
                self.gap_px_per_mm_ins = q
        if abs(cmd.dv_deg) > 0.2 * c.step_v_deg and pm.d_lp_esp_px is not None and m.d_lp_esp_px is not None:
            j = (m.d_lp_esp_px - pm.d_lp_esp_px) / cmd.dv_deg
            if 0.5 < j < 500:
                self.diff_px_per_deg = 0.5 * self.diff_px_per_deg + 0.5 * j

    def _track_motion_error(self, dr_mm: float, moved_px: float) -> None:
        """How far a pure axial move's image motion departs from the command, relative: the robot's
        step error as the image shows it; it widens every gain bound. The reference is the image
        motion per mm of the other axial moves of the same run (same pose, same gain)."""
        others = list(self._axial)
        self._axial.append((dr_mm, moved_px))
        if len(others) < 2:
            return
        gain = sum(d * mv for d, mv in others) / sum(d * d for d, _ in others)
        predicted = dr_mm * gain
        if abs(predicted) < 1.0:
            return
        rel = min(abs(moved_px - predicted) / abs(predicted), 1.0)
        # The image noise moves the tip too (a difference of two frames, as noisy as the gap): only
        # what is left beyond it is the robot's.
        noise = self.tip_h.sigma_px / abs(predicted)
        robot_sq = max(rel * rel - noise * noise * (1.0 + 1.0 / len(others)), 0.0)  # the reference is noisy too
        self._motion_n += 1
        w = max(MOTION_EMA, 1.0 / self._motion_n)  # the first moves count fully
        self._motion_var = (1.0 - w) * self._motion_var + w * robot_sq

    @property
    def motion_rel_sd(self) -> float:
        return math.sqrt(self._motion_var)

    def _secant_height(self, pm: Measures, m: Measures, cmd: NeedleCommand) -> float | None:
        """A lower bound on the tip height from the last step alone, immune to a drifting gain fit.

        An insertion with a downward (or no) rotation lowers the tip by at least ΔR·sin θv, and
        the gap shrinks no faster than linearly in height near the retina (it is convex there),
        so h ≥ gap·ΔR·sin θv / |Δgap|. The RLS fit of k cannot tell ΔR from ΔV when they always
        move together and then overestimates h; this bound needs no such separation.
        """
        if pm.d_n_ns_px is None or m.d_n_ns_px is None or m.d_n_ns_px <= 0.0:
            return None
        shrink_px = pm.d_n_ns_px - m.d_n_ns_px
        if cmd.dr_mm <= 0.0 or cmd.dv_deg > 0.0 or shrink_px <= 1e-6:
            # No fresh secant: carry the last bound. A shrinking gap scales it down linearly (still a
            # lower bound where the gap is convex in height); a growing one leaves it as it was.
            last = self.secant_height_mm
            return None if last is None else last * min(1.0, m.d_n_ns_px / pm.d_n_ns_px)
        # A noisy image may show a shrink that is too small: take it as large as the noise allows.
        shrink_px += Z_FRAME * math.sqrt(2.0) * self.tip_h.sigma_px
        descent_mm = cmd.dr_mm * self.tip_h.rate[1]  # the least the insertion can have lowered the tip
        return max(m.d_n_ns_px - Z_FRAME * self.tip_h.sigma_px, 0.0) * descent_mm / shrink_px

    def _bounds(self, m: Measures):
        return self.tip_h.carried() if m.d_n_ns_px is not None else None

    def gap_px_per_mm_height(self, m: Measures) -> float | None:
        """k: tip–shadow gap per mm of tip height (a trusted probe, else the running fit)."""
        b = self._bounds(m)
        if b is not None:
            return b.k_px_per_mm
        if self.gap_px_per_mm_ins is None:
            return None
        # The running fit swings when ΔR and ΔV alternate; above the calibrated bound it only means
        # a lower height (still a lower bound on it once clipped) and a jumping stand-off aim.
        return min(self.gap_px_per_mm_ins / self.tip_h.rate[0], PRIOR_K_PX_PER_MM)

    def height_mm(self, m: Measures) -> float | None:
        b = self._bounds(m)
        if b is not None:
            return b.h_mm
        k = self.gap_px_per_mm_height(m)
        return None if k is None or m.d_n_ns_px is None else m.d_n_ns_px / k

    def height_low_mm(self, m: Measures) -> float | None:
        """A lower bound on the height: the probe's, else the running fit's with the noise taken off."""
        b = self._bounds(m)
        if b is not None:
            return b.h_low_mm
        k = self.gap_px_per_mm_height(m)
        if k is None or m.d_n_ns_px is None:
            return None
        return max(m.d_n_ns_px - Z_FRAME * self.tip_h.sigma_px, 0.0) / k

    def probe_fresh(self, m: Measures) -> bool:
        """A gain measured by pure axial moves near the present gap, with a small enough error."""
        return m.d_n_ns_px is not None and self.tip_h.trusted

    def safety_model(self, f: Features) -> SafetyModel:
        """What the retina guard may rely on: upper bounds only."""
        return SafetyModel(self.tip_h.k_high(), self.tip_h.descent_high(), self.tip_h.lever_high_mm(f))

    def near_prior_floor(self) -> bool:
        """The gap is near where the guard, without a measured gain, stops every descent."""
        r = self.tip_h.reading
        if r is None:
            return False
        floor_px = PRIOR_K_PX_PER_MM * (self.config.needle_radius_mm + MARGIN_MM)
        return r.gap_px - Z_FRAME * self.tip_h.sigma_px <= 1.3 * floor_px

    def _probe_move(self, continuing: bool) -> float:
        """One axial probe move: back off first; in a noisy image full moves in legs, for a long baseline."""
        c = self.config
        noisy = self.tip_h.sigma_px >= NOISY_PX
        leg = min(2 + int(self.tip_h.sigma_px), 6) if noisy else 1
        if not continuing:
            self._probe_dir, self._probe_leg, self._probe_moves = -1.0, 0, 0
        self._probe_moves += 1
        dr = self._probe_dir * (c.step_r_mm if noisy else 0.5 * c.step_r_mm)
        self._probe_leg += 1
        if self._probe_leg >= leg:
            self._probe_dir, self._probe_leg = -self._probe_dir, 0
        return dr
