"""The live microscope image with toggleable overlays of what perception and the controller see."""

from __future__ import annotations

import cv2
import numpy as np
import viser

from app.control.config import ControllerConfig
from app.perception.features import Features
from app.sim.render import render
from app.sim.state import SimState
from app.ui.overlays import OverlayToggles, draw_hud, draw_overlays, gap_px

Seen = tuple[np.ndarray, dict[str, np.ndarray]]
DISPLAY_PX = 640  # sent to browsers as JPEG; full resolution stays for the video export
MANUAL_PHASES = ("manual", "assist", "abort")  # the phases of the operator's motions
OVERLAY_LABELS = {
    "masks": "Segmentation masks",
    "lines": "Needle / shadow lines",
    "tips": "Tips and target marks",
    "trocar": "Trocar estimate",
    "light_target": "Light → target line",
    "p_esp": "p_esp (expected shadow point)",
    "sigma": "σ_app / σ_close circles",
}


def compose(state: SimState, features: Features | None, toggles: OverlayToggles,
            controller: ControllerConfig, seen: Seen | None = None) -> np.ndarray:
    """The microscope frame (H, W, 3) uint8 RGB with the chosen overlays.

    ``seen`` is (image, masks) of the frame an image-based perception segmented: then the overlay
    shows its own masks on the very image it looked at. Otherwise ``state`` is rendered and the
    masks are the renderer's ground truth (which is what the oracle reads).
    """
    if seen is None:
        frame = render(state, state.config.fundus_path)
        seen = (frame.image, frame.masks)
    image, masks = seen
    return draw_overlays(image, features, toggles, masks, controller.sigma_app_px, controller.sigma_close_px)


def hud_lines(phase: str | None, features: Features | None, clearance_mm: float) -> list[str]:
    """What the surgeon reads on the image: who drives (the step's phase), the tip-shadow gap and
    the clearance. Plain ASCII: cv2's font has no Greek or arrows."""
    gap = gap_px(features)
    driver = "MANUAL" if phase in MANUAL_PHASES else "AUTO"
    return [f"{driver}  {phase or 'ready'}",
            f"tip-shadow gap {'-' if gap is None else f'{gap:.0f} px'}   clearance {clearance_mm:.3f} mm"]


def fit_aspect(image: np.ndarray, aspect: float) -> np.ndarray:
    """``image`` padded with black to width / height = ``aspect`` (a viewport's), centred."""
    h, w = image.shape[:2]
    if not np.isfinite(aspect) or aspect <= 0:
        return image
    if w / h < aspect:
        pad = round(h * aspect) - w
        return cv2.copyMakeBorder(image, 0, 0, pad // 2, pad - pad // 2, cv2.BORDER_CONSTANT)
    pad = round(w / aspect) - h
    return cv2.copyMakeBorder(image, pad // 2, pad - pad // 2, 0, 0, cv2.BORDER_CONSTANT)


class MicroscopePanel:
    def __init__(self, gui: viser.GuiApi, on_toggle) -> None:
        self.toggles = OverlayToggles()
        with gui.add_folder("Microscope"):
            blank = np.zeros((DISPLAY_PX, DISPLAY_PX, 3), np.uint8)
            self.image = gui.add_image(blank, label="Microscope", format="jpeg", jpeg_quality=85)
            with gui.add_folder("Overlays", expand_by_default=False):
                self.boxes = {}
                for name in OverlayToggles.names():
                    box = gui.add_checkbox(OVERLAY_LABELS[name], initial_value=getattr(self.toggles, name))
                    box.on_update(lambda _e, n=name: self._toggle(n, on_toggle))
                    self.boxes[name] = box
        self.last_full: np.ndarray | None = None

    def _toggle(self, name: str, on_toggle) -> None:
        setattr(self.toggles, name, bool(self.boxes[name].value))
        on_toggle()

    def show(self, state: SimState, features: Features | None, controller: ControllerConfig,
             seen: Seen | None = None, hud: list[str] | None = None) -> None:
        full = compose(state, features, self.toggles, controller, seen)
        if hud:
            full = draw_hud(full, hud)
        self.last_full = full
        h, w = full.shape[:2]
        size = (DISPLAY_PX, max(1, round(DISPLAY_PX * h / w)))
        self.image.image = cv2.resize(full, size, interpolation=cv2.INTER_LINEAR)  # INTER_AREA: 10 ms more
