"""Moving the light probe about its trocar: three sliders and a drag gizmo at its tip.

Both end in :meth:`SessionLoop.move_light`, which refuses a tip at or below the target's depth and
stops short of the retina; the widgets then snap back to where the light really is.
"""

from __future__ import annotations

import math

import numpy as np
import viser

from app.geometry.kinematics import pose_from_tip
from app.sim.state import LightCommand, Pose
from app.ui.control_lock import Guard, notify
from app.ui.loop import SessionLoop


def command_between(current: Pose, wanted: Pose) -> LightCommand:
    """The light command that takes ``current`` to ``wanted`` (θh the short way round)."""
    dh = (wanted.theta_h_deg - current.theta_h_deg + 180.0) % 360.0 - 180.0
    return LightCommand(wanted.r_mm - current.r_mm, dh, wanted.theta_v_deg - current.theta_v_deg)


def pose_for_tip(rcm_mm: np.ndarray, tip_mm: np.ndarray) -> Pose:
    r, th, tv = pose_from_tip(rcm_mm, np.asarray(tip_mm, dtype=float))
    return Pose(float(r), math.degrees(float(th)), math.degrees(float(tv)))


def wrap_deg(angle_deg: float) -> float:
    return (angle_deg + 180.0) % 360.0 - 180.0


class LightPanel:
    def __init__(self, server: viser.ViserServer, loop: SessionLoop, guard: Guard) -> None:
        self.loop, self.guard = loop, guard
        gui, lim = server.gui, loop.session.scenario.light.limits
        pose = loop.session.state.light
        with gui.add_folder("Light probe"):
            self.r = gui.add_slider("Light r (mm)", min=lim.r_min_mm, max=lim.r_max_mm, step=0.05,
                                    initial_value=pose.r_mm)
            self.h = gui.add_slider("Light θh (°)", min=-180.0, max=180.0, step=0.5,
                                    initial_value=wrap_deg(pose.theta_h_deg))
            self.v = gui.add_slider("Light θv (°)", min=lim.theta_v_min_deg, max=lim.theta_v_max_deg,
                                    step=0.5, initial_value=pose.theta_v_deg)
            self.gizmo_on = gui.add_checkbox("Drag gizmo", initial_value=False,
                                             hint="Drag the light tip in 3D")
            self.auto = gui.add_checkbox("Automatic correction", initial_value=loop.session.light_corrector is not None,
                                         hint="When the needle hides its shadow, rotate the light about its "
                                              "trocar (depth kept) until they separate")
        self.auto.on_update(guard(self._auto, revert=self.sync))
        for slider in (self.r, self.h, self.v):
            slider.on_update(guard(self._from_sliders, revert=self.sync))
        self.gizmo = server.scene.add_transform_controls(
            "/eye/light_gizmo", scale=3.0, disable_rotations=True, visible=False,
            position=tuple(loop.session.state.light_tip_mm))
        self.gizmo.on_update(guard(self._from_gizmo, revert=self.sync))
        self.gizmo_on.on_update(lambda _: setattr(self.gizmo, "visible", bool(self.gizmo_on.value)))

    def _apply(self, event, wanted: Pose) -> None:
        current = self.loop.session.state.light
        result = self.loop.move_light(command_between(current, wanted))
        if result.clipped:
            notify(event.client, "Light probe", f"Refused or clipped: {result.clipped}.")
        self.sync()

    def _auto(self, event) -> None:
        with self.loop.lock:
            self.loop.session.set_auto_light(bool(self.auto.value))

    def _from_sliders(self, event) -> None:
        self._apply(event, Pose(float(self.r.value), float(self.h.value), float(self.v.value)))

    def _from_gizmo(self, event) -> None:
        sc = self.loop.session.state.scene
        self._apply(event, pose_for_tip(sc.light_rcm_mm, np.asarray(self.gizmo.position)))

    def sync(self) -> None:
        """Put the widgets where the light is (callbacks ignore server-set values)."""
        state = self.loop.session.state
        pose = state.light
        self.r.value = round(pose.r_mm, 3)
        self.h.value = round(wrap_deg(pose.theta_h_deg), 3)
        self.v.value = round(pose.theta_v_deg, 3)
        self.gizmo.position = tuple(state.light_tip_mm)
        self.auto.value = self.loop.session.light_corrector is not None
