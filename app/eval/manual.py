"""Manual needle jogs under the retina shield: the operator's commands take the controller's path.

A jog is checked like any other motion: the shield sees a fresh frame first (its reading and the
needle's pose), then the jog. The shield may shrink it to what fits; a jog it would turn into a
retraction, a hold or a stop for the light is refused instead (the operator asked for a motion, not
for another one), and nothing moves. Every jog, applied or refused, is recorded in the session's
history with its explanation.
"""

from __future__ import annotations

import math

from app.config import InstrumentPose
from app.control.base import Decision
from app.errors import UserError
from app.eval.session import Session, StepRecord
from app.sim.state import NeedleCommand

MAX_JOG_R_MM = 2.0  # the largest manual insertion or retraction in one jog
MAX_JOG_DEG = 10.0  # the largest manual rotation in one jog
MANUAL = "manual"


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


def jog(session: Session, cmd: NeedleCommand) -> StepRecord:
    """Apply one manual jog through the retina shield; returns its record (``applied`` is zero
    when it was refused, and the decision's explanation says why)."""
    check_jog(session, cmd)
    features = session.perceive()
    session.show_shield(features)
    asked = Decision(MANUAL, None, cmd, {}, f"Manual jog Δr {cmd.dr_mm:+.3f} mm, Δθh {cmd.dh_deg:+.2f}°, "
                                          f"Δθv {cmd.dv_deg:+.2f}°.")
    checked = session.shielded(asked)
    if checked.command != cmd and not _same_direction(checked.command, cmd):
        checked = Decision(MANUAL, "safety", NeedleCommand(), checked.numbers,
                           f"Manual jog refused: {checked.explanation}")
    return session.apply(features, checked)


def _same_direction(shrunk: NeedleCommand, cmd: NeedleCommand) -> bool:
    """Whether ``shrunk`` is ``cmd`` scaled by a fraction in (0, 1]."""
    if shrunk.is_zero():
        return False
    pairs = ((shrunk.dr_mm, cmd.dr_mm), (shrunk.dh_deg, cmd.dh_deg), (shrunk.dv_deg, cmd.dv_deg))
    return all(s * c >= 0.0 and abs(s) <= abs(c) + 1e-12 for s, c in pairs)
