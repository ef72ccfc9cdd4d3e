"""Geometry resolved once per scenario: camera, trocars, radii. Shared by every step."""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from app.config import ScenarioConfig
from app.geometry.camera import Camera


@dataclass(frozen=True)
class Scene:
    """The static part of a scenario, precomputed for fast stepping."""

    config: ScenarioConfig
    camera: Camera
    eye_radius_mm: float
    limbus_z_mm: float
    limbus_radius_mm: float
    needle_rcm_mm: np.ndarray
    light_rcm_mm: np.ndarray
    needle_radius_mm: float
    light_radius_mm: float
    cone_half_angle_rad: float
    # The trocars as float tuples, for the per-step scalar maths (:mod:`app.geometry.scalar`).
    needle_rcm_xyz: tuple[float, float, float]
    light_rcm_xyz: tuple[float, float, float]


@lru_cache(maxsize=256)
def scene_of(config: ScenarioConfig) -> Scene:
    eye = config.eye
    needle_rcm = config.needle.trocar.position_mm(eye)
    light_rcm = config.light.trocar.position_mm(eye)
    return Scene(
        config=config,
        camera=config.camera.build(),
        eye_radius_mm=eye.radius_mm,
        limbus_z_mm=eye.limbus_z_mm,
        limbus_radius_mm=eye.limbus_radius_mm,
        needle_rcm_mm=needle_rcm,
        light_rcm_mm=light_rcm,
        needle_radius_mm=config.needle.outer_diameter_mm / 2,
        light_radius_mm=config.light.shaft_diameter_mm / 2,
        cone_half_angle_rad=float(np.deg2rad(config.light.cone_half_angle_deg)),
        needle_rcm_xyz=(float(needle_rcm[0]), float(needle_rcm[1]), float(needle_rcm[2])),
        light_rcm_xyz=(float(light_rcm[0]), float(light_rcm[1]), float(light_rcm[2])),
    )
