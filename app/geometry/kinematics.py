"""Instrument kinematics about a remote centre of motion (the trocar).

State ``<r, θh, θv>``: tip = rcm + r · (cos θv cos θh, cos θv sin θh, sin θv). θh is the azimuth
about +z (a horizontal rotation never changes the tip depth), θv the elevation (negative = down).
Angles are radians here; configs and screens use degrees.
"""

from __future__ import annotations

import numpy as np


def axis_from_angles(theta_h_rad: np.ndarray, theta_v_rad: np.ndarray) -> np.ndarray:
    """Unit insertion axis ``(..., 3)`` for the given azimuth and elevation."""
    th = np.asarray(theta_h_rad, dtype=float)
    tv = np.asarray(theta_v_rad, dtype=float)
    return np.stack(
        [np.cos(tv) * np.cos(th), np.cos(tv) * np.sin(th), np.sin(tv) * np.ones_like(th)], axis=-1
    )


def tip_from_pose(
    rcm_mm: np.ndarray, r_mm: np.ndarray, theta_h_rad: np.ndarray, theta_v_rad: np.ndarray
) -> np.ndarray:
    """Tip position ``(..., 3)`` mm of an instrument inserted ``r_mm`` past its trocar."""
    axis = axis_from_angles(theta_h_rad, theta_v_rad)
    return np.asarray(rcm_mm, dtype=float) + np.asarray(r_mm, dtype=float)[..., None] * axis


def pose_from_tip(
    rcm_mm: np.ndarray, tip_mm: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Inverse kinematics: ``(r_mm, theta_h_rad, theta_v_rad)`` that put the tip at ``tip_mm``.

    θh is returned in (-π, π]; at r = 0 the angles are 0 by convention.
    """
    d = np.asarray(tip_mm, dtype=float) - np.asarray(rcm_mm, dtype=float)
    r = np.linalg.norm(d, axis=-1)
    theta_h = np.arctan2(d[..., 1], d[..., 0])
    with np.errstate(invalid="ignore", divide="ignore"):
        theta_v = np.where(r > 0, np.arcsin(np.clip(d[..., 2] / np.where(r > 0, r, 1), -1, 1)), 0.0)
    return r, theta_h, theta_v


def wrap_angle_rad(angle_rad: np.ndarray) -> np.ndarray:
    """Wrap an angle to (-π, π]."""
    a = np.asarray(angle_rad, dtype=float)
    return np.pi - np.mod(np.pi - a, 2 * np.pi)
