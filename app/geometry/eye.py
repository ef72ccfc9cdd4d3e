"""The eye: a sphere centred at the origin whose inner surface is the retina, and its limbus."""

from __future__ import annotations

import numpy as np


def limbus_z_mm(radius_mm: float, limbus_radius_mm: float) -> float:
    """Height of the limbus plane: the circle of ``limbus_radius_mm`` on top of the sphere."""
    return float(np.sqrt(radius_mm**2 - limbus_radius_mm**2))


def trocar_position_mm(
    radius_mm: float, limbus_radius_mm: float, clock_hour: float, behind_limbus_mm: float
) -> np.ndarray:
    """A trocar on the sphere, ``behind_limbus_mm`` of arc behind the limbus, at a clock hour.

    Clock hours are read in the microscope view: 12 o'clock is image up (+y), 3 o'clock image
    right (+x). Returns ``(3,)`` mm.
    """
    polar_rad = np.arcsin(limbus_radius_mm / radius_mm) + behind_limbus_mm / radius_mm
    azimuth_rad = np.deg2rad(90.0 - 30.0 * clock_hour)
    return radius_mm * np.array(
        [
            np.sin(polar_rad) * np.cos(azimuth_rad),
            np.sin(polar_rad) * np.sin(azimuth_rad),
            np.cos(polar_rad),
        ]
    )


def retina_clearance_mm(points_mm: np.ndarray, radius_mm: float) -> np.ndarray:
    """Shortest distance from points inside the eye to the retina sphere; negative outside."""
    return radius_mm - np.linalg.norm(np.asarray(points_mm, dtype=float), axis=-1)


def retina_point_below(xy_mm: np.ndarray, radius_mm: float) -> np.ndarray:
    """The retina point straight below ``(..., 2)`` xy (the lower hemisphere); NaN outside."""
    xy = np.asarray(xy_mm, dtype=float)
    rho2 = np.sum(xy**2, axis=-1)
    with np.errstate(invalid="ignore"):
        z = -np.sqrt(radius_mm**2 - rho2)
    return np.concatenate([xy, z[..., None]], axis=-1)


def vertical_clearance_mm(points_mm: np.ndarray, radius_mm: float) -> np.ndarray:
    """Height of points above the retina directly below them (the paper's depth to retina)."""
    p = np.asarray(points_mm, dtype=float)
    return p[..., 2] - retina_point_below(p[..., :2], radius_mm)[..., 2]
