"""3D outlines of the scene's objects and of their shadows, ready to project and rasterise.

Shadows come from :mod:`app.geometry.shadow` (the far hit of light → point rays with the eye
sphere); nothing here is drawn as an offset copy.
"""

from __future__ import annotations

import numpy as np

from app.geometry.camera import Camera
from app.geometry.shadow import cast_shadow, shaft_shadow_outline

SHAFT_SAMPLES = 40
CIRCLE_SAMPLES = 24


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.maximum(np.linalg.norm(v, axis=-1, keepdims=True), 1e-12)


def view_dirs(camera: Camera, points_mm: np.ndarray) -> np.ndarray:
    """Unit directions from points toward the camera ``(..., 3)``."""
    if camera.orthographic:
        return np.broadcast_to(np.array([0.0, 0.0, 1.0]), np.shape(points_mm)).copy()
    return _unit(camera.centre_world_mm - points_mm)


def perpendicular_basis(axis: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Two unit vectors spanning the plane perpendicular to ``axis`` (3,)."""
    helper = np.array([0.0, 0.0, 1.0]) if abs(axis[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
    e1 = _unit(_cross3(axis, helper))
    return e1, _cross3(axis, e1)


def _cross3(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Cross product of two (3,) vectors (np.cross costs ~10x more on single vectors)."""
    return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]])


def circle(centre_mm: np.ndarray, normal: np.ndarray, radius_mm: float, n: int = CIRCLE_SAMPLES) -> np.ndarray:
    """``(n, 3)`` points of a circle in the plane perpendicular to ``normal``."""
    e1, e2 = perpendicular_basis(_unit(np.asarray(normal, float)))
    a = np.linspace(0.0, 2 * np.pi, n, endpoint=False)[:, None]
    return centre_mm + radius_mm * (np.cos(a) * e1 + np.sin(a) * e2)


def shaft_frame(camera: Camera, base_mm: np.ndarray, tip_mm: np.ndarray, n: int = SHAFT_SAMPLES):
    """Axis samples base → tip ``(n, 3)``, the silhouette side ``(n, 3)`` (⊥ axis and view ray) and
    the surface direction facing the camera ``(n, 3)``."""
    s = np.linspace(0.0, 1.0, n)[:, None]
    centre = base_mm + s * (tip_mm - base_mm)
    axis = _unit(tip_mm - base_mm)
    to_cam = view_dirs(camera, centre)
    side = _unit(np.cross(axis, to_cam))
    front = np.cross(side, axis)  # ⊥ axis, toward the camera
    return centre, side, front


def shaft_silhouette(camera: Camera, base_mm, tip_mm, radius_mm: float) -> tuple[np.ndarray, np.ndarray]:
    """Image polygon of a shaft's silhouette ``(2n, 2)`` px, and of its rounded end ``(m, 2)`` px.

    The shaft is a capsule (a cylinder ending in a half sphere at the tip), the shape that
    :func:`app.sim.observe.hidden_by_needle` tests, so that masks and key points agree.
    """
    centre, side, _ = shaft_frame(camera, base_mm, tip_mm)
    outline = np.concatenate([centre + radius_mm * side, (centre - radius_mm * side)[::-1]])
    return camera.project(outline)[0], sphere_outline(camera, np.asarray(tip_mm, float), radius_mm)


def _retina_only(points_mm: np.ndarray, limbus_z_mm: float) -> np.ndarray:
    """Which shadow points are usable: finite and on the retina (below the limbus plane)."""
    return np.all(np.isfinite(points_mm), axis=-1) & (points_mm[..., 2] < limbus_z_mm)


def shaft_shadow_polygons(camera: Camera, light_mm, base_mm, tip_mm, radius_mm: float,
                          eye_radius_mm: float, limbus_z_mm: float) -> list[np.ndarray]:
    """Image polygons (px) of a shaft's shadow on the retina: the swept outline and the cap's."""
    out = shaft_shadow_outline(light_mm, base_mm, tip_mm, radius_mm, eye_radius_mm, SHAFT_SAMPLES)
    keep = np.all(_retina_only(out, limbus_z_mm), axis=1)
    polys = []
    if keep.sum() >= 2:
        end = start = int(np.flatnonzero(keep)[-1])
        while start > 0 and keep[start - 1]:  # the contiguous run ending nearest the tip
            start -= 1
        idx = np.arange(start, end + 1)
        edge = np.concatenate([out[idx, 1], out[idx[::-1], 2]])
        polys.append(camera.project(edge)[0])
    cap = sphere_shadow(camera, light_mm, np.asarray(tip_mm, float), radius_mm, eye_radius_mm, limbus_z_mm)
    if cap is not None:
        polys.append(cap)
    return polys


def sphere_outline(camera: Camera, centre_mm: np.ndarray, radius_mm: float) -> np.ndarray:
    """Image outline ``(n, 2)`` of a sphere (its silhouette circle as seen from the camera)."""
    to_cam = view_dirs(camera, centre_mm[None])[0]
    if camera.orthographic:
        return camera.project(circle(centre_mm, to_cam, radius_mm))[0]
    D = float(np.linalg.norm(camera.centre_world_mm - centre_mm))
    offset, r = radius_mm**2 / D, radius_mm * np.sqrt(max(1.0 - (radius_mm / D) ** 2, 0.0))
    return camera.project(circle(centre_mm + offset * to_cam, to_cam, r))[0]


def sphere_shadow(camera: Camera, light_mm, centre_mm, radius_mm: float, eye_radius_mm: float,
                  limbus_z_mm: float) -> np.ndarray | None:
    """Image polygon of a floating sphere's shadow: its light-side silhouette circle, cast."""
    to_light = light_mm - centre_mm
    D = float(np.linalg.norm(to_light))
    if radius_mm >= D:
        return None
    u = to_light / D
    rim = circle(centre_mm + (radius_mm**2 / D) * u, u, radius_mm * np.sqrt(1 - (radius_mm / D) ** 2))
    pts = cast_shadow(light_mm, rim, eye_radius_mm)
    return camera.project(pts)[0] if _retina_only(pts, limbus_z_mm).all() else None


def retinal_disc(camera: Camera, centre_mm: np.ndarray, radius_mm: float, eye_radius_mm: float) -> np.ndarray:
    """Image polygon of a disc lying on the retina around ``centre_mm``."""
    pts = circle(centre_mm, centre_mm, radius_mm)
    pts = pts * (eye_radius_mm / np.linalg.norm(pts, axis=-1, keepdims=True))
    return camera.project(pts)[0]
