"""The dashboard: one viser server showing one session to every browser, steered by one of them.

Stepping and drawing are decoupled: the session loop steps at its own speed and marks the view
dirty; a refresh thread redraws the latest state at most ``ui_fps`` times a second, so a slow
renderer or browser never slows the robot down (or holds up STOP).
"""

from __future__ import annotations

import threading
import time

import viser

from app.eval.session import StepRecord
from app.ui.control_lock import ControlLock, Guard, notify
from app.ui.controls import SessionControls
from app.ui.episode_panel import EpisodePanel
from app.ui.light_panel import LightPanel
from app.ui.loop import SessionLoop
from app.ui.microscope import MANUAL_PHASES, MicroscopePanel, compose, fit_aspect, hud_lines
from app.ui.overlays import draw_hud
from app.ui.scene3d import Scene3D
from app.ui.status import PlotsPanel, StatusPanel
from app.ui.target_panel import TargetPanel
from app.ui.teleop_panel import TeleopPanel

# Viewer camera poses in mm: an oblique overview, and (almost) straight down like the microscope.
OVERVIEW_CAMERA = ((0.0, -27.0, 19.0), (0.0, 0.0, -4.0))
MICROSCOPE_CAMERA = ((0.0, -0.01, 48.0), (0.0, 0.0, -12.0))
# The main view: the 3D scene, or the surgeon's view (the microscope image filling the viewport,
# as its background, with the 3D scene hidden).
SCENE_VIEW, MICROSCOPE_VIEW = "3D scene", "Microscope image"
BACKGROUND_JPEG_QUALITY = 80


class Dashboard:
    def __init__(self, server: viser.ViserServer, loop: SessionLoop, ui_fps: float = 12.0) -> None:
        self.server, self.loop, self.ui_fps = server, loop, ui_fps
        self.lock = ControlLock()
        guard = Guard(self.lock)
        gui = server.gui
        gui.configure_theme(control_width="large", show_share_button=False, show_logo=False)
        server.scene.set_up_direction("+z")
        # No HDRI and no shadow maps: both cost a software-rendered (GPU-less) browser seconds.
        server.scene.configure_environment_map(hdri=None)
        server.scene.configure_default_lights(cast_shadow=False)
        self.eye_root = server.scene.add_frame("/eye", show_axes=False)  # hides the whole scene at once
        self.scene3d = Scene3D(server.scene)
        # Both panels docked, so nothing covers the 3D view in the middle and notifications open
        # beside the left panel, never over STOP.
        gui.main_panel.dock_right()
        self.side = gui.add_panel()
        self.side.dock_left()
        # Left: STOP, the microscope and the status, always in view together.
        with self.side.add_tab("Microscope", icon=viser.Icon.EYE):
            self.controls = SessionControls(server, loop, guard)
            self.main_view = gui.add_dropdown("Main view", (SCENE_VIEW, MICROSCOPE_VIEW), initial_value=SCENE_VIEW,
                                              hint="The 3D scene, or the microscope image at full size")
            self.main_view.on_update(lambda _e: self._show_main_view())
            self.microscope = MicroscopePanel(gui, on_toggle=self.mark_dirty)
            self.status = StatusPanel(gui)
        # Right, the main panel: everything the operator changes, and the plots.
        self.controls.add_approach_folder(gui)
        self.teleop = TeleopPanel(server, loop, guard)
        self.plots = PlotsPanel(gui)
        self.light = LightPanel(server, loop, guard)
        self.target = TargetPanel(server, loop, guard)
        self.controls.add_lock_folder(gui)
        self.episode = EpisodePanel(server, loop, guard, self._show_replay, self._frame_of)
        with gui.add_folder("View", expand_by_default=False):
            gui.add_button("Microscope view (top)").on_click(lambda e: self._camera(e.client, MICROSCOPE_CAMERA))
            gui.add_button("Overview").on_click(lambda e: self._camera(e.client, OVERVIEW_CAMERA))
        self._replay_index: int | None = None
        self._last_reset = 0
        self._dirty = threading.Event()
        self._closed = threading.Event()
        self.published = 0  # how many times the view was redrawn (tests wait on it)
        loop.subscribe(self._on_loop)
        server.on_client_connect(self._connect)
        server.on_client_disconnect(self._disconnect)
        self.publish(new_episode=True)
        self._thread = threading.Thread(target=self._refresh, name="eyels-ui", daemon=True)
        self._thread.start()

    # -- browsers ----------------------------------------------------------------------------
    @staticmethod
    def _camera(client, pose) -> None:
        if client is not None:
            client.camera.position, client.camera.look_at = pose

    def _connect(self, client: viser.ClientHandle) -> None:
        self._camera(client, OVERVIEW_CAMERA)
        client.gui.add_markdown(f"You are client {client.client_id}.", order=-100)
        if self.lock.holder is None:  # a lone surgeon should not have to ask for control
            self.lock.take(client.client_id)
            self.controls.show_holder()
            notify(client, "Control", "You hold control.", color="green")

    def _disconnect(self, client: viser.ClientHandle) -> None:
        if self.lock.release(client.client_id):
            self.controls.show_holder()

    # -- drawing -----------------------------------------------------------------------------
    def _on_loop(self, what: str) -> None:
        if what == "reset":
            self._last_reset += 1
        elif what == "stop":  # STOP halts a replay too
            self.episode.player.stop()
        self._dirty.set()

    def mark_dirty(self) -> None:
        self._dirty.set()

    def _show_replay(self, record: StepRecord | None) -> None:
        rec = self.episode.recorder.last
        self._replay_index = None if record is None or rec is None else rec.records.index(record)
        if self._replay_index in (None, 0):  # a replay starts or ends: restart the tip's trail
            self._last_reset += 1
        self._dirty.set()

    def _frame_of(self, record: StepRecord):
        """One frame of the exported video, with who drove and the gap and clearance on it."""
        frame = compose(record.state, record.features, self.microscope.toggles, self.loop.session.controller_config)
        return draw_hud(frame, hud_lines(record.decision.phase, record.features, record.clearance_mm))

    @staticmethod
    def _mode_line(mode: str, replayed: StepRecord | None) -> str:
        """The mode now, or in a replay the mode the shown step came from (a jog's phase names it)."""
        if replayed is None:
            return f"Mode: {mode}"
        phase = replayed.decision.phase
        shown = "manual (abort)" if phase == "abort" else phase if phase in MANUAL_PHASES else "auto"
        return f"Mode: {shown} (recorded)"

    def _show_main_view(self) -> None:
        surgeon = self.main_view.value == MICROSCOPE_VIEW
        self.eye_root.visible = not surgeon
        if not surgeon:
            self.server.scene.set_background_image(None)
        self._dirty.set()

    def _show_background(self) -> None:
        """The microscope frame as the viewport's background, padded to the viewport's shape."""
        clients = list(self.server.get_clients().values())
        aspect = clients[0].camera.aspect if clients else 1.0
        self.server.scene.set_background_image(fit_aspect(self.microscope.last_full, aspect), format="jpeg",
                                               jpeg_quality=BACKGROUND_JPEG_QUALITY)

    def _refresh(self) -> None:
        shown_reset = self._last_reset
        while not self._closed.is_set():
            if not self._dirty.wait(0.5):
                continue
            self._dirty.clear()
            t0 = time.perf_counter()
            fresh = self._last_reset != shown_reset
            shown_reset = self._last_reset
            try:
                self.publish(new_episode=fresh)
            except Exception as e:  # keep the view alive; say what went wrong
                print(f"eyels dashboard: redraw failed: {type(e).__name__}: {e}")
            time.sleep(max(0.0, 1.0 / self.ui_fps - (time.perf_counter() - t0)))

    def _seen_by_perception(self):
        """(image, masks) an image-based perception last segmented, if any (call under the lock)."""
        image_perception = getattr(self.loop.session.perceiver, "image", None)
        image = getattr(image_perception, "last_image", None)
        masks = getattr(image_perception, "last_masks", None)
        if image is None or masks is None or not self.loop.session.history:
            return None
        return image, masks

    def publish(self, new_episode: bool = False) -> None:
        """Draw the latest state (or the replayed step) everywhere."""
        s = self.loop.session
        with self.loop.lock:
            history = list(s.history)
            state, features = s.state, s.features
            running, stopped = self.loop.running, self.loop.stopped
            seen = self._seen_by_perception()
            mode = self.loop.shared.mode
        rec = history[-1] if history else None
        records, replaying = history, False
        recording = self.episode.recorder.last
        if self._replay_index is not None and recording is not None:
            replaying = True
            records = recording.records[: self._replay_index + 1]
            rec = records[-1]
            state, features, seen = rec.state, rec.features, None
        t0 = time.perf_counter()
        clear = rec.clearance_mm if rec is not None else s.min_clearance_mm
        self.microscope.show(state, features, s.controller_config, seen,
                             hud=hud_lines(rec.decision.phase if rec else None, features, clear))
        self.loop.times.add("render", 1e3 * (time.perf_counter() - t0))
        if self.main_view.value == MICROSCOPE_VIEW:
            self._show_background()
        self.server.flush()  # the image on its own, ahead of the scene's updates (a browser shows it sooner)
        with self.server.atomic():
            self.scene3d.show(state, new_episode=new_episode)
            self.status.show(s, rec, len(records), running, stopped, replaying,
                             extra=[self._mode_line(mode, rec if replaying else None), self.loop.times.summary()])
        self.plots.show(s, records)  # outside atomic(): a uPlot scale change inside it froze the chart
        if not replaying:
            self.light.sync()
            self.teleop.sync()
        self.server.flush()  # send now, not at the next 60 Hz window: a jog's frame is due at once
        self.published += 1

    def close(self) -> None:
        self._closed.set()
        self.episode.player.stop()
        self.loop.stop()
        self._thread.join(2.0)
