"""Square crops of a frame around the needle tip and the light ray beyond it (pure functions).

The tip's shadow lies on the light ray from the light tip through the needle tip, beyond the needle
tip (light, tip and shadow tip are collinear in the image). A crop that holds the tip and that
stretch of the ray holds both features the controller steers by. The same placement serves the
training crops (``eyels dataset --crop``, jittered) and the segmenter's fine pass (deterministic).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import cv2
import numpy as np

TIP_MARGIN_PX = 6.0  # a training crop keeps the tip at least this far inside its edge
FINE_TIP_MARGIN_PX = 40.0  # the fine pass keeps the tip this far inside: room for the tip's end cap
SHAFT_BEHIND_PX = 96.0  # needle shaft the fine crop keeps behind the tip (its line is fitted on it)
SHADOW_PAST_PX = 24.0  # room kept beyond a known shadow tip (its end cap)


@dataclass(frozen=True)
class CropBox:
    """``size_px`` square with top-left corner (``x0_px``, ``y0_px``), inside the frame."""

    x0_px: int
    y0_px: int
    size_px: int

    @property
    def slices(self) -> tuple[slice, slice]:
        return slice(self.y0_px, self.y0_px + self.size_px), slice(self.x0_px, self.x0_px + self.size_px)

    def contains(self, p_px: np.ndarray, margin_px: float = 0.0) -> bool:
        p = np.asarray(p_px, float) - [self.x0_px, self.y0_px]
        return bool(np.all(p >= margin_px) and np.all(p <= self.size_px - 1 - margin_px))

    def as_list(self) -> list[int]:
        """``[x0, y0, x1, y1]`` px, x1/y1 exclusive (the manifest's form)."""
        return [self.x0_px, self.y0_px, self.x0_px + self.size_px, self.y0_px + self.size_px]


def _unit(v: np.ndarray) -> np.ndarray | None:
    n = float(np.linalg.norm(v))
    return None if n < 1e-9 else np.asarray(v, float) / n


def box_at(center_px: np.ndarray, size_px: int, frame_hw: tuple[int, int]) -> CropBox:
    """The ``size_px`` square centred as near ``center_px`` as the frame allows."""
    h, w = frame_hw
    if size_px > min(h, w):
        raise ValueError(f"crop: {size_px} px does not fit a {w}x{h} frame")
    x0 = int(np.clip(round(float(center_px[0]) - size_px / 2), 0, w - size_px))
    y0 = int(np.clip(round(float(center_px[1]) - size_px / 2), 0, h - size_px))
    return CropBox(x0, y0, size_px)


def _keep_tip_inside(center: np.ndarray, tip: np.ndarray, size_px: int, margin_px: float) -> np.ndarray:
    """``center`` moved (per axis) the least so that the square round it holds ``tip`` ``margin_px`` in."""
    half = size_px / 2 - margin_px - 1.0  # 1 px for the rounding to whole pixels
    return np.clip(center, tip - half, tip + half)


def ray_beyond(tip_px: np.ndarray, light_px: np.ndarray | None) -> np.ndarray | None:
    """Unit image direction of the light ray past the needle tip (None: light unknown or on the tip)."""
    return None if light_px is None else _unit(np.asarray(tip_px, float) - np.asarray(light_px, float))


def training_crop_box(tip_px: np.ndarray, light_px: np.ndarray | None, shadow_px: np.ndarray | None,
                      frame_hw: tuple[int, int], size_px: int, rng: np.random.Generator) -> CropBox:
    """A jittered training crop: centred near a random point of the stretch from the needle tip to
    its shadow tip along the light ray, then shifted at random by up to half the crop each way, so
    the tip lands anywhere in it (near its edge too) but always ``TIP_MARGIN_PX`` inside."""
    tip = np.asarray(tip_px, float)
    ray = ray_beyond(tip, light_px)
    reach = 0.0
    if ray is not None and shadow_px is not None:
        reach = float(np.clip(np.dot(np.asarray(shadow_px, float) - tip, ray), 0.0, 0.75 * size_px))
    anchor = tip if ray is None else tip + ray * reach * rng.uniform(0.0, 1.0)
    center = anchor + rng.uniform(-0.5, 0.5, 2) * (size_px - 2 * TIP_MARGIN_PX)
    center = _keep_tip_inside(center, tip, size_px, TIP_MARGIN_PX)
    return box_at(center, size_px, frame_hw)


def fine_crop_box(tip_px: np.ndarray, light_px: np.ndarray | None, frame_hw: tuple[int, int], size_px: int,
                  shadow_px: np.ndarray | None = None, needle_dir: np.ndarray | None = None) -> CropBox:
    """The fine pass's crop: the smallest box round the tip, the ray beyond it (to ``shadow_px``
    plus its cap when the shadow tip is known, else as far as the crop reaches) and
    ``SHAFT_BEHIND_PX`` of shaft behind the tip (``needle_dir``: the needle's direction, towards its
    tip), centred; the tip kept ``FINE_TIP_MARGIN_PX`` inside."""
    tip = np.asarray(tip_px, float)
    pts = [tip]
    ray = ray_beyond(tip, light_px)
    room = size_px - 2 * FINE_TIP_MARGIN_PX
    if ray is not None:
        far = room
        if shadow_px is not None:
            far = float(np.clip(np.dot(np.asarray(shadow_px, float) - tip, ray) + SHADOW_PAST_PX, SHADOW_PAST_PX, room))
        pts.append(tip + ray * far)
    d = None if needle_dir is None else _unit(np.asarray(needle_dir, float))
    if d is not None:
        pts.append(tip - d * SHAFT_BEHIND_PX)
    p = np.stack(pts)
    center = 0.5 * (p.min(axis=0) + p.max(axis=0))
    return box_at(_keep_tip_inside(center, tip, size_px, FINE_TIP_MARGIN_PX), size_px, frame_hw)


def holds_as_much(box: CropBox, placed: CropBox, tip_px: np.ndarray, needle_dir: np.ndarray | None,
                  shadow_tip_px: np.ndarray | None) -> bool:
    """Whether ``box`` holds each of what :func:`fine_crop_box` placed ``placed`` on and ``placed``
    holds: the needle tip (``FINE_TIP_MARGIN_PX`` in), the shaft ``SHAFT_BEHIND_PX`` behind it and the
    shadow tip (``SHADOW_PAST_PX`` in); a pass made on ``box`` may then stand for one on ``placed``."""
    tip = np.asarray(tip_px, float)
    wanted = [(tip, FINE_TIP_MARGIN_PX)]
    d = None if needle_dir is None else _unit(np.asarray(needle_dir, float))
    if d is not None:
        wanted.append((tip - d * SHAFT_BEHIND_PX, 0.0))
    if shadow_tip_px is not None:
        wanted.append((shadow_tip_px, SHADOW_PAST_PX))
    return all(box.contains(p, m) or not placed.contains(p, m) for p, m in wanted)


def crop(image: np.ndarray, box: CropBox) -> np.ndarray:
    return image[box.slices]


def paste(full: np.ndarray, part: np.ndarray, box: CropBox) -> np.ndarray:
    """``full`` with the box's pixels replaced by ``part`` (a copy; ``full`` is not changed)."""
    if part.shape[:2] != (box.size_px, box.size_px):
        raise ValueError(f"paste: part is {part.shape[:2]}, the box {box.size_px} px square")
    out = full.copy()
    out[box.slices] = part
    return out


def downscale(image: np.ndarray, width_px: int | None) -> np.ndarray:
    """``image`` resized to ``width_px`` wide (aspect kept) with INTER_AREA: the one way both the
    training images and the YOLO segmenter's inputs are made from full-resolution frames."""
    h, w = image.shape[:2]
    if width_px is None or width_px == w:
        return image
    return cv2.resize(image, (width_px, max(32, round(h * width_px / w))), interpolation=cv2.INTER_AREA)


def _upscale_span(nonzero: np.ndarray, src_px: int, dst_px: int) -> tuple[int, int, int, int] | None:
    """The source span [s0, s1) and its destination [d0, d1) that an INTER_LINEAR upscale of
    ``src_px`` to ``dst_px`` needs for the source cells ``nonzero`` (sorted indices) to reach every
    destination pixel they touch: the span is widened by 2 zero cells each side and its ends put on
    a whole period of the two grids (so that each destination pixel keeps its source weights), or
    the frame's border. None where a period is too long to gain anything."""
    g = math.gcd(src_px, dst_px)
    period_src, period_dst = src_px // g, dst_px // g
    if 4 * period_src > src_px:
        return None
    s0 = max(0, (int(nonzero[0]) - 2) // period_src * period_src)
    s1 = min(src_px, -(-(int(nonzero[-1]) + 3) // period_src) * period_src)
    return s0, s1, s0 // period_src * period_dst, min(dst_px, s1 // period_src * period_dst)


def upscaled_above(soft: np.ndarray, out_hw: tuple[int, int], level: float = 0.5) -> np.ndarray:
    """(H, W) bool: ``cv2.resize(soft, (W, H), INTER_LINEAR) > level`` (``level`` ≥ 0), bit for bit,
    resized only over the box of ``soft``'s nonzero cells: an instance mask is zero outside its box,
    and a whole frame's float upscale costs ~1.5 ms an instance."""
    h, w = out_hw
    out = np.zeros((h, w), bool)
    rows, cols = np.flatnonzero(soft.any(axis=1)), np.flatnonzero(soft.any(axis=0))
    if rows.size == 0:
        return out
    ys, xs = _upscale_span(rows, soft.shape[0], h), _upscale_span(cols, soft.shape[1], w)
    if ys is None or xs is None:
        return cv2.resize(soft, (w, h), interpolation=cv2.INTER_LINEAR) > level
    (r0, r1, y0, y1), (c0, c1, x0, x1) = ys, xs
    out[y0:y1, x0:x1] = cv2.resize(soft[r0:r1, c0:c1], (x1 - x0, y1 - y0), interpolation=cv2.INTER_LINEAR) > level
    return out
