"""One-point twins of the broadcasting geometry, in plain Python floats.

Every control step of a benchmark episode shadows, projects and tests a handful of single points;
numpy's per-call overhead (microseconds) dwarfs the arithmetic there. These functions repeat the
numpy formulas operation for operation, in the same order, so they give the same float64 results
(``tests/geometry/test_scalar.py`` checks them against :mod:`app.geometry.shadow` and
:mod:`app.geometry.camera` on random inputs). Points are ``(x, y, z)`` tuples in mm.
"""

from __future__ import annotations

import math

from app.geometry.camera import Camera

Vec3 = tuple[float, float, float]


def cast_shadow_xyz(light_mm: Vec3, p_mm: Vec3, radius_mm: float) -> Vec3:
    """:func:`app.geometry.shadow.cast_shadow` for one point: the far hit of light → p with the sphere."""
    lx, ly, lz = light_mm
    dx, dy, dz = p_mm[0] - lx, p_mm[1] - ly, p_mm[2] - lz
    n = math.sqrt(dx * dx + dy * dy + dz * dz)
    ux, uy, uz = dx / n, dy / n, dz / n
    b = lx * ux + ly * uy + lz * uz
    c = (lx * lx + ly * ly + lz * lz) - radius_mm**2
    t = -b + math.sqrt(b * b - c)  # from inside the eye the discriminant is never negative
    return (lx + t * ux, ly + t * uy, lz + t * uz)


def camera_constants(camera: Camera) -> tuple[float, ...]:
    """``R`` (row-major), ``t``, ``fx, fy, cx, cy``, the optical centre, as floats (cached per camera)."""
    cached = camera.__dict__.get("_scalar_constants")
    if cached is None:
        R, t, K = camera.T_camera_world[:3, :3], camera.T_camera_world[:3, 3], camera.K
        cached = (*map(float, R.ravel()), *map(float, t), float(K[0, 0]), float(K[1, 1]), float(K[0, 2]),
                  float(K[1, 2]), *map(float, camera.centre_world_mm))
        camera.__dict__["_scalar_constants"] = cached  # frozen dataclass: cache beside the fields
    return cached


def project_xyz(camera: Camera, p_mm: Vec3) -> tuple[float, float]:
    """:meth:`Camera.project` for one point: pixel ``(u, v)``."""
    r00, r01, r02, r10, r11, r12, r20, r21, r22, t0, t1, t2, fx, fy, cx, cy = camera_constants(camera)[:16]
    x, y, z = p_mm
    # p @ R.T + t, one row; with the camera's axis-aligned R every product is exact, as in numpy.
    px = x * r00 + y * r01 + z * r02 + t0
    py = x * r10 + y * r11 + z * r12 + t1
    if camera.orthographic:
        s = camera.ortho_px_per_mm
        return cx + s * px, cy + s * py
    pz = x * r20 + y * r21 + z * r22 + t2
    if pz == 0.0:
        return math.nan, math.nan
    return cx + fx * px / pz, cy + fy * py / pz


def visible_xyz(
    camera: Camera, p_mm: Vec3, uv_px: tuple[float, float], limbus_z_mm: float, limbus_radius_mm: float
) -> bool:
    """:func:`app.geometry.camera.visible_through_limbus` for one point and its projection."""
    x, y, z = p_mm
    if camera.orthographic:
        qx, qy = x, y
    else:
        c0, c1, c2 = camera_constants(camera)[16:]
        dz = z - c2
        if dz == 0.0:
            return False
        s = (limbus_z_mm - c2) / dz
        qx, qy = c0 + s * (x - c0), c1 + s * (y - c1)
    if not qx * qx + qy * qy <= limbus_radius_mm**2 or not z < limbus_z_mm:
        return False
    u, v = uv_px
    return 0 <= u < camera.width_px and 0 <= v < camera.height_px
