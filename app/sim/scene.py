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


@lru_cache(maxsize=256)
def scene_of(config: ScenarioConfig) -> Scene:
    eye = config.eye
    return Scene(
        config=config,
        camera=config.camera.build(),
        eye_radius_mm=eye.radius_mm,
        limbus_z_mm=eye.limbus_z_mm,
        limbus_radius_mm=eye.limbus_radius_mm,
        needle_rcm_mm=config.needle.trocar.position_mm(eye),
        light_rcm_mm=config.light.trocar.position_mm(eye),
        needle_radius_mm=config.needle.outer_diameter_mm / 2,
        light_radius_mm=config.light.shaft_diameter_mm / 2,
        cone_half_angle_rad=float(np.deg2rad(config.light.cone_half_angle_deg)),
    )
