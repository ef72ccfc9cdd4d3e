"""The operator's session controls: control lock, STOP, Step, Run/Pause, speed, Reset, kinds."""

from __future__ import annotations

import viser

from app.control.base import CONTROLLERS
from app.eval.perceive import PERCEPTIONS
from app.ui.control_lock import Guard, notify
from app.ui.loop import MAX_SPEED_STEPS_PER_S, SessionLoop


class SessionControls:
    """GUI for the approach itself; every handler goes through the :class:`Guard`."""

    def __init__(self, server: viser.ViserServer, loop: SessionLoop, guard: Guard) -> None:
        self.server, self.loop, self.guard = server, loop, guard
        gui = server.gui
        # STOP first and for everyone: a watcher must be able to halt the robot.
        self.stop = gui.add_button("STOP", color="red", icon=viser.Icon.HAND_STOP,
                                   hint="Halt all motion now (anyone may press it)")
        self.stop.on_click(guard(lambda e: self._stop(e), anyone=True))
        self.holder = gui.add_markdown("Control: nobody")

    def add_approach_folder(self, gui: viser.GuiApi) -> None:
        """Step, Run/Pause, Reset, speed and the perception / controller switches."""
        loop, guard, s = self.loop, self.guard, self.loop.session
        with gui.add_folder("Approach"):
            self.step = gui.add_button("Step", icon=viser.Icon.PLAYER_TRACK_NEXT)
            self.step.on_click(guard(lambda e: loop.step_once()))
            self.run = gui.add_button("Run", icon=viser.Icon.PLAYER_PLAY)
            self.run.on_click(guard(self._run))
            self.pause = gui.add_button("Pause", icon=viser.Icon.PLAYER_PAUSE)
            self.pause.on_click(guard(lambda e: loop.pause()))
            self.reset = gui.add_button("Reset", icon=viser.Icon.REFRESH)
            self.reset.on_click(guard(lambda e: loop.reset()))
            self.speed = gui.add_slider("Speed (steps per s)", min=1, max=MAX_SPEED_STEPS_PER_S / 2, step=1,
                                        initial_value=loop.steps_per_s)
            self.speed.on_update(guard(self._speed, revert=self._show_speed))
            self.perception = gui.add_dropdown("Perception", PERCEPTIONS, initial_value=s.perceiver.kind)
            self.perception.on_update(guard(self._perception, revert=self.show_kinds))
            self.controller = gui.add_dropdown("Controller", CONTROLLERS, initial_value=s.controller.name)
            self.controller.on_update(guard(self._controller, revert=self.show_kinds))

    def add_lock_folder(self, gui: viser.GuiApi) -> None:
        """Take / release control (a separate folder, lower down the panel)."""
        with gui.add_folder("Control"):
            self.take = gui.add_button("Take control", icon=viser.Icon.STEERING_WHEEL)
            self.take.on_click(self.guard(self._take, anyone=True))
            self.release = gui.add_button("Release control")
            self.release.on_click(self.guard(self._release, anyone=True))

    # -- handlers ----------------------------------------------------------------------------
    def _stop(self, event) -> None:
        self.loop.stop()
        notify(event.client, "STOP", "All motion halted.", color="yellow")

    def _take(self, event) -> None:
        previous = self.guard.lock.take(event.client_id)
        self.show_holder()
        if previous is not None:
            clients = self.server.get_clients()
            if previous in clients:
                notify(clients[previous], "Control taken", f"Client {event.client_id} took control.")
        notify(event.client, "Control", "You hold control.", color="green")

    def _release(self, event) -> None:
        if self.guard.lock.release(event.client_id):
            self.show_holder()

    def _run(self, event) -> None:
        if not self.loop.run():
            notify(event.client, "Run", f"The episode is over ({self.loop.session.outcome}); press Reset.",
                   color="yellow")

    def _speed(self, event) -> None:
        self.loop.steps_per_s = float(self.speed.value)

    def _show_speed(self) -> None:
        self.speed.value = self.loop.steps_per_s

    def _perception(self, event) -> None:
        self.loop.set_perception(self.perception.value)

    def _controller(self, event) -> None:
        self.loop.set_controller(self.controller.value)

    def show_kinds(self) -> None:
        """Show the kinds actually in use (also after a refusal)."""
        self.perception.value = self.loop.session.perceiver.kind
        self.controller.value = self.loop.session.controller.name

    def show_holder(self) -> None:
        h = self.guard.lock.holder
        self.holder.content = "Control: nobody" if h is None else f"Control: client {h}"
