"""Shadow casting from a point light inside the eye onto the retina sphere."""

from __future__ import annotations

import numpy as np


def ray_sphere_far(origin_mm: np.ndarray, direction: np.ndarray, radius_mm: float) -> np.ndarray:
    """Largest ray parameter t where ``origin + t·direction`` meets the sphere (unit direction).

    For an origin inside the sphere this is the one forward intersection. NaN where the ray
    misses (only possible from outside).
    """
    o = np.asarray(origin_mm, dtype=float)
    d = np.asarray(direction, dtype=float)
    b = np.sum(o * d, axis=-1)
    c = np.sum(o * o, axis=-1) - radius_mm**2
    disc = b * b - c
    if (disc >= 0).all():  # always so from inside the eye; np.errstate is the slow part
        return -b + np.sqrt(disc)
    with np.errstate(invalid="ignore"):
        return -b + np.sqrt(disc)


def cast_shadow(light_mm: np.ndarray, points_mm: np.ndarray, radius_mm: float) -> np.ndarray:
    """Shadow ``(..., 3)`` of points: the far hit of the ray light → point with the sphere.

    A point on the retina is its own shadow. Points at the light itself give NaN.
    """
    light = np.asarray(light_mm, dtype=float)
    p = np.asarray(points_mm, dtype=float)
    d = p - light
    n = np.linalg.norm(d, axis=-1, keepdims=True)
    if (n > 0).all():
        u = d / n
    else:
        with np.errstate(invalid="ignore", divide="ignore"):
            u = d / n
    t = ray_sphere_far(light, u, radius_mm)
    return light + t[..., None] * u


def segment_segment_distance(
    p0: np.ndarray, p1: np.ndarray, q0: np.ndarray, q1: np.ndarray
) -> np.ndarray:
    """Shortest distance between segments p0–p1 and q0–q1, broadcasting ``(..., 3)`` inputs."""
    p0, p1, q0, q1 = (np.asarray(a, dtype=float) for a in (p0, p1, q0, q1))
    u, v, w = p1 - p0, q1 - q0, p0 - q0
    a = np.sum(u * u, axis=-1)
    b = np.sum(u * v, axis=-1)
    c = np.sum(v * v, axis=-1)
    d = np.sum(u * w, axis=-1)
    e = np.sum(v * w, axis=-1)
    den = a * c - b * b
    eps = 1e-12
    # Closest parameters on the infinite lines, then clamped (classic Eberly clamping).
    with np.errstate(invalid="ignore", divide="ignore"):
        s = np.where(den > eps, (b * e - c * d) / np.where(den > eps, den, 1), 0.0)
    s = np.clip(s, 0.0, 1.0)
    with np.errstate(invalid="ignore", divide="ignore"):
        t = np.where(c > eps, (b * s + e) / np.where(c > eps, c, 1), 0.0)
    t_clamped = np.clip(t, 0.0, 1.0)
    with np.errstate(invalid="ignore", divide="ignore"):
        s = np.where(
            t != t_clamped,
            np.clip(np.where(a > eps, (b * t_clamped - d) / np.where(a > eps, a, 1), 0.0), 0, 1),
            s,
        )
    diff = (p0 + s[..., None] * u) - (q0 + t_clamped[..., None] * v)
    return np.linalg.norm(diff, axis=-1)


def shaft_shadow_outline(
    light_mm: np.ndarray,
    base_mm: np.ndarray,
    tip_mm: np.ndarray,
    shaft_radius_mm: float,
    eye_radius_mm: float,
    n_samples: int = 32,
) -> np.ndarray:
    """Shadow of a cylindrical shaft base → tip: ``(n_samples, 3, 3)`` points on the retina.

    For each sample along the axis (base first, tip last) the shadows of the centre point and of
    the two silhouette points (offset by the radius, perpendicular to the light plane) are
    returned as ``[:, 0]`` centre, ``[:, 1]`` left edge, ``[:, 2]`` right edge.
    """
    light = np.asarray(light_mm, dtype=float)
    base = np.asarray(base_mm, dtype=float)
    tip = np.asarray(tip_mm, dtype=float)
    s = np.linspace(0.0, 1.0, n_samples)[:, None]
    centre = base + s * (tip - base)
    axis = (tip - base) / np.linalg.norm(tip - base)
    side = np.cross(axis, centre - light)
    side /= np.linalg.norm(side, axis=-1, keepdims=True)
    pts = np.stack([centre, centre + shaft_radius_mm * side, centre - shaft_radius_mm * side], 1)
    return cast_shadow(light, pts, eye_radius_mm)
