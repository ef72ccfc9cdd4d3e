"""Driving the needle by hand: the shared-control mode, jog buttons, keys, a tip gizmo, hand-off.

Every jog ends in :meth:`SessionLoop.jog`, i.e. in :func:`app.eval.manual.jog` under the retina
shield: a jog the shield refuses leaves a notification saying why, and nothing moves. Jog buttons
repeat while held (viser's ``on_hold``); keys I/K insert and retract, J/L turn θh, U/O turn θv.
The gizmo at the needle tip moves the tip about the trocar: a drag becomes the jog that takes the
tip there (shrunk to the largest jog), so it obeys the same shield and limits.
"""

from __future__ import annotations

import asyncio
import functools
import time

import numpy as np
import viser

from app.eval.manual import MAX_JOG_DEG, MAX_JOG_R_MM
from app.eval.session import StepRecord
from app.eval.shared_control import AUTO, MODES
from app.sim.state import NeedleCommand
from app.ui.control_lock import Guard, notify
from app.ui.light_panel import command_between, pose_for_tip
from app.ui.loop import SessionLoop

JOG_REPEAT_HZ = 4.0  # a held jog button repeats this often
# Repeats start this long after the press (as a key's autorepeat does): a click, even a slow one
# on a loaded browser, is one jog.
REPEAT_DELAY_S = 0.6
RELEASE_REORDER_S = 0.3  # how late a release may be handled after a repeat sent before it
DEFAULT_STEP_MM, DEFAULT_STEP_DEG = 0.2, 1.0
# (label, key, the unit command: which joint and which way; its size is the step size)
JOGS = (
    ("Insert +Δr", "I", NeedleCommand(1.0, 0.0, 0.0)),
    ("Retract −Δr", "K", NeedleCommand(-1.0, 0.0, 0.0)),
    ("θh −", "J", NeedleCommand(0.0, -1.0, 0.0)),
    ("θh +", "L", NeedleCommand(0.0, 1.0, 0.0)),
    ("θv +", "U", NeedleCommand(0.0, 0.0, 1.0)),
    ("θv −", "O", NeedleCommand(0.0, 0.0, -1.0)),
)


def scaled_jog(unit: NeedleCommand, step_mm: float, step_deg: float) -> NeedleCommand:
    return NeedleCommand(unit.dr_mm * step_mm, unit.dh_deg * step_deg, unit.dv_deg * step_deg)


def within_one_jog(cmd: NeedleCommand) -> NeedleCommand:
    """``cmd`` shrunk (direction kept) to the largest jog allowed."""
    worst = max(abs(cmd.dr_mm) / MAX_JOG_R_MM, abs(cmd.dh_deg) / MAX_JOG_DEG, abs(cmd.dv_deg) / MAX_JOG_DEG)
    return cmd if worst <= 1.0 else cmd.scaled(1.0 / worst)


def record_line(rec: StepRecord) -> str:
    a = rec.applied
    if rec.decision.situation == "safety" and a.is_zero():
        return rec.decision.explanation
    return (f"Applied Δr {a.dr_mm:+.3f} mm, Δθh {a.dh_deg:+.2f}°, Δθv {a.dv_deg:+.2f}°; "
            f"clearance {rec.clearance_mm:.3f} mm.")


class TeleopPanel:
    def __init__(self, server: viser.ViserServer, loop: SessionLoop, guard: Guard) -> None:
        self.loop, self.guard = loop, guard
        # (client, button) → when the press now held began; a button's click event (sent on its
        # release) ends the press, so the next hold event is a new press.
        self._pressed_at: dict[tuple[int | None, str], float] = {}
        # Presses held through a STOP whose refusal was already told: their further repeats are
        # dropped silently (one notification per press, not four a second over the controls).
        self._told_stopped: set[tuple[int | None, str]] = set()
        gui = server.gui
        with gui.add_folder("Needle teleoperation"):
            self.mode = gui.add_dropdown("Mode", MODES, initial_value=loop.shared.mode,
                                         hint="auto: the controller drives; manual: you jog (the controller "
                                              "only suggests); assist: you jog, the controller keeps θh aligned")
            self.step_mm = gui.add_number("Jog Δr step (mm)", initial_value=DEFAULT_STEP_MM, min=0.001,
                                          max=MAX_JOG_R_MM, step=0.001)
            self.step_deg = gui.add_number("Jog angle step (°)", initial_value=DEFAULT_STEP_DEG, min=0.01,
                                           max=MAX_JOG_DEG, step=0.01)
            self.buttons = {}
            for label, key, unit in JOGS:
                b = gui.add_button(label, hint=f"Hold to repeat; key {key}")
                b.on_hold(functools.partial(self._held, unit=unit, label=label), callback_hz=JOG_REPEAT_HZ)
                b.on_click(functools.partial(self._released, label=label))
                self.buttons[label] = b
                cmd = server.gui.add_command(f"Jog needle {label}", hotkey=key)  # type: ignore[arg-type]
                cmd.on_trigger(guard(lambda e, u=unit: self._jog(e, self._sized(u))))
            self.typed = gui.add_vector3("Typed jog (Δr mm, Δθh °, Δθv °)", initial_value=(0.0, 0.0, 0.0),
                                         step=0.001)
            self.send_typed = gui.add_button("Send typed jog")
            self.send_typed.on_click(guard(lambda e: self._jog(e, NeedleCommand(*map(float, self.typed.value)))))
            self.retract = gui.add_button("Retract to safe depth", icon=viser.Icon.ARROW_BACK_UP)
            self.retract.on_click(guard(self._retract))
            self.hand_off = gui.add_button("Hand off to iOCT (by hand)", color="green", icon=viser.Icon.CHECK)
            self.hand_off.on_click(guard(self._hand_off))
            self.abort = gui.add_button("Abort: retract to safe depth", color="orange", icon=viser.Icon.X)
            self.abort.on_click(guard(self._abort))
            self.gizmo_on = gui.add_checkbox("Tip drag gizmo", initial_value=False,
                                             hint="Drag the needle tip in 3D (moves about the trocar, one jog per drag event)")
            # Text that changes size goes last, so that the buttons above never move under a pointer.
            self.suggestion = gui.add_markdown("")
            self.last = gui.add_markdown("")
        self.mode.on_update(guard(self._mode, revert=self._show_mode))
        self.gizmo = server.scene.add_transform_controls(
            "/eye/needle_gizmo", scale=2.0, disable_rotations=True, visible=False,
            position=tuple(loop.session.state.needle_tip_mm))
        self.gizmo.on_update(guard(self._from_gizmo, revert=self.sync))
        self.gizmo_on.on_update(lambda _: setattr(self.gizmo, "visible", bool(self.gizmo_on.value)))

    # -- handlers ----------------------------------------------------------------------------
    def _sized(self, unit: NeedleCommand) -> NeedleCommand:
        return scaled_jog(unit, float(self.step_mm.value), float(self.step_deg.value))

    # Hold and release events are told apart in viser's event loop (async callbacks run there in
    # the order they arrived; its thread pool may reorder); the jog itself then runs in a thread.
    async def _held(self, event, unit: NeedleCommand, label: str) -> None:
        """One hold event: the press itself (a new press), or a repeat while it is held."""
        now = time.monotonic()
        key = (event.client_id, label)
        fresh = key not in self._pressed_at
        if fresh:
            self._pressed_at[key] = now
            self._told_stopped.discard(key)
        elif now - self._pressed_at[key] < REPEAT_DELAY_S:
            return  # the autorepeat delay
        elif self.loop.stopped:
            # A repeat through the STOP is refused once, with a notification. Wait for a release
            # still on its way first: a repeat sent just before the button came up, handled after
            # that release (or after the next press began), moves nothing. A new press whose first
            # hold overtook the last press's release is dropped the same way: after a STOP a lost
            # jog is the safe mistake; the operator presses again.
            press = self._pressed_at[key]
            await asyncio.sleep(RELEASE_REORDER_S)
            if self._pressed_at.get(key) != press or key in self._told_stopped:
                return  # released meanwhile (another press may have begun), or already told
            self._told_stopped.add(key)
        jog = self.guard(lambda e: self._jog(e, self._sized(unit), fresh))
        asyncio.get_running_loop().run_in_executor(None, jog, event)

    async def _released(self, event, label: str) -> None:
        self._pressed_at.pop((event.client_id, label), None)
        self._told_stopped.discard((event.client_id, label))

    def _jog(self, event, cmd: NeedleCommand, fresh: bool = True) -> None:
        rec = self.loop.jog(cmd, fresh)
        self.last.content = record_line(rec)
        if rec.applied.is_zero():
            notify(event.client, "Jog refused", rec.decision.explanation, color="orange")
        elif rec.applied != cmd:
            notify(event.client, "Jog shrunk", rec.decision.explanation, color="yellow")

    def _mode(self, event) -> None:
        self.loop.set_mode(self.mode.value)
        notify(event.client, "Mode", f"Mode {self.mode.value}.", color="green")

    def _retract(self, event) -> None:
        rec = self.loop.retract_to_safe_depth()
        self.last.content = "Already at or above the safe depth." if rec is None else record_line(rec)

    def _abort(self, event) -> None:
        self.loop.abort()
        notify(event.client, "Aborted", "Needle retracted to the safe depth; the episode is over.", color="yellow")

    def _hand_off(self, event) -> None:
        r = self.loop.hand_off()
        notify(event.client, "Handed off", f"Landed by hand: xy error {r['xy_error_mm']:.3f} mm, "
                                           f"depth error {r['depth_error_mm']:+.3f} mm.", color="green")

    def _from_gizmo(self, event) -> None:
        s = self.loop.session
        wanted = pose_for_tip(s.state.scene.needle_rcm_mm, np.asarray(self.gizmo.position))
        self._jog(event, within_one_jog(command_between(s.state.needle, wanted)))

    # -- display -----------------------------------------------------------------------------
    def _show_mode(self) -> None:
        """The mode in use, after a refusal (not on every redraw: that would race a choice being made)."""
        self.mode.value = self.loop.shared.mode

    def sync(self) -> None:
        """Show the controller's suggestion and the hand-off; put the gizmo on the tip."""
        shared = self.loop.shared
        self.gizmo.position = tuple(self.loop.session.state.needle_tip_mm)
        if shared.hand_off_record is not None:
            r = shared.hand_off_record
            self.suggestion.content = (f"**Landed by hand** at step {r['step']}: xy error {r['xy_error_mm']:.3f} mm, "
                                       f"depth error {r['depth_error_mm']:+.3f} mm, clearance "
                                       f"{r['clearance_mm']:.3f} mm.")
        elif shared.mode == AUTO or shared.suggestion is None:
            self.suggestion.content = "The controller drives." if shared.mode == AUTO else ""
        else:
            d = shared.suggestion
            c = d.command
            self.suggestion.content = (f"Controller suggests ({d.phase}): Δr {c.dr_mm:+.3f} mm, Δθh {c.dh_deg:+.2f}°, "
                                       f"Δθv {c.dv_deg:+.2f}° — {d.explanation}")
