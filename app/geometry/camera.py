"""The microscope camera above the eye, looking down −z.

Camera frame follows OpenCV: x right, y down, z forward. World +x is image right and world +y is
image up, so the world→camera rotation is diag(1, −1, −1).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np


@dataclass(frozen=True)
class Camera:
    """A pinhole (or orthographic) camera.

    Attributes:
        K: ``(3, 3)`` intrinsics in px.
        T_camera_world: ``(4, 4)`` world→camera transform (p_cam = R p_world + t).
        width_px, height_px: image size.
        orthographic: project along −z with ``ortho_px_per_mm`` instead of perspective.
    """

    K: np.ndarray
    T_camera_world: np.ndarray
    width_px: int
    height_px: int
    orthographic: bool = False
    ortho_px_per_mm: float = 0.0

    @cached_property
    def centre_world_mm(self) -> np.ndarray:
        """Optical centre ``(3,)`` in world mm (cached: the camera never moves)."""
        R, t = self.T_camera_world[:3, :3], self.T_camera_world[:3, 3]
        return -R.T @ t

    def to_camera(self, points_mm: np.ndarray) -> np.ndarray:
        R, t = self.T_camera_world[:3, :3], self.T_camera_world[:3, 3]
        return np.asarray(points_mm, dtype=float) @ R.T + t

    def project(self, points_mm: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Pixels ``(..., 2)`` (u right, v down) and depth ``(...)`` mm of world points."""
        pc = self.to_camera(points_mm)
        fx, fy, cx, cy = self.K[0, 0], self.K[1, 1], self.K[0, 2], self.K[1, 2]
        if self.orthographic:
            s = self.ortho_px_per_mm
            uv = np.stack([cx + s * pc[..., 0], cy + s * pc[..., 1]], axis=-1)
        else:
            z = pc[..., 2]
            if (z != 0).all():  # the common case; np.errstate costs more than the projection
                uv = np.stack([cx + fx * pc[..., 0] / z, cy + fy * pc[..., 1] / z], axis=-1)
            else:
                with np.errstate(invalid="ignore", divide="ignore"):
                    uv = np.stack([cx + fx * pc[..., 0] / z, cy + fy * pc[..., 1] / z], axis=-1)
        return uv, pc[..., 2]

    def pixel_to_ray(self, uv_px: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """World ray ``(origin (..., 3), unit direction (..., 3))`` through pixels ``(..., 2)``.

        For the orthographic camera the origins lie on the camera plane and all directions are −z.
        """
        uv = np.asarray(uv_px, dtype=float)
        fx, fy, cx, cy = self.K[0, 0], self.K[1, 1], self.K[0, 2], self.K[1, 2]
        R, t = self.T_camera_world[:3, :3], self.T_camera_world[:3, 3]
        if self.orthographic:
            s = self.ortho_px_per_mm
            pc = np.stack([(uv[..., 0] - cx) / s, (uv[..., 1] - cy) / s, np.zeros(uv.shape[:-1])], -1)
            origins = (pc - t) @ R
            dirs = np.broadcast_to(R.T @ np.array([0.0, 0.0, 1.0]), origins.shape).copy()
            return origins, dirs
        dc = np.stack([(uv[..., 0] - cx) / fx, (uv[..., 1] - cy) / fy, np.ones(uv.shape[:-1])], -1)
        dirs = dc @ R
        dirs /= np.linalg.norm(dirs, axis=-1, keepdims=True)
        return np.broadcast_to(self.centre_world_mm, dirs.shape).copy(), dirs

    def in_image(self, uv_px: np.ndarray) -> np.ndarray:
        uv = np.asarray(uv_px, dtype=float)
        return (
            (uv[..., 0] >= 0)
            & (uv[..., 0] < self.width_px)
            & (uv[..., 1] >= 0)
            & (uv[..., 1] < self.height_px)
        )


def make_camera(
    height_mm: float,
    focal_px: float,
    width_px: int = 1024,
    height_px: int = 1024,
    orthographic: bool = False,
    ortho_px_per_mm: float = 0.0,
) -> Camera:
    """A camera on the +z axis at ``height_mm`` looking straight down at the eye centre."""
    R = np.diag([1.0, -1.0, -1.0])
    centre = np.array([0.0, 0.0, height_mm])
    T = np.eye(4)
    T[:3, :3] = R
    T[:3, 3] = -R @ centre
    K = np.array([[focal_px, 0.0, width_px / 2], [0.0, focal_px, height_px / 2], [0.0, 0.0, 1.0]])
    return Camera(K, T, width_px, height_px, orthographic, ortho_px_per_mm)


def visible_through_limbus(
    camera: Camera,
    points_mm: np.ndarray,
    limbus_z_mm: float,
    limbus_radius_mm: float,
    uv_px: np.ndarray | None = None,
) -> np.ndarray:
    """Whether points inside the eye are seen through the limbus window and inside the image.

    A point is seen when it lies below the limbus plane and its line of sight crosses that plane
    inside the limbus circle (the rest of the globe is opaque sclera). ``uv_px``: the points'
    projection, when the caller has it already.
    """
    p = np.asarray(points_mm, dtype=float)
    if camera.orthographic:
        crossing = p[..., :2]
    else:
        c = camera.centre_world_mm
        dz = p[..., 2] - c[2]
        if (dz != 0).all():
            s = (limbus_z_mm - c[2]) / dz
        else:
            with np.errstate(invalid="ignore", divide="ignore"):
                s = (limbus_z_mm - c[2]) / dz
        crossing = c[:2] + s[..., None] * (p[..., :2] - c[:2])
    inside = np.sum(crossing**2, axis=-1) <= limbus_radius_mm**2
    uv = camera.project(p)[0] if uv_px is None else uv_px
    return inside & (p[..., 2] < limbus_z_mm) & camera.in_image(uv)
