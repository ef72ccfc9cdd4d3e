"""Which foreground object is in front where their silhouettes overlap (a painter's order)."""

from __future__ import annotations

from dataclasses import dataclass
from functools import cmp_to_key

import numpy as np

from app.geometry.camera import Camera


@dataclass
class Layer:
    """One foreground object: its silhouette (uint8 0/1), its camera depth at a pixel, its drawing."""

    name: str
    silhouette: np.ndarray
    bbox: tuple[int, int, int, int]  # x0, y0, x1, y1 (exclusive), clipped to the image
    depth_at: object  # callable (u, v) -> depth mm
    draw: object  # callable (img) -> None


def shaft_depth(camera: Camera, base_mm: np.ndarray, tip_mm: np.ndarray):
    """Depth of a shaft's axis at the point whose projection is nearest to a pixel."""
    a, b = (camera.project(p)[0] for p in (base_mm, tip_mm))

    def depth(u: float, v: float) -> float:
        ab = b - a
        t = float(np.clip(np.dot(np.array([u, v]) - a, ab) / max(np.dot(ab, ab), 1e-9), 0.0, 1.0))
        return float(camera.project(base_mm + t * (tip_mm - base_mm))[1])

    return depth


def bbox_of(poly_px: list[np.ndarray], width_px: int, height_px: int) -> tuple[int, int, int, int]:
    pts = np.concatenate([p for p in poly_px if len(p)]) if poly_px else np.zeros((0, 2))
    pts = pts[np.all(np.isfinite(pts), axis=1)]
    if len(pts) == 0:
        return (0, 0, 0, 0)
    x0, y0 = np.floor(pts.min(0)).astype(int) - 1
    x1, y1 = np.ceil(pts.max(0)).astype(int) + 2
    return (max(int(x0), 0), max(int(y0), 0), min(int(x1), width_px), min(int(y1), height_px))


def _overlap_pixel(a: Layer, b: Layer) -> tuple[float, float] | None:
    x0, y0 = max(a.bbox[0], b.bbox[0]), max(a.bbox[1], b.bbox[1])
    x1, y1 = min(a.bbox[2], b.bbox[2]), min(a.bbox[3], b.bbox[3])
    if x0 >= x1 or y0 >= y1:
        return None
    both = a.silhouette[y0:y1, x0:x1] & b.silhouette[y0:y1, x0:x1]
    ys, xs = np.nonzero(both)
    if len(xs) == 0:
        return None
    i = len(xs) // 2
    return float(xs[i] + x0), float(ys[i] + y0)


def far_to_near(layers: list[Layer]) -> list[Layer]:
    """Layers sorted so that each overlapping pair is drawn far one first."""

    def cmp(a: Layer, b: Layer) -> int:
        px = _overlap_pixel(a, b)
        if px is None:
            return 0
        return -1 if a.depth_at(*px) > b.depth_at(*px) else 1

    # Insertion by pairwise comparison (few layers; a stable order for non-overlapping ones).
    return sorted(layers, key=cmp_to_key(cmp))
