"""Which foreground object is in front where their silhouettes overlap (a painter's order)."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from functools import cmp_to_key

import numpy as np

from app.geometry.camera import Camera


@dataclass(frozen=True)
class Box:
    """A pixel rectangle [x0, x1) × [y0, y1), clipped to the image."""

    x0: int
    y0: int
    x1: int
    y1: int

    @property
    def width(self) -> int:
        return max(self.x1 - self.x0, 0)

    @property
    def height(self) -> int:
        return max(self.y1 - self.y0, 0)

    @property
    def empty(self) -> bool:
        return self.width == 0 or self.height == 0

    @property
    def slices(self) -> tuple[slice, slice]:
        return slice(self.y0, max(self.y1, self.y0)), slice(self.x0, max(self.x1, self.x0))

    def grown(self, px: int, width_px: int, height_px: int) -> Box:
        if self.empty:
            return self
        return Box(max(self.x0 - px, 0), max(self.y0 - px, 0), min(self.x1 + px, width_px), min(self.y1 + px, height_px))


@dataclass
class Layer:
    """One foreground object: its silhouette (uint8 0/1 inside ``bbox``), its camera depth at a
    pixel, and how to draw it."""

    name: str
    silhouette: np.ndarray
    bbox: Box
    depth_at: Callable[[float, float], float]
    draw: Callable[[np.ndarray], None]


def shaft_depth(camera: Camera, base_mm: np.ndarray, tip_mm: np.ndarray):
    """Depth of a shaft's axis at the point whose projection is nearest to a pixel."""
    a, b = (camera.project(p)[0] for p in (base_mm, tip_mm))

    def depth(u: float, v: float) -> float:
        ab = b - a
        t = float(np.clip(np.dot(np.array([u, v]) - a, ab) / max(np.dot(ab, ab), 1e-9), 0.0, 1.0))
        return float(camera.project(base_mm + t * (tip_mm - base_mm))[1])

    return depth


def bbox_of(poly_px: list[np.ndarray], width_px: int, height_px: int) -> Box:
    pts = np.concatenate([p for p in poly_px if len(p)]) if poly_px else np.zeros((0, 2))
    pts = pts[np.all(np.isfinite(pts), axis=1)]
    if len(pts) == 0:
        return Box(0, 0, 0, 0)
    lo = np.clip(np.floor(pts.min(0)) - 1, 0, [width_px, height_px]).astype(int)
    hi = np.clip(np.ceil(pts.max(0)) + 2, 0, [width_px, height_px]).astype(int)
    return Box(int(lo[0]), int(lo[1]), int(hi[0]), int(hi[1]))


def _overlap_pixel(a: Layer, b: Layer) -> tuple[float, float] | None:
    x0, y0 = max(a.bbox.x0, b.bbox.x0), max(a.bbox.y0, b.bbox.y0)
    x1, y1 = min(a.bbox.x1, b.bbox.x1), min(a.bbox.y1, b.bbox.y1)
    if x0 >= x1 or y0 >= y1:
        return None
    both = (a.silhouette[y0 - a.bbox.y0: y1 - a.bbox.y0, x0 - a.bbox.x0: x1 - a.bbox.x0]
            & b.silhouette[y0 - b.bbox.y0: y1 - b.bbox.y0, x0 - b.bbox.x0: x1 - b.bbox.x0])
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
