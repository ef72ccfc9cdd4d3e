"""Manual needle jogs under the retina shield: the operator's commands take the controller's path.

A jog is checked like any other motion: the shield sees a fresh frame first (its reading and the
needle's pose), then the jog. The shield may shrink it to what fits; a jog it would turn into a
retraction, a hold or a stop for the light is refused instead (the operator asked for a motion, not
for another one), and nothing moves. Every jog, applied or refused, is recorded in the session's
history with its explanation.

The operator also ends an episode by hand: the hand-off to iOCT (landed by hand, with the landing
errors recorded) or the abort (a retraction along the needle axis to the trocar's safe depth).
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from app.config import InstrumentPose
from app.control.base import Decision
from app.errors import UserError
from app.eval.session import Session, StepRecord
from app.geometry.eye import vertical_clearance_mm
from app.geometry.kinematics import pose_from_tip
from app.perception.features import Features
from app.sim.state import NeedleCommand

MAX_JOG_R_MM = 2.0  # the largest manual insertion or retraction in one jog
MAX_JOG_DEG = 10.0  # the largest manual rotation in one jog
MANUAL = "manual"
# Where "retract to safe depth" and the abort take the tip: this far past the trocar along the
# needle axis, far from the retina under it. Near the trocar the eye's wall is near too, and the
# shield (which keeps its margin from the whole sphere) may stop the retraction a little deeper.
SAFE_DEPTH_MM = 3.0
HANDED_OFF_BY_HAND = "handed off to iOCT by hand"
ABORTED = "aborted by the operator"
STILL_OPEN = (None, "stuck")  # outcomes the operator may still act on (a stop for the surgeon)


def check_open(session: Session, what: str) -> None:
    """Raise :class:`UserError` when the episode is over (landed or failed): press Reset."""
    if session.outcome not in STILL_OPEN:
        detail = f", {session.reason}" if session.reason else ""
        raise UserError(f"{what}: the episode is over ({session.outcome}{detail}); press Reset")


def check_jog(session: Session, cmd: NeedleCommand) -> None:
    """Raise :class:`UserError` naming the field when ``cmd`` is not a jog the needle can make."""
    for name, value, limit in (("dr_mm", cmd.dr_mm, MAX_JOG_R_MM), ("dh_deg", cmd.dh_deg, MAX_JOG_DEG),
                               ("dv_deg", cmd.dv_deg, MAX_JOG_DEG)):
        if not math.isfinite(value) or abs(value) > limit:
            raise UserError(f"jog {name}: {value!r} is not a number within ±{limit:g}")
    new = session.state.needle.moved(cmd)
    pose = InstrumentPose.model_construct(r_mm=new.r_mm, theta_h_deg=new.theta_h_deg, theta_v_deg=new.theta_v_deg)
    why = session.state.config.needle.limits.violation(pose)
    if why is not None:
        raise UserError(f"jog: it would put the needle at {why} (the joint limits)")


def fresh_frame(session: Session) -> Features:
    """Perceive the scene now and show that frame to the retina shield (before any check)."""
    features = session.perceive()
    session.show_shield(features)
    return features


def jog(session: Session, cmd: NeedleCommand, features: Features | None = None,
        phase: str = MANUAL) -> StepRecord:
    """Apply one manual jog through the retina shield; returns its record (``applied`` is zero
    when it was refused, and the decision's explanation says why).

    ``features``: a frame of the needle's pose now that the shield has already been shown
    (:func:`fresh_frame`); without it a fresh one is perceived. ``phase`` labels the record
    (the shared-control mode the jog came from)."""
    check_open(session, "jog")
    check_jog(session, cmd)
    if features is None:
        features = fresh_frame(session)
    asked = Decision(phase, None, cmd, {}, f"Manual jog Δr {cmd.dr_mm:+.3f} mm, Δθh {cmd.dh_deg:+.2f}°, "
                                           f"Δθv {cmd.dv_deg:+.2f}°.")
    checked = session.shielded(asked)
    if checked.command != cmd and not _same_direction(checked.command, cmd):
        checked = Decision(phase, "safety", NeedleCommand(), checked.numbers,
                           f"Manual jog refused, nothing moved: {checked.explanation}")
    return _applied(session, features, checked)


def retract_to_safe_depth(session: Session, phase: str = MANUAL) -> StepRecord | None:
    """Retract along the needle axis until the tip is :data:`SAFE_DEPTH_MM` past the trocar, or
    as far as the shield allows toward it (None when the tip is there or shallower already)."""
    check_open(session, "retract")
    r_mm = session.state.needle.r_mm
    safe_mm = max(SAFE_DEPTH_MM, session.state.config.needle.limits.r_min_mm)
    if r_mm <= safe_mm:
        return None
    features = fresh_frame(session)
    back = NeedleCommand(safe_mm - r_mm, 0.0, 0.0)
    asked = Decision(phase, "safety", back, {}, f"Retracting {r_mm - safe_mm:.2f} mm along the needle "
                                                 f"to the safe depth ({safe_mm:g} mm past the trocar).")
    return _applied(session, features, session.shielded(asked))


def abort(session: Session) -> StepRecord | None:
    """End the episode as failed ("aborted by the operator") after retracting to the safe depth."""
    rec = retract_to_safe_depth(session, phase="abort")
    if session.outcome in STILL_OPEN:  # a retraction never touches the retina, but say so if it did
        session.outcome, session.reason = "failed", ABORTED
    return rec


def landing_errors(session: Session) -> dict[str, float]:
    """Where the tip is against the target now: xy and depth errors, clearance (mm)."""
    s = session.state
    tip, target = s.needle_tip_mm, s.target_mm
    last = session.history[-1].clearance_mm if session.history else session.min_clearance_mm
    return {
        "xy_error_mm": round(float(np.hypot(*(tip[:2] - target[:2]))), 5),
        "depth_error_mm": round(float(tip[2] - target[2]), 5),
        "depth_to_retina_mm": round(float(vertical_clearance_mm(tip, s.scene.eye_radius_mm)), 5),
        "clearance_mm": round(float(last), 5),
    }


def hand_off(session: Session) -> dict:
    """End the episode as landed by hand (the operator hands off to iOCT); returns its record:
    the step it happened at, the target's type and the landing errors."""
    check_open(session, "hand-off")
    record = {"step": len(session.history), "target_type": session.state.target_type,
              **landing_errors(session)}
    session.outcome, session.reason = "landed", HANDED_OFF_BY_HAND
    return record


def jog_toward(session: Session, tip_mm: np.ndarray, max_dr_mm: float = MAX_JOG_R_MM,
               max_deg: float = MAX_JOG_DEG, tol_mm: float = 0.005, tol_deg: float = 0.02) -> NeedleCommand:
    """A scripted operator's next jog toward putting the tip at ``tip_mm`` (zero once there):
    one joint at a time, each within the given step sizes; a retraction first, then θh, θv, and
    the insertion last (the tip comes in along the axis, never sideways near the retina)."""
    r_mm, th_rad, tv_rad = (float(v) for v in pose_from_tip(session.state.scene.needle_rcm_mm, tip_mm))
    now = session.state.needle
    dr = r_mm - now.r_mm
    dh = (math.degrees(th_rad) - now.theta_h_deg + 180.0) % 360.0 - 180.0
    dv = math.degrees(tv_rad) - now.theta_v_deg
    if dr < -tol_mm:
        return NeedleCommand(max(dr, -max_dr_mm), 0.0, 0.0)
    if abs(dh) > tol_deg:
        return NeedleCommand(0.0, float(np.clip(dh, -max_deg, max_deg)), 0.0)
    if abs(dv) > tol_deg:
        return NeedleCommand(0.0, 0.0, float(np.clip(dv, -max_deg, max_deg)))
    if dr > tol_mm:
        return NeedleCommand(min(dr, max_dr_mm), 0.0, 0.0)
    return NeedleCommand()


def scripted_approach(session: Session, send: Callable[[NeedleCommand], StepRecord],
                      start_height_mm: float = 2.0, lowest_height_mm: float = 0.5, fine_mm: float = 0.1,
                      fine_deg: float = 1.0, max_cut: int = 3, max_jogs: int = 200) -> int:
    """A scripted operator's approach by jogs alone (``send`` makes one: a dashboard click or
    :meth:`SharedControl.jog`); returns the number of jogs sent.

    The tip goes in large jogs to ``start_height_mm`` straight above the target, then down in
    ``fine_mm`` jogs (which give the shield frames to read the shadow by) to ``lowest_height_mm``.
    When the shield shrinks or refuses a jog, the operator settles straight above the target at
    the height reached and tries lower again; after ``max_cut`` such cuts in a row it stops there
    (the hand-off is the operator's to make)."""
    target = np.asarray(session.state.target_mm, dtype=float)
    sent = 0

    def go(height_mm: float, max_dr_mm: float, max_deg: float) -> bool:
        """Jog to ``height_mm`` above the target; False when the shield or the limits cut a jog."""
        nonlocal sent
        aim = target + np.array([0.0, 0.0, height_mm])
        while sent < max_jogs:
            cmd = jog_toward(session, aim, max_dr_mm, max_deg)
            if cmd.is_zero():
                return True
            rec = send(cmd)
            sent += 1
            if rec.clipped or "Retina shield" in rec.decision.explanation:
                return False
        return False

    def settle() -> float:
        """Straight above the target at the height the tip reached; returns that height."""
        height_mm = float(session.state.needle_tip_mm[2] - target[2]) + 0.02
        go(height_mm, fine_mm, fine_deg)
        return height_mm

    height = start_height_mm if go(start_height_mm, MAX_JOG_R_MM, MAX_JOG_DEG) else settle()
    cut = 0  # descents cut short in a row
    while height - fine_mm >= lowest_height_mm - 1e-9 and cut < max_cut and sent < max_jogs:
        if go(height - fine_mm, fine_mm, fine_deg):
            height, cut = height - fine_mm, 0
        else:
            height, cut = settle(), cut + 1
    return sent


def _applied(session: Session, features: Features, checked: Decision) -> StepRecord:
    rec = session.apply(features, checked)
    if rec.contact:  # the shield makes this unreachable; the episode would end as a step's does
        session.outcome, session.reason = "failed", "retina contact"
    return rec


def _same_direction(shrunk: NeedleCommand, cmd: NeedleCommand) -> bool:
    """Whether ``shrunk`` is ``cmd`` scaled by a fraction in (0, 1]."""
    if shrunk.is_zero():
        return False
    pairs = ((shrunk.dr_mm, cmd.dr_mm), (shrunk.dh_deg, cmd.dh_deg), (shrunk.dv_deg, cmd.dv_deg))
    return all(s * c >= 0.0 and abs(s) <= abs(c) + 1e-12 for s, c in pairs)
