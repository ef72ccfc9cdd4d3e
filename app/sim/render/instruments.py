"""Drawing the instruments and a floating target onto the image, shaded by the probe's light.

A shaft is drawn as strips along its length and around its visible half (a cylinder seen from the
camera), each strip a projected quad with Lambert + Blinn-Phong shading from the light tip.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import cv2
import numpy as np

from app.geometry.camera import Camera
from app.sim.render.light import LightModel
from app.sim.render.shapes import shaft_frame, view_dirs

SHIFT = 4  # sub-pixel bits for cv2 polygon drawing
SCALE = 1 << SHIFT
N_SEGMENTS = 20
N_STRIPS = 7
STEEL_RGB = np.array([0.70, 0.71, 0.74])
PROBE_RGB = np.array([0.55, 0.56, 0.60])


@dataclass(frozen=True)
class Material:
    rgb: np.ndarray
    gloss_exp: float = 40.0  # Blinn-Phong exponent
    specular: float = 0.9
    ambient: float = 0.30  # light bounced off the lit fundus


def to_fixed(px: np.ndarray) -> np.ndarray:
    """Pixels → cv2 fixed point (SHIFT bits); non-finite points go far off-image."""
    a = np.asarray(px, dtype=np.float64) * SCALE
    a[~np.isfinite(a)] = -1e4 * SCALE
    np.clip(a, -(2**26), 2**26, out=a)
    return np.rint(a).astype(np.int32)


def tone_map(rgb: np.ndarray) -> np.ndarray:
    """Linear radiance → 8-bit with a soft shoulder: bright metal near the light saturates gently."""
    return 255.0 * (1.0 - np.exp(-1.5 * np.clip(rgb, 0.0, None)))


def fill(img: np.ndarray, poly_px: np.ndarray, colour, convex: bool = True) -> None:
    """Fill the polygon (px) into ``img``; nothing where ``img`` has no pixels (a layer's box that
    meets the image along an edge only: OpenCV 5 refuses a zero-row image)."""
    if img.size == 0:
        return
    pts = to_fixed(poly_px)
    if convex:
        cv2.fillConvexPoly(img, pts, colour, cv2.LINE_8, SHIFT)
    else:
        cv2.fillPoly(img, [pts], colour, cv2.LINE_8, SHIFT)


def draw_shaft(img: np.ndarray, camera: Camera, base_mm: np.ndarray, tip_mm: np.ndarray, radius_mm: float,
               light: LightModel | None, material: Material, bevel: bool = False,
               cap_px: np.ndarray | None = None, cap_rgb: tuple[float, float, float] | None = None) -> None:
    """Shade a cylinder base → tip (and its end cap, px) into ``img`` (uint8 RGB); ``light=None``
    means ambient light only."""
    n_seg = N_SEGMENTS if light is not None else 1  # unlit: shading does not change along the shaft
    centre, side, front = shaft_frame(camera, base_mm, tip_mm, n_seg + 1)
    phi = np.linspace(-np.pi / 2, np.pi / 2, N_STRIPS + 1)
    # Surface points (segments+1, strips+1, 3) and the normal at each strip's middle.
    ring = np.sin(phi)[None, :, None] * side[:, None] + np.cos(phi)[None, :, None] * front[:, None]
    surf_px = camera.project(centre[:, None] + radius_mm * ring)[0]
    mid_phi = 0.5 * (phi[1:] + phi[:-1])
    mid_c = 0.5 * (centre[1:] + centre[:-1])
    n = (np.sin(mid_phi)[None, :, None] * side[:-1, None] + np.cos(mid_phi)[None, :, None] * front[:-1, None])
    v = view_dirs(camera, mid_c)[:, None]
    colour = material.ambient * (0.5 + 0.5 * np.cos(mid_phi))[None, :, None] * material.rgb
    if light is not None:
        E, to_light, _ = light.irradiance(mid_c)
        l_dir = to_light[:, None]
        diffuse = np.clip(np.sum(n * l_dir, -1), 0, None)
        h = l_dir + v
        h /= np.linalg.norm(h, axis=-1, keepdims=True)
        spec = np.clip(np.sum(n * h, -1), 0, None) ** material.gloss_exp * material.specular
        colour = colour + E[:, None, None] * (0.55 * diffuse[..., None] * material.rgb + spec[..., None])
    rgb = np.broadcast_to(tone_map(colour), (n_seg, N_STRIPS, 3)).tolist()
    if cap_px is not None and cap_rgb is None:  # a metal end shows where the shaft does not cover it
        fill(img, cap_px, (0.8 * np.mean(rgb[-1], axis=0)).tolist())
    # All quads at once in fixed point: (segments, strips, 4 corners, 2).
    fixed = to_fixed(surf_px)
    quads = np.stack([fixed[:-1, :-1], fixed[1:, :-1], fixed[1:, 1:], fixed[:-1, 1:]], axis=2)
    for k in range(n_seg):
        row, colours = quads[k], rgb[k]
        for j in range(N_STRIPS):
            cv2.fillConvexPoly(img, row[j], colours[j], cv2.LINE_8, SHIFT)
    if cap_px is not None and cap_rgb is not None:  # a glowing end (the light fibre) shows whole
        fill(img, cap_px, cap_rgb)
    if bevel:
        _draw_bevel(img, camera, base_mm, tip_mm, radius_mm, light)


def _draw_bevel(img, camera, base_mm, tip_mm, radius_mm, light: LightModel | None) -> None:
    """The oblique cut of the cannula: a bright rim around the dark lumen near the tip."""
    axis = (tip_mm - base_mm) / np.linalg.norm(tip_mm - base_mm)
    _, side, front = shaft_frame(camera, tip_mm - axis, tip_mm, 2)
    length = 4.0 * radius_mm
    a = np.linspace(0, 2 * np.pi, 20, endpoint=False)[:, None]
    centre = tip_mm - 0.5 * length * axis + 0.3 * radius_mm * front[1]
    E = float(light.irradiance(tip_mm[None])[0][0]) if light is not None else 0.0
    for scale, level in ((1.0, 0.35 + 0.65 * min(E, 1.2)), (0.62, 0.04 + 0.05 * min(E, 1.0))):
        pts = centre + scale * (0.5 * length * np.cos(a) * axis + 0.8 * radius_mm * np.sin(a) * side[1])
        fill(img, camera.project(pts)[0], (np.array([0.85, 0.86, 0.9]) * 255 * level).tolist())


GLOW_PEAK = 1.4  # the sprite's maximum, in units of 255


@lru_cache(maxsize=8)
def _glow_sprite(radius_px: float) -> np.ndarray:
    """A warm-white glare ``(2r+1, 2r+1, 3)`` uint8 (a core and a wide halo), scaled by 1/GLOW_PEAK."""
    r = int(np.ceil(8 * radius_px))
    yy, xx = np.mgrid[-r: r + 1, -r: r + 1].astype(np.float32)
    d2 = (xx**2 + yy**2) / radius_px**2
    g = (np.exp(-d2) + 0.4 * np.exp(-d2 / 8.0)) / GLOW_PEAK
    return np.round(g[..., None] * np.array([255.0, 245.0, 225.0], np.float32)).astype(np.uint8)


def draw_glow(img: np.ndarray, centre_px: np.ndarray, radius_px: float, strength: float,
              window_rgb: np.ndarray) -> None:
    """Additive glare around the light tip (light scattered in the vitreous), inside the window."""
    sprite = _glow_sprite(float(radius_px))
    r = sprite.shape[0] // 2
    cu, cv = int(round(centre_px[0])), int(round(centre_px[1]))
    H, W = img.shape[:2]
    xa, ya, xb, yb = max(cu - r, 0), max(cv - r, 0), min(cu + r + 1, W), min(cv + r + 1, H)
    if xa >= xb or ya >= yb:
        return
    crop = sprite[ya - (cv - r): yb - (cv - r), xa - (cu - r): xb - (cu - r)]
    crop = cv2.multiply(crop, window_rgb[ya:yb, xa:xb], scale=1.0 / 255)
    roi = img[ya:yb, xa:xb]
    cv2.addWeighted(roi, 1.0, crop, strength * GLOW_PEAK, 0.0, dst=roi)


def draw_sphere(img: np.ndarray, mask: np.ndarray, x0: int, y0: int, camera: Camera, centre_mm: np.ndarray,
                radius_mm: float, light: LightModel, rgb: np.ndarray) -> None:
    """Shade a floating sphere inside ``mask`` (its silhouette, a box at x0, y0) lit by the probe."""
    ys, xs = np.nonzero(mask)
    if len(xs) == 0:
        return
    xs, ys = xs + x0, ys + y0
    c_px = camera.project(centre_mm)[0]
    rad_px = max(float(np.max(np.hypot(xs - c_px[0], ys - c_px[1]))), 1.0)
    dx, dy = (xs - c_px[0]) / rad_px, (ys - c_px[1]) / rad_px
    nz = np.sqrt(np.clip(1 - dx * dx - dy * dy, 0, 1))
    n = np.stack([dx, -dy, nz], -1)  # image right = +x, image down = −y, toward the camera = +z
    E, to_light, _ = light.irradiance(centre_mm[None])
    l_dir = to_light[0]
    diffuse = np.clip(n @ l_dir, 0, None)
    h = l_dir + np.array([0.0, 0.0, 1.0])
    spec = np.clip(n @ (h / np.linalg.norm(h)), 0, None) ** 30
    shade = 0.12 * (0.4 + 0.6 * nz)[:, None] * rgb + float(E[0]) * (0.75 * diffuse[:, None] * rgb + 0.5 * spec[:, None])
    img[ys, xs] = tone_map(shade).astype(np.uint8)
