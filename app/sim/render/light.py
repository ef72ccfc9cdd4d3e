"""Endoillumination: a point light at the probe tip with a cone around the probe axis.

Brightness at a point falls with the angle off the cone axis (a hot centre, a soft rim at the cone
edge, a faint scatter outside), with the inverse square of the distance, and, on the retina, with
the cosine of the incidence. The microscope's auto-exposure keeps the spot centre near ``gain``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from app.geometry.shadow import ray_sphere_far

OUTSIDE_SCATTER = 0.04  # the faint glow outside the cone (light scattered in the vitreous)


@dataclass(frozen=True)
class LightModel:
    tip_mm: np.ndarray  # (3,)
    axis: np.ndarray  # (3,) unit
    cos_cone: float
    gain: float = 1.0
    hotspot: float = 0.45  # how much darker the cone edge is than its centre
    rim_width: float = 0.15  # fraction of the cone over which the edge fades
    exposure_mm2: float = 1.0

    @staticmethod
    def of(tip_mm: np.ndarray, axis: np.ndarray, cone_half_angle_rad: float, eye_radius_mm: float,
           gain: float = 1.0, hotspot: float = 0.45, rim_width: float = 0.15) -> LightModel:
        d_axis = float(ray_sphere_far(tip_mm, axis, eye_radius_mm))
        # Auto-exposure: normalise the inverse square at the spot centre, keeping a mild distance cue.
        exposure = d_axis**2 * min(1.4, max(0.6, (8.0 / d_axis) ** 0.6))
        return LightModel(np.asarray(tip_mm, float), np.asarray(axis, float), float(np.cos(cone_half_angle_rad)),
                          gain, hotspot, rim_width, exposure)

    def irradiance(self, points_mm: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``(E, to_light_unit, margin)``: irradiance on a surface facing the light, the unit
        direction toward the light and the cone margin, for points ``(..., 3)``."""
        dt = points_mm.dtype
        d = self.tip_mm.astype(dt) - points_mm
        dist2 = np.maximum((d * d) @ np.ones(3, dt), 1e-6)  # matmul: far faster than sum(axis=-1)
        dist = np.sqrt(dist2)
        to_light = d / dist[..., None]
        cos_off = -(to_light @ self.axis.astype(dt))
        margin = cos_off - self.cos_cone
        t = (1.0 - cos_off) / (1.0 - self.cos_cone)  # 0 on the axis, 1 at the cone edge
        inside = (1.0 - self.hotspot * t) * (0.12 + 0.88 * np.clip((1.0 - t) / self.rim_width, 0.0, 1.0))
        outside = 0.12 * (1.0 - self.hotspot) * np.exp(-(t - 1.0) / 0.04)
        profile = np.where(t <= 1.0, inside, outside) + OUTSIDE_SCATTER
        E = (self.gain * self.exposure_mm2) * profile / dist2
        return E.astype(dt), to_light, margin
