"""What each pixel sees through the limbus window: computed once per camera and eye.

Every pixel's ray enters the eye through the limbus window (or is blocked by the sclera: black)
and hits the retina at its far intersection with the eye sphere. The fundus colour at that point
is looked up once (``albedo``); lighting is computed per frame on a coarser grid of the same rays.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from app.geometry.camera import Camera
from app.geometry.shadow import ray_sphere_far

RIM_FADE_PX = 10.0  # at 1024 px width
COARSE_FACTOR = 8  # lighting grid = image / 8 (128² for a 1024² frame); light is smooth


@dataclass(frozen=True)
class View:
    """Per-camera precomputation.

    Attributes:
        window: ``(H, W)`` bool, the pixel's ray passes through the limbus window.
        retina_mm: ``(h, w, 3)`` float32 retina points hit by the coarse grid's rays.
        arc_mm: ``(H, W, 2)`` float32 retina position as arc length from the posterior pole.
        visible_arc_mm: largest arc radius seen through the window.
        vignette_r2: ``(h, w)`` float32 squared distance from the image centre / half-diagonal.
    """

    window: np.ndarray
    retina_mm: np.ndarray
    arc_mm: np.ndarray
    visible_arc_mm: float
    vignette_r2: np.ndarray
    window_rgb: np.ndarray  # (H, W, 3) uint8 window transmission, 0 outside, 255 inside, soft at the rim


def _retina_hits(camera: Camera, uv_px: np.ndarray, radius_mm: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    origins, dirs = camera.pixel_to_ray(uv_px)
    t = ray_sphere_far(origins, dirs, radius_mm)
    return origins + t[..., None] * dirs, origins, dirs


def _through_window(origins: np.ndarray, dirs: np.ndarray, limbus_z_mm: float, limbus_radius_mm: float) -> np.ndarray:
    with np.errstate(invalid="ignore", divide="ignore"):
        s = (limbus_z_mm - origins[..., 2]) / dirs[..., 2]
    xy = origins[..., :2] + s[..., None] * dirs[..., :2]
    return (np.sum(xy**2, axis=-1) <= limbus_radius_mm**2) & (s > 0)


def _grid(width_px: int, height_px: int, factor: int) -> np.ndarray:
    """Pixel-centre coordinates of a grid ``factor`` times coarser, aligned like cv2.resize."""
    w, h = width_px // factor, height_px // factor
    u = (np.arange(w) + 0.5) * (width_px / w) - 0.5
    v = (np.arange(h) + 0.5) * (height_px / h) - 0.5
    uu, vv = np.meshgrid(u, v)
    return np.stack([uu, vv], -1)


def arc_coordinates(points_mm: np.ndarray, radius_mm: float) -> np.ndarray:
    """Retina points → arc-length coordinates ``(..., 2)`` mm around the posterior pole (0, 0, −R)."""
    p = np.asarray(points_mm, dtype=np.float64)
    polar = np.arccos(np.clip(-p[..., 2] / radius_mm, -1.0, 1.0))
    rho = np.hypot(p[..., 0], p[..., 1])
    scale = np.where(rho > 1e-9, radius_mm * polar / np.maximum(rho, 1e-9), 1.0)
    return p[..., :2] * scale[..., None]


def build_view(camera: Camera, radius_mm: float, limbus_z_mm: float, limbus_radius_mm: float) -> View:
    W, H = camera.width_px, camera.height_px
    full = _grid(W, H, 1)
    hits, o, d = _retina_hits(camera, full, radius_mm)
    window = _through_window(o, d, limbus_z_mm, limbus_radius_mm) & np.isfinite(hits[..., 0])
    arc = arc_coordinates(np.nan_to_num(hits), radius_mm).astype(np.float32)
    visible = float(np.sqrt(np.max(np.sum(arc[window] ** 2, axis=-1)))) if window.any() else radius_mm
    coarse = _grid(W, H, COARSE_FACTOR)
    coarse_hits = np.nan_to_num(_retina_hits(camera, coarse, radius_mm)[0]).astype(np.float32)
    r = np.hypot(coarse[..., 0] - W / 2, coarse[..., 1] - H / 2) / (0.5 * np.hypot(W, H))
    # The lens and iris rim fade the field's edge over a few pixels instead of cutting it.
    rim_px = RIM_FADE_PX * W / 1024
    inside_px = cv2.distanceTransform(window.astype(np.uint8), cv2.DIST_L2, 5)
    fade = np.clip(inside_px / rim_px, 0.0, 1.0) ** 0.7
    window_rgb = np.repeat(np.round(255 * fade).astype(np.uint8)[..., None], 3, axis=2)
    return View(window, coarse_hits, arc, visible, (r**2).astype(np.float32), window_rgb)


def map_texture(view: View, texture: np.ndarray) -> np.ndarray:
    """Fundus albedo ``(H, W, 3)`` uint8: the texture centred on the pole, its shorter side
    spanning the visible retina, black outside the window."""
    th, tw = texture.shape[:2]
    px_per_mm = min(th, tw) / (2.0 * view.visible_arc_mm)
    map_x = (tw / 2 + view.arc_mm[..., 0] * px_per_mm - 0.5).astype(np.float32)
    map_y = (th / 2 - view.arc_mm[..., 1] * px_per_mm - 0.5).astype(np.float32)
    albedo = cv2.remap(texture, map_x, map_y, cv2.INTER_LINEAR, borderMode=cv2.BORDER_REFLECT)
    albedo *= view.window_rgb * np.float32(1 / 255)  # black outside the window, soft at its rim
    return np.clip(albedo * 255.0 + 0.5, 0, 255).astype(np.uint8)
