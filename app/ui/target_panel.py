"""Placing the target: click the retina in 3D, lift it with a height slider, or type coordinates.

A placement the anatomy or the method forbids is refused by the session with a one-line reason,
shown as a notification; nothing changes then.
"""

from __future__ import annotations

import viser

from app.errors import UserError
from app.ui.control_lock import Guard, notify
from app.ui.loop import SessionLoop
from app.ui.targets import lifted_target, retina_hit_mm, retina_point_of, typed_target

MAX_HEIGHT_MM = 6.0


class TargetPanel:
    def __init__(self, server: viser.ViserServer, loop: SessionLoop, guard: Guard) -> None:
        self.loop = loop
        gui = server.gui
        st = loop.session.state
        with gui.add_folder("Target"):
            self.click_places = gui.add_checkbox("Click on retina places target", initial_value=True)
            self.height = gui.add_slider("Height above retina (mm)", min=0.0, max=MAX_HEIGHT_MM, step=0.05,
                                         initial_value=self._height_of())
            self.kind = gui.add_dropdown("Type", ("retinal", "floating"), initial_value=st.target_type)
            self.xyz = gui.add_vector3("Position (mm)", initial_value=tuple(round(float(v), 3) for v in st.target_mm),
                                       step=0.01)
            self.set_button = gui.add_button("Set target")
        self.height.on_update(guard(self._from_height, revert=self.sync))
        self.set_button.on_click(guard(self._from_typed, revert=self.sync))
        server.scene.on_click()(guard(self._from_click))

    def _radius_mm(self) -> float:
        return self.loop.session.scenario.target.radius_mm

    def _height_of(self) -> float:
        st = self.loop.session.state
        return float(st.target_mm[2] - retina_point_of(st)[2])

    def _place(self, event, target) -> None:
        self.loop.set_target(target)
        p = target.position_mm
        notify(event.client, "Target", f"{target.type} target at ({p[0]:.2f}, {p[1]:.2f}, {p[2]:.2f}) mm",
               color="green")
        self.sync()

    def _from_click(self, event) -> None:
        if not self.click_places.value:
            return
        R = self.loop.session.state.scene.eye_radius_mm
        hit = retina_hit_mm(event.ray_origin, event.ray_direction, R)
        if hit is None:
            raise UserError("target: the click missed the eye; click on the retina")
        self._place(event, lifted_target(hit, float(self.height.value), R, self._radius_mm()))

    def _from_height(self, event) -> None:
        st = self.loop.session.state
        self._place(event, lifted_target(retina_point_of(st), float(self.height.value),
                                         st.scene.eye_radius_mm, self._radius_mm()))

    def _from_typed(self, event) -> None:
        st = self.loop.session.state
        self._place(event, typed_target(self.kind.value, tuple(self.xyz.value), self._radius_mm(),
                                        st.scene.eye_radius_mm))

    def sync(self) -> None:
        st = self.loop.session.state
        self.height.value = round(self._height_of(), 3)
        self.kind.value = st.target_type
        self.xyz.value = tuple(round(float(v), 3) for v in st.target_mm)
