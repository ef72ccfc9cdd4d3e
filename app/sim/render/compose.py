"""The work of one render call: light the retina, cast the true shadows, draw the foreground.

Full-resolution work is limited to two passes (upsampling the coarse lighting, multiplying it by
the albedo); shadows, masks and instruments are handled inside their bounding boxes.
Light is 8-bit fixed point: 128 = an irradiance of 1.
"""

from __future__ import annotations

from functools import lru_cache

import cv2
import numpy as np

from app.geometry.shadow import cast_shadow
from app.sim.render import instruments as ins
from app.sim.render.light import LightModel
from app.sim.render.occlusion import Box, Layer, bbox_of, far_to_near, shaft_depth
from app.sim.render.randomization import Appearance
from app.sim.render.shapes import (
    retinal_disc,
    shaft_shadow_polygons,
    shaft_silhouette,
    sphere_outline,
    sphere_shadow,
)
from app.sim.render.view import View
from app.sim.state import SimState

MASK_CLASSES = ("needle", "needle_shadow", "light_probe", "target", "target_shadow")
TARGET_RGB = np.array([0.96, 0.90, 0.66])
MARK_RGB = np.array([0.92, 0.95, 0.80])
LIGHT_ONE = 128.0
FIBRE_RGB = (255.0, 250.0, 232.0)  # the glowing end of the light fibre
GLARE_RADIUS_PX = 18.0  # at 1024 px width
SMOOTH_KERNEL = np.ones((3, 3), np.uint8)
FIBRE_DIAMETER_MM = 0.3  # light-emitting core of the endoilluminator: sets the penumbra
MAX_SOFTNESS_PX = 30.0


def raster(polys: list[np.ndarray], box: Box, convex: bool = False, dtype=np.uint8) -> np.ndarray:
    """Polygons (px) filled with 1 into a buffer covering ``box``."""
    buf = np.zeros((box.height, box.width), dtype)
    for p in polys:  # ins.fill leaves an empty box's buffer alone
        ins.fill(buf, p - [box.x0, box.y0], 1, convex=convex)
    return buf


class FrameJob:
    def __init__(self, state: SimState, view: View, albedo: np.ndarray, app: Appearance):
        self.state, self.view, self.albedo, self.app = state, view, albedo, app
        self.sc = sc = state.scene
        self.cam = sc.camera
        self.H, self.W = self.cam.height_px, self.cam.width_px
        self.light = LightModel.of(state.light_tip_mm, state.light.axis(), sc.cone_half_angle_rad, sc.eye_radius_mm,
                                   state.config.light.intensity * app.light_gain, app.hotspot, app.rim_width)

    def box(self, polys: list[np.ndarray], grow_px: int = 0) -> Box:
        return bbox_of(polys, self.W, self.H).grown(grow_px, self.W, self.H)

    def lighting(self) -> tuple[np.ndarray, np.ndarray]:
        """Full-resolution light ``(H, W, 3)`` uint8 (colour gain included) and cone margin ``(H, W)``."""
        P = self.view.retina_mm
        E, to_light, margin = self.light.irradiance(P)
        incidence = np.clip(((P * to_light) @ np.ones(3, np.float32)) * (-1.0 / self.sc.eye_radius_mm), 0.0, None)
        E *= incidence * (1.0 - self.app.vignetting * self.view.vignette_r2)
        gain = (LIGHT_ONE * np.asarray(self.app.colour_gain, np.float32))
        coarse = np.clip(E[..., None] * gain, 0, 255).astype(np.uint8)
        size = (self.W, self.H)
        return (cv2.resize(coarse, size, interpolation=cv2.INTER_LINEAR),
                cv2.resize(margin.astype(np.float32), size, interpolation=cv2.INTER_LINEAR))

    def layers(self) -> list[Layer]:
        """The foreground objects: needle, light probe and a floating target."""
        st, sc, cam, app = self.state, self.sc, self.cam, self.app
        needle_mat = ins.Material(ins.STEEL_RGB, app.gloss_exp, app.specular)
        probe_mat = ins.Material(ins.PROBE_RGB, 20.0, 0.3, 0.14)
        layers = []
        for name, base, tip, r, light, mat, bevel in (
            ("needle", sc.needle_rcm_mm, st.needle_tip_mm, sc.needle_radius_mm, self.light, needle_mat, True),
            ("light_probe", sc.light_rcm_mm, st.light_tip_mm, sc.light_radius_mm, None, probe_mat, False),  # unlit
        ):
            outline, cap = shaft_silhouette(cam, base, tip, r)
            box = self.box([outline, cap])
            sil = raster([outline], box)
            ins.fill(sil, cap - [box.x0, box.y0], 1)
            layers.append(Layer(name, sil, box, shaft_depth(cam, base, tip),
                                lambda img, b=base, t=tip, rr=r, li=light, m=mat, bv=bevel, c=cap:
                                ins.draw_shaft(img, cam, b, t, rr, li, m, bv, c,
                                               None if li is not None else FIBRE_RGB)))
        if st.target_type == "floating":
            radius = st.config.target.radius_mm
            outline = sphere_outline(cam, st.target_mm, radius)
            box = self.box([outline])
            sil = raster([outline], box, convex=True)
            depth = float(cam.project(st.target_mm)[1]) - radius
            layers.append(Layer("target", sil, box, lambda u, v, d=depth: d,
                                lambda img, s=sil, b=box: ins.draw_sphere(img, s, b.x0, b.y0, cam, st.target_mm,
                                                                          radius, self.light, TARGET_RGB)))
        return layers

    def run(self) -> tuple[np.ndarray, dict[str, np.ndarray]]:
        st, sc, cam, app = self.state, self.sc, self.cam, self.app
        R, limbus_z, window = sc.eye_radius_mm, sc.limbus_z_mm, self.view.window
        light, margin = self.lighting()

        ns_polys = shaft_shadow_polygons(cam, st.light_tip_mm, sc.needle_rcm_mm, st.needle_tip_mm,
                                         sc.needle_radius_mm, R, limbus_z)
        ts_polys: list[np.ndarray] = []
        mark = None
        if st.target_type == "floating":
            poly = sphere_shadow(cam, st.light_tip_mm, st.target_mm, st.config.target.radius_mm, R, limbus_z)
            ts_polys = [] if poly is None else [poly]
        else:
            mark = retinal_disc(cam, st.target_mm, st.config.target.radius_mm, R)
        self._cast_shadows(light, margin, ns_polys, self._penumbra_px(st.needle_tip_mm))
        if ts_polys:
            self._cast_shadows(light, margin, ts_polys, self._penumbra_px(st.target_mm))

        img = cv2.multiply(self.albedo, light, scale=1.0 / LIGHT_ONE)
        if mark is not None:
            self._draw_mark(img, light, mark)
        layers = far_to_near([la for la in self.layers() if not la.bbox.empty])  # out of the image: skip
        for layer in layers:
            layer.draw(img)
            b = layer.bbox
            roi = img[b.slices]
            # Soften the strips' seams and the silhouette's staircase edge (optics are not that sharp).
            cv2.copyTo(cv2.blur(roi, (3, 3)), cv2.dilate(layer.silhouette, SMOOTH_KERNEL), roi)
            cv2.multiply(roi, self.view.window_rgb[b.slices], dst=roi, scale=1.0 / 255)  # black beyond the limbus
        tip_px = cam.project(st.light_tip_mm)[0]
        if np.all(np.isfinite(tip_px)):
            u, v = int(np.clip(tip_px[0], 0, self.W - 1)), int(np.clip(tip_px[1], 0, self.H - 1))
            if window[v, u]:  # glare of the fibre tip, over whatever lies around it
                ins.draw_glow(img, tip_px, GLARE_RADIUS_PX * self.W / 1024, 0.45 * app.light_gain,
                              self.view.window_rgb)

        masks = {name: np.zeros((self.H, self.W), bool) for name in MASK_CLASSES}
        nearer = np.zeros((self.H, self.W), np.uint8)
        for layer in reversed(layers):  # near to far: what is in front hides the rest
            b = layer.bbox
            masks[layer.name][b.slices] = (layer.silhouette > 0) & (nearer[b.slices] == 0) & window[b.slices]
            nearer[b.slices] |= layer.silhouette

        def background(polys: list[np.ndarray], convex: bool, need_light: bool) -> tuple[Box, np.ndarray]:
            b = self.box(polys)
            m = (raster(polys, b, convex) > 0) & window[b.slices] & (nearer[b.slices] == 0)
            return b, (m & (margin[b.slices] >= 0.0)) if need_light else m

        b, m = background(ns_polys, False, True)
        masks["needle_shadow"][b.slices] = m
        if mark is None:
            b, m = background(ts_polys, True, True)
            masks["target_shadow"][b.slices] = m
        else:  # a retinal target is its own shadow, seen where it is lit
            b, m = background([mark], True, False)
            masks["target"][b.slices] = m
            masks["target_shadow"][b.slices] = m & (margin[b.slices] >= 0.0)
        return img, masks

    def _penumbra_px(self, occluder_mm: np.ndarray) -> float:
        """Width in px of the penumbra behind a point: the fibre is not a point, so a shadow is
        sharp where the occluder nearly touches the retina and blurs as it rises toward the light."""
        light_mm = self.state.light_tip_mm
        shadow_mm = cast_shadow(light_mm, occluder_mm, self.sc.eye_radius_mm)
        ratio = float(np.linalg.norm(shadow_mm - occluder_mm) / max(np.linalg.norm(occluder_mm - light_mm), 1e-6))
        cam = self.cam
        px_per_mm = cam.ortho_px_per_mm if cam.orthographic else cam.K[0, 0] / max(float(cam.project(shadow_mm)[1]), 1e-6)
        return FIBRE_DIAMETER_MM * ratio * px_per_mm if np.isfinite(ratio) else 0.0

    def _cast_shadows(self, light: np.ndarray, margin: np.ndarray, polys: list[np.ndarray],
                      penumbra_px: float) -> None:
        """Darken the direct light where the shadow polygons lie, with a soft (blurred) edge."""
        if not polys:
            return
        sigma = float(np.clip(self.app.shadow_softness_px * self.W / 1024 + 0.5 * penumbra_px, 0.3, MAX_SOFTNESS_PX))
        b = self.box(polys, int(np.ceil(3 * sigma)) + 1)
        if b.empty:
            return
        cast = raster(polys, b) * np.uint8(round(255 * self.app.shadow_depth))
        cast[margin[b.slices] < 0.0] = 0  # no direct light there, nothing to block
        # Two box blurs ≈ a Gaussian of σ (w = √(6σ² + 1)), at a cost independent of σ.
        w = 2 * int(round(np.sqrt(6 * sigma**2 + 1) / 2)) + 1
        soft = cv2.blur(cv2.blur(cast, (w, w)), (w, w))
        keep = cv2.cvtColor(255 - soft, cv2.COLOR_GRAY2RGB)
        roi = light[b.slices]
        roi[:] = cv2.multiply(roi, keep, scale=1.0 / 255.0)

    def _draw_mark(self, img: np.ndarray, light: np.ndarray, mark_px: np.ndarray) -> None:
        """A retinal target: a pale spot with a darker rim, lit like the retina around it."""
        b = self.box([mark_px])
        if b.empty:
            return
        m = raster([mark_px], b, convex=True, dtype=np.float32)
        inner = cv2.erode(m, np.ones((3, 3), np.uint8), iterations=max(1, b.height // 8))
        rim = (m - inner)[..., None]
        inner = inner[..., None]
        roi = img[b.slices].astype(np.float32)
        lum = light[b.slices].astype(np.float32) * (255.0 / LIGHT_ONE)
        out = roi * (1 - inner - rim) + MARK_RGB * lum * inner + 0.4 * roi * rim
        win = self.view.window[b.slices][..., None]
        img[b.slices] = np.where(win, np.clip(out, 0, 255), 0).astype(np.uint8)

    def camera_effects(self, img: np.ndarray) -> np.ndarray:
        """Defocus (a box blur of the same σ) and sensor noise (a crop of a cached noise field)."""
        app = self.app
        if app.blur_sigma_px > 0.3:
            k = 2 * int(round(app.blur_sigma_px * np.sqrt(12.0) / 2)) + 1  # box of width w has σ = w/√12
            img = cv2.blur(img, (k, k))
        if app.noise_sigma > 0.05:
            field = noise_field(self.H, self.W)
            dy, dx = divmod(app.noise_seed % (NOISE_MARGIN_PX**2), NOISE_MARGIN_PX)
            crop = field[dy: dy + self.H, dx: dx + self.W]
            img = cv2.addWeighted(img, 1.0, crop, app.noise_sigma / NOISE_FIELD_SIGMA, 0.0, dtype=cv2.CV_8U)
        return img


NOISE_MARGIN_PX = 64
NOISE_FIELD_SIGMA = 32.0


@lru_cache(maxsize=2)
def noise_field(height_px: int, width_px: int) -> np.ndarray:
    """Gaussian noise (σ = 32 levels, int16), drawn once; frames use shifted crops of it."""
    rng = np.random.default_rng(20240613)
    shape = (height_px + NOISE_MARGIN_PX, width_px + NOISE_MARGIN_PX, 3)
    return np.clip(rng.normal(0.0, NOISE_FIELD_SIGMA, shape), -32000, 32000).astype(np.int16)
