"""Fundus textures: a procedural one (orange-red, vessel tree, optic disc, macula) or a photograph.

A texture is a float32 RGB image in [0, 1], centred on the posterior pole; :mod:`app.sim.render.view`
maps it onto the retina sphere so that its shorter side spans the visible retina.
"""

from __future__ import annotations

import math
from functools import lru_cache
from pathlib import Path

import cv2
import numpy as np

from app.errors import UserError

BACKGROUND_RGB = np.array([0.80, 0.34, 0.17], np.float32)
ARTERY_RGB = np.array([0.72, 0.17, 0.09], np.float32)
VEIN_RGB = np.array([0.50, 0.08, 0.06], np.float32)
DISC_RGB = np.array([0.98, 0.80, 0.52], np.float32)
CUP_RGB = np.array([1.0, 0.93, 0.76], np.float32)


def load_fundus_photo(path: str | Path) -> np.ndarray:
    """A user fundus photograph of any size as float32 RGB in [0, 1]; one-line UserError if unusable."""
    p = Path(path)
    if not p.is_file():
        raise UserError(f"fundus: {p} does not exist or is not a file (give a PNG/JPEG photograph)")
    img = cv2.imread(str(p), cv2.IMREAD_COLOR)
    if img is None or img.size == 0:
        raise UserError(f"fundus: {p} is not a readable image (allowed: any format OpenCV reads, e.g. PNG, JPEG)")
    if min(img.shape[:2]) < 16:
        raise UserError(f"fundus: {p} is {img.shape[1]}x{img.shape[0]} px (allowed: at least 16 px a side)")
    rgb = cv2.cvtColor(img, cv2.COLOR_BGR2RGB).astype(np.float32) / 255.0
    # Photos carry their flash exposure: normalise so the bright fundus reads like our albedo.
    centre = rgb[rgb.shape[0] // 4 : 3 * rgb.shape[0] // 4, rgb.shape[1] // 4 : 3 * rgb.shape[1] // 4]
    level = float(np.percentile(centre.max(axis=2), 90)) or 1.0
    return np.clip(rgb * (0.9 / level), 0.0, 1.0)


def _noise(rng: np.random.Generator, size_px: int, cells: int) -> np.ndarray:
    """Smooth value noise in about [-1, 1] with ``cells`` features across."""
    g = rng.normal(0.0, 1.0, (cells, cells)).astype(np.float32)
    return cv2.resize(g, (size_px, size_px), interpolation=cv2.INTER_CUBIC)


def _grow_vessel(
    rng: np.random.Generator,
    start_mm: np.ndarray,
    angle_rad: float,
    width_mm: float,
    length_mm: float,
    fovea_mm: np.ndarray,
    out: list[tuple[np.ndarray, float]],
    depth: int = 0,
    orbit: float = 0.0,
) -> None:
    """A wandering vessel that branches and keeps out of the macula. ``orbit`` (±1: counter- /
    clockwise) makes it an arcade that sweeps around the fovea before running on to the periphery."""
    step_mm = 0.12
    pts = [start_mm.copy()]
    p, a = start_mm.copy(), angle_rad
    arcade_mm, swept, last = rng.uniform(3.0, 3.8), 0.0, None
    for i in range(int(length_mm / step_mm)):
        to_fovea = fovea_mm - p
        dist = float(np.hypot(*to_fovea))
        theta = math.atan2(-to_fovea[1], -to_fovea[0])  # position angle seen from the fovea
        if last is not None:
            swept += abs(math.remainder(theta - last, 2 * math.pi))
        last = theta
        if orbit and swept < 2.0:  # follow a circle around the fovea (tangent + radial correction)
            radial = (dist - arcade_mm) / arcade_mm
            want = math.atan2(orbit * math.cos(theta) - 1.5 * radial * math.sin(theta),
                              -orbit * math.sin(theta) - 1.5 * radial * math.cos(theta))
            a += 0.12 * math.sin(want - a)
        elif dist < 2.6:  # steer away from the avascular fovea
            away = math.atan2(-to_fovea[1], -to_fovea[0])
            a += 0.15 * math.sin(away - a)
        a += rng.normal(0.0, 0.06)
        p = p + step_mm * np.array([math.cos(a), math.sin(a)])
        pts.append(p.copy())
        if depth < 4 and i > 4 and rng.random() < 0.035:
            side = rng.choice([-1.0, 1.0])
            _grow_vessel(rng, p, a + side * rng.uniform(0.5, 1.1), width_mm * 0.7,
                         length_mm * rng.uniform(0.35, 0.6), fovea_mm, out, depth + 1)
            width_mm *= 0.9
    out.append((np.array(pts), width_mm))


@lru_cache(maxsize=8)
def procedural_fundus(seed: int = 0, size_px: int = 1024, extent_mm: float = 22.0) -> np.ndarray:
    """A fundus texture ``(size_px, size_px, 3)`` spanning ``extent_mm`` of retina (arc length).

    Cached (a pure function of its arguments, ~0.5 s to make); the array is read-only.
    """
    rng = np.random.default_rng(seed)
    px_per_mm = size_px / extent_mm
    side = 1.0 if seed % 2 == 0 else -1.0  # right or left eye: the disc sits nasal of the fovea
    fovea_mm = np.array([side * 0.6, rng.uniform(-0.3, 0.3)])
    disc_mm = fovea_mm + np.array([-side * rng.uniform(4.2, 4.9), rng.uniform(0.0, 0.6)])
    coords = (np.arange(size_px, dtype=np.float32) + 0.5) / px_per_mm - extent_mm / 2
    x_mm, y_mm = np.meshgrid(coords, -coords)  # texture rows grow toward −y like the image

    choroid = (1.0 + 0.05 * _noise(rng, size_px, 7) + 0.035 * _noise(rng, size_px, 36)
               + 0.025 * _noise(rng, size_px, 160))
    tint = rng.normal(0.0, 0.03, 3).astype(np.float32)
    img = (BACKGROUND_RGB + tint)[None, None, :] * choroid[..., None]
    r_fovea2 = (x_mm - fovea_mm[0]) ** 2 + (y_mm - fovea_mm[1]) ** 2
    macula = 1.0 - 0.38 * np.exp(-r_fovea2 / (2 * 1.1**2)) - 0.15 * np.exp(-r_fovea2 / (2 * 0.25**2))
    img *= macula[..., None] * np.array([1.0, 0.92, 0.95], np.float32)

    vessels: list[tuple[np.ndarray, float]] = []
    for k, (base_deg, width_mm) in enumerate([(62, 0.19), (-62, 0.19), (150, 0.12), (-150, 0.12),
                                               (45, 0.15), (-45, 0.15), (170, 0.10), (-170, 0.10)]):
        angle = math.radians(base_deg if side > 0 else 180 - base_deg) + rng.normal(0, 0.1)
        # The temporal trunks (superior clockwise, inferior counter-clockwise for a right eye) arc.
        orbit = -side * math.copysign(1.0, base_deg) if abs(base_deg) < 90 else 0.0
        _grow_vessel(rng, disc_mm, angle, width_mm, rng.uniform(11.0, 15.0), fovea_mm, vessels, 0, orbit)
        if k == 3:
            artery_count = len(vessels)
    for mask_colour, chosen in ((VEIN_RGB, vessels[:artery_count]), (ARTERY_RGB, vessels[artery_count:])):
        mask = np.zeros((size_px, size_px), np.uint8)
        for pts_mm, width_mm in chosen:
            pix = np.stack([(pts_mm[:, 0] + extent_mm / 2) * px_per_mm,
                            (extent_mm / 2 - pts_mm[:, 1]) * px_per_mm], -1)
            thick = max(1, round(width_mm * px_per_mm))
            cv2.polylines(mask, [np.round(pix * 16).astype(np.int32)], False, 255, thick, cv2.LINE_AA, 4)
        m = cv2.GaussianBlur(mask, (0, 0), 1.2).astype(np.float32)[..., None] / 255.0
        img = img * (1 - 0.85 * m) + mask_colour * 0.85 * m

    r_disc = np.sqrt((x_mm - disc_mm[0]) ** 2 + (y_mm - disc_mm[1]) ** 2)
    disc_r_mm = rng.uniform(0.8, 1.0)
    disc = np.clip((disc_r_mm - r_disc) / 0.12, 0, 1)[..., None]
    cup = np.clip((0.45 * disc_r_mm - r_disc) / 0.25, 0, 1)[..., None]
    img = img * (1 - disc) + DISC_RGB * disc
    img = img * (1 - cup) + CUP_RGB * cup
    out = np.clip(img, 0.0, 1.0).astype(np.float32)
    out.flags.writeable = False
    return out
