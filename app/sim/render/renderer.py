"""The microscope image of a :class:`SimState` and its ground-truth masks.

Per camera and fundus the renderer caches what each pixel sees (``view.py``); per frame it lights
the retina on a coarse grid, darkens it by the true shadows of the needle and a floating target,
and draws the shaded instruments and target in depth order over it.
"""

from __future__ import annotations

from collections import OrderedDict
from dataclasses import dataclass

import cv2
import numpy as np

from app.sim.observe import KeyPoint, keypoints
from app.sim.render import instruments as ins
from app.sim.render.fundus import load_fundus_photo, procedural_fundus
from app.sim.render.light import LightModel
from app.sim.render.occlusion import Layer, bbox_of, far_to_near, shaft_depth
from app.sim.render.randomization import Appearance, Randomization, draw_appearance
from app.sim.render.shapes import (
    retinal_disc,
    shaft_shadow_polygons,
    shaft_silhouette,
    sphere_outline,
    sphere_shadow,
)
from app.sim.render.view import View, build_view, map_texture
from app.sim.state import SimState

MASK_CLASSES = ("needle", "needle_shadow", "light_probe", "target", "target_shadow")
TARGET_RGB = np.array([0.96, 0.90, 0.66])
MARK_RGB = np.array([0.92, 0.95, 0.80])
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
        return _Frame(self, state, app, path).render()


class _Frame:
    """The work of one render call (kept apart so that the steps read top to bottom)."""

    def __init__(self, renderer: Renderer, state: SimState, app: Appearance, fundus_path: str | None):
        self.state, self.app = state, app
        self.sc = sc = state.scene
        self.cam = sc.camera
        self.view = renderer.view(state)
        self.albedo = renderer.albedo(state, fundus_path, app.texture_index)
        self.H, self.W = self.cam.height_px, self.cam.width_px
        self.light = LightModel.of(state.light_tip_mm, state.light.axis(), sc.cone_half_angle_rad, sc.eye_radius_mm,
                                   state.config.light.intensity * app.light_gain, app.hotspot, app.rim_width)

    def _blank(self) -> np.ndarray:
        return np.zeros((self.H, self.W), np.uint8)

    def _lighting(self) -> tuple[np.ndarray, np.ndarray]:
        """Full-resolution irradiance on the retina and the cone margin (≥ 0: lit)."""
        P = self.view.retina_mm
        E, to_light, margin = self.light.irradiance(P)
        incidence = np.clip(-np.sum(P * to_light, axis=-1) / self.sc.eye_radius_mm, 0.0, None)
        E = E * incidence * (1.0 - self.app.vignetting * self.view.vignette_r**2)
        both = cv2.resize(np.dstack([E, margin]).astype(np.float32), (self.W, self.H), interpolation=cv2.INTER_LINEAR)
        return both[..., 0].copy(), both[..., 1].copy()

    def _layers(self) -> list[Layer]:
        st, sc, cam = self.state, self.sc, self.cam
        app = self.app
        layers = []
        needle_mat = ins.Material(ins.STEEL_RGB, app.gloss_exp, app.specular)
        probe_mat = ins.Material(ins.PROBE_RGB, 20.0, 0.3, 0.14)
        for name, base, tip, r, light, mat, bevel in (
            ("needle", sc.needle_rcm_mm, st.needle_tip_mm, sc.needle_radius_mm, self.light, needle_mat, True),
            ("light_probe", sc.light_rcm_mm, st.light_tip_mm, sc.light_radius_mm, None, probe_mat, False),
        ):
            outline, cap = shaft_silhouette(cam, base, tip, r)
            sil = self._blank()
            ins.fill(sil, outline, 1, convex=False)
            ins.fill(sil, cap, 1)
            layers.append(Layer(name, sil, bbox_of([outline, cap], self.W, self.H), shaft_depth(cam, base, tip),
                                lambda img, b=base, t=tip, rr=r, li=light, m=mat, bv=bevel, c=cap:
                                ins.draw_shaft(img, cam, b, t, rr, li, m, bv, c)))
        if st.target_type == "floating":
            outline = sphere_outline(cam, st.target_mm, st.config.target.radius_mm)
            sil = self._blank()
            ins.fill(sil, outline, 1)
            depth = float(cam.project(st.target_mm)[1]) - st.config.target.radius_mm
            layers.append(Layer("target", sil, bbox_of([outline], self.W, self.H), lambda u, v, d=depth: d,
                                lambda img, s=sil: ins.draw_sphere(img, s, cam, st.target_mm,
                                                                   st.config.target.radius_mm, self.light, TARGET_RGB)))
        return layers

    def render(self) -> MicroscopeFrame:
        st, sc, cam, app = self.state, self.sc, self.cam, self.app
        R, limbus_z = sc.eye_radius_mm, sc.limbus_z_mm
        window = self.view.window
        light_full, margin = self._lighting()
        lit = margin >= 0.0

        needle_shadow = self._blank()
        for poly in shaft_shadow_polygons(cam, st.light_tip_mm, sc.needle_rcm_mm, st.needle_tip_mm,
                                          sc.needle_radius_mm, R, limbus_z):
            ins.fill(needle_shadow, poly, 1, convex=False)
        target_shadow = self._blank()
        mark = None
        if st.target_type == "floating":
            poly = sphere_shadow(cam, st.light_tip_mm, st.target_mm, st.config.target.radius_mm, R, limbus_z)
            if poly is not None:
                ins.fill(target_shadow, poly, 1)
        else:
            mark = retinal_disc(cam, st.target_mm, st.config.target.radius_mm, R)
            ins.fill(target_shadow, mark, 1)  # a retinal target is its own shadow

        # True shadows darken the direct light, softly; only light that reaches the retina.
        cast = np.maximum(needle_shadow, target_shadow if mark is None else 0)
        if cast.any():
            soft = cv2.GaussianBlur(cast.astype(np.float32), (0, 0), max(app.shadow_softness_px, 0.3))
            light_full *= 1.0 - app.shadow_depth * soft * lit

        gain = 255.0 * np.asarray(app.colour_gain, np.float32)
        img_f = self.albedo * light_full[..., None]
        if mark is not None:
            self._draw_mark(img_f, mark, light_full)
        neutral = app.colour_gain == (1.0, 1.0, 1.0)
        img = cv2.convertScaleAbs(img_f, alpha=255.0) if neutral else cv2.convertScaleAbs(img_f * gain)

        layers = far_to_near(self._layers())
        tip_px = cam.project(st.light_tip_mm)[0]
        if np.all(np.isfinite(tip_px)) and window[int(np.clip(tip_px[1], 0, self.H - 1)), int(np.clip(tip_px[0], 0, self.W - 1))]:
            ins.draw_glow(img, tip_px, 14.0, 0.55 * app.light_gain)
        for layer in layers:
            layer.draw(img)
        img[~window] = 0

        visible: dict[str, np.ndarray] = {}
        nearer = self._blank()
        for layer in reversed(layers):
            visible[layer.name] = (layer.silhouette > 0) & (nearer == 0) & window
            nearer |= layer.silhouette
        background_ok = window & (nearer == 0)
        masks = {
            "needle": visible["needle"],
            "needle_shadow": (needle_shadow > 0) & lit & background_ok,
            "light_probe": visible["light_probe"],
            "target": visible["target"] if mark is None else (target_shadow > 0) & background_ok,
            "target_shadow": (target_shadow > 0) & lit & background_ok,
        }
        img = self._camera_effects(img)
        return MicroscopeFrame(img, masks, keypoints(st))

    def _draw_mark(self, img_f: np.ndarray, mark_px: np.ndarray, light_full: np.ndarray) -> None:
        """A retinal target: a pale spot with a darker rim, lit like the retina around it."""
        x0, y0, x1, y1 = bbox_of([mark_px], self.W, self.H)
        if x0 >= x1 or y0 >= y1:
            return
        m = np.zeros((y1 - y0, x1 - x0), np.float32)
        ins.fill(m, mark_px - [x0, y0], 1.0)
        inner = cv2.erode(m, np.ones((3, 3), np.uint8), iterations=max(1, (y1 - y0) // 8))
        rim = m - inner
        roi = img_f[y0:y1, x0:x1]
        lum = light_full[y0:y1, x0:x1, None]
        base = roi * (1 - m[..., None]) + (MARK_RGB * lum) * inner[..., None] + 0.4 * roi * rim[..., None]
        img_f[y0:y1, x0:x1] = base

    def _camera_effects(self, img: np.ndarray) -> np.ndarray:
        app = self.app
        if app.blur_sigma_px > 0.05:
            img = cv2.GaussianBlur(img, (0, 0), app.blur_sigma_px)
        if app.noise_sigma > 0.05:
            cv2.setRNGSeed(app.noise_seed)
            noise = np.empty(img.shape, np.int16)
            cv2.randn(noise, 0, app.noise_sigma)
            img = cv2.add(img.astype(np.int16), noise).clip(0, 255).astype(np.uint8)
        return img

