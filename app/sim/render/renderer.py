"""The microscope image of a :class:`SimState` and its ground-truth masks.

Per camera and fundus the renderer caches what each pixel sees (``view.py``); per frame it lights
the retina on a coarse grid, darkens it by the true shadows of the needle and a floating target,
and draws the shaded instruments and target in depth order over it.
"""

from __future__ import annotations

from collections import OrderedDict
from dataclasses import dataclass

import numpy as np

from app.sim.observe import KeyPoint, keypoints
from app.sim.render.compose import MASK_CLASSES, FrameJob
from app.sim.render.fundus import load_fundus_photo, procedural_fundus
from app.sim.render.randomization import Appearance, Randomization, draw_appearance
from app.sim.render.view import View, build_view, map_texture
from app.sim.state import SimState

__all__ = ["MASK_CLASSES", "MicroscopeFrame", "Renderer"]
CACHE_SIZE = 8


@dataclass(frozen=True)
class MicroscopeFrame:
    image: np.ndarray  # (H, W, 3) uint8 RGB
    masks: dict[str, np.ndarray]  # class name -> (H, W) bool, every class of MASK_CLASSES present
    keypoints: dict[str, KeyPoint]  # exactly app.sim.observe.keypoints(state)


class _LRU(OrderedDict):
    def get_or(self, key, make):
        if key in self:
            self.move_to_end(key)
            return self[key]
        value = self[key] = make()
        if len(self) > CACHE_SIZE:
            self.popitem(last=False)
        return value


class Renderer:
    """Renders frames; caches per-camera views, fundus textures and their mapping on the retina."""

    def __init__(self, fundus_path: str | None = None, randomization: Randomization | None = None) -> None:
        self.fundus_path = fundus_path
        self.randomization = randomization
        self._views: _LRU = _LRU()
        self._textures: _LRU = _LRU()
        self._albedo: _LRU = _LRU()
        if fundus_path is not None:
            self._texture(fundus_path, 0)  # a bad path fails here, before any frame

    def _texture(self, path: str | None, index: int) -> np.ndarray:
        if path is not None:
            return self._textures.get_or(("photo", path), lambda: load_fundus_photo(path))
        return self._textures.get_or(("procedural", index), lambda: procedural_fundus(seed=index))

    def view(self, state: SimState) -> View:
        sc, cfg = state.scene, state.config
        return self._views.get_or((cfg.camera, cfg.eye), lambda: build_view(
            sc.camera, sc.eye_radius_mm, sc.limbus_z_mm, sc.limbus_radius_mm))

    def albedo(self, state: SimState, fundus_path: str | None, texture_index: int) -> np.ndarray:
        view = self.view(state)
        key = (state.config.camera, state.config.eye, fundus_path, None if fundus_path else texture_index)
        return self._albedo.get_or(key, lambda: map_texture(view, self._texture(fundus_path, texture_index)))

    def render(self, state: SimState, rng: np.random.Generator | None = None,
               fundus_path: str | None = None) -> MicroscopeFrame:
        """One frame. ``rng`` seeds the randomisation (if enabled); ``fundus_path`` overrides the
        renderer's and the scenario's photograph for this frame."""
        app = Appearance()
        if self.randomization is not None:
            app = draw_appearance(self.randomization, rng if rng is not None else np.random.default_rng(0))
        path = fundus_path or self.fundus_path or state.config.fundus_path
        job = FrameJob(state, self.view(state), self.albedo(state, path, app.texture_index), app)
        image, masks = job.run()
        return MicroscopeFrame(job.camera_effects(image), masks, keypoints(state))
