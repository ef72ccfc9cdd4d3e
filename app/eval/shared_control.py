"""Shared control of one session: who drives the needle (auto, manual, assist), and a log of it.

- **auto**: the controller drives (:meth:`Session.step`); jogs are refused.
- **manual**: the operator jogs (:func:`app.eval.manual.jog`); the controller still decides on each
  frame, and its suggested command with its one-sentence reason is kept in :attr:`suggestion`,
  never applied.
- **assist**: the operator's jogs, with the controller's horizontal alignment kept: a jog without a
  Δθh of its own takes the controller's Δθh (the operator sets depth and elevation).

Switching modes moves nothing. The controller is told, through ``sent_instead`` (the hook the
shield's changes use), what was sent in place of its last decision: the operator's jog, or nothing
when its suggestion was left; so it resumes in auto from where the needle really is.

Every mode switch, hand-off, retraction and abort is logged in :attr:`events` with its step index.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from app.control.base import Decision
from app.errors import UserError
from app.eval import manual
from app.eval.session import Session, StepRecord
from app.perception.features import Features
from app.sim.state import NeedleCommand, SimState

AUTO, ASSIST = "auto", "assist"
MODES = (AUTO, manual.MANUAL, ASSIST)


@dataclass(frozen=True)
class ControlEvent:
    step: int  # the number of steps in the session's history when it happened
    kind: str  # "mode" | "hand_off" | "retract" | "abort"
    detail: dict = field(default_factory=dict)

    def to_json(self) -> dict:
        return {"step": self.step, "kind": self.kind, **self.detail}


def assisted(operator: NeedleCommand, suggested: NeedleCommand | None) -> NeedleCommand:
    """The assist mode's command: the operator's, with the controller's Δθh unless the operator
    gave one."""
    if suggested is None or operator.dh_deg != 0.0:
        return operator
    return NeedleCommand(operator.dr_mm, suggested.dh_deg, operator.dv_deg)


class SharedControl:
    """The mode of one session, the controller's suggestion, and the log of operator actions."""

    def __init__(self, session: Session) -> None:
        self.session = session
        self.mode = AUTO
        self.events: list[ControlEvent] = []
        self.suggestion: Decision | None = None
        self.hand_off_record: dict | None = None
        self._frame: tuple[SimState, Features] | None = None  # the frame the suggestion was made on
        self._unanswered = False  # the controller's last decision is a suggestion it was told nothing of

    def reset(self) -> None:
        """A new episode: the log and the suggestion start afresh; the mode stays."""
        self.events = []
        self.suggestion = None
        self.hand_off_record = None
        self._frame, self._unanswered = None, False  # the session reset its controller
        if self.mode != AUTO:
            self._suggest()

    def _log(self, kind: str, **detail) -> ControlEvent:
        ev = ControlEvent(len(self.session.history), kind, detail)
        self.events.append(ev)
        return ev

    # -- modes --------------------------------------------------------------------------------
    def set_mode(self, mode: str) -> None:
        if mode not in MODES:
            raise UserError(f"mode: {mode!r} (allowed: {', '.join(MODES)})")
        if mode == self.mode:
            return
        previous, self.mode = self.mode, mode
        self._log("mode", mode=mode, previous=previous)
        if mode == AUTO:
            self._answer(NeedleCommand())  # the suggestion nobody applied: nothing was sent
            self.suggestion, self._frame = None, None
        elif self.session.outcome in manual.STILL_OPEN:
            self._suggest()

    def _answer(self, sent: NeedleCommand) -> None:
        """Tell the controller what was sent in place of its last decision, if it was a suggestion."""
        if self._unanswered:
            self.session.controller.sent_instead(sent)
            self._unanswered = False

    def _suggest(self) -> None:
        """The controller's next decision on a fresh frame, as the shield would let it be sent."""
        s = self.session
        self._answer(NeedleCommand())  # a suggestion left for a newer one: nothing was sent
        features = manual.fresh_frame(s)
        self._frame = (s.state, features)
        self.suggestion = s.shielded(s.controller.decide(features))
        self._unanswered = True

    def _frame_now(self) -> Features | None:
        """The suggestion's frame while the needle has not moved since (the shield has seen it)."""
        if self._frame is not None and self._frame[0] is self.session.state:
            return self._frame[1]
        return None

    # -- the operator's commands --------------------------------------------------------------
    def jog(self, cmd: NeedleCommand) -> StepRecord:
        """One operator jog in manual or assist mode (refused in auto: the controller drives)."""
        if self.mode == AUTO:
            raise UserError("jog: the mode is auto (the controller drives); switch to manual or assist")
        manual.check_open(self.session, "jog")
        manual.check_jog(self.session, cmd)
        features = self._frame_now()
        if features is None:
            self._suggest()
            features = self._frame_now()
        if self.mode == ASSIST:
            cmd = assisted(cmd, self.suggestion.command if self.suggestion else None)
        rec = manual.jog(self.session, cmd, features, phase=self.mode)
        self._answer(rec.applied)
        self.refresh()
        return rec

    def retract_to_safe_depth(self) -> StepRecord | None:
        rec = manual.retract_to_safe_depth(self.session, phase=self.mode)
        if rec is not None:
            self._log("retract", r_mm=round(rec.state.needle.r_mm, 5))
            self._told(rec)
        return rec

    def abort(self) -> StepRecord | None:
        rec = manual.abort(self.session)
        self._log("abort", r_mm=round(self.session.state.needle.r_mm, 5))
        if rec is not None:
            self._told(rec)
        return rec

    def hand_off(self) -> dict:
        record = manual.hand_off(self.session)
        self.hand_off_record = record
        self._log("hand_off", **record)
        self._answer(NeedleCommand())
        self.suggestion, self._frame = None, None
        return record

    def _told(self, rec: StepRecord) -> None:
        """After an operator motion outside a jog: tell the controller, refresh the suggestion."""
        self._answer(rec.applied)
        self.suggestion, self._frame = None, None
        self.refresh()

    def refresh(self, controller_reset: bool = False) -> None:
        """A new suggestion for the scene now (manual and assist modes), e.g. after the light moved;
        ``controller_reset``: the controller is new or was reset (its last decision is gone)."""
        if controller_reset:
            self._unanswered = False
        if self.mode != AUTO and self.session.outcome in manual.STILL_OPEN:
            self._suggest()
        else:
            self._answer(NeedleCommand())
            self.suggestion, self._frame = None, None


__all__ = ["ASSIST", "AUTO", "MODES", "ControlEvent", "SharedControl", "assisted"]
