"""What perception and the controller see, drawn with cv2 onto the microscope image.

Everything is in image pixels (u right, v down), straight from :class:`Features`, so the overlay
shows exactly what the controller was given, not the truth.
"""

from __future__ import annotations

from dataclasses import dataclass, fields

import cv2
import numpy as np

from app.perception.features import Features, Line2D, line_through

# RGB, chosen to stay readable on the orange fundus.
PALETTE = [(0, 200, 255), (255, 60, 200), (60, 255, 60), (255, 255, 0), (255, 120, 0), (160, 90, 255),
           (255, 255, 255), (0, 120, 255)]
C_NEEDLE, C_SHADOW, C_TARGET, C_LIGHT, C_ESP, C_TROCAR = (
    (0, 230, 255), (255, 60, 220), (60, 255, 60), (255, 255, 80), (255, 140, 0), (255, 255, 255))
MASK_ALPHA = 0.45


@dataclass
class OverlayToggles:
    """Which layers the operator wants; field names are the GUI's checkbox keys."""

    masks: bool = False
    lines: bool = True
    tips: bool = True
    trocar: bool = True
    light_target: bool = True
    p_esp: bool = True
    sigma: bool = True

    @staticmethod
    def names() -> list[str]:
        return [f.name for f in fields(OverlayToggles)]


def _pt(p: np.ndarray) -> tuple[int, int]:
    return int(round(float(p[0]))), int(round(float(p[1])))


def _finite(p: np.ndarray | None) -> bool:
    return p is not None and bool(np.all(np.isfinite(p)))


def _line(img: np.ndarray, line: Line2D, color, thickness: int) -> None:
    """The infinite line, clipped to the image."""
    h, w = img.shape[:2]
    reach = 2.0 * (h + w)
    a = line.point_px - reach * line.direction
    b = line.point_px + reach * line.direction
    ok, p, q = cv2.clipLine((0, 0, w, h), _pt(a), _pt(b))
    if ok:
        cv2.line(img, p, q, color, thickness, cv2.LINE_AA)


def expected_shadow_point_px(f: Features) -> np.ndarray | None:
    """p_esp: where the light→target line crosses the needle shadow's predicted trajectory."""
    if f.needle_shadow_line is None or not _finite(f.light_tip_px) or not _finite(f.target_px):
        return None
    light_target = line_through(f.light_tip_px, f.target_px)
    if light_target is None:
        return None
    p, _ = light_target.intersect(f.needle_shadow_line)
    return p


def draw_masks(img: np.ndarray, masks: dict[str, np.ndarray]) -> None:
    for i, (_, mask) in enumerate(sorted(masks.items())):
        m = np.asarray(mask, dtype=bool)
        if m.shape != img.shape[:2] or not m.any():
            continue
        color = np.array(PALETTE[i % len(PALETTE)], dtype=np.float32)
        img[m] = (img[m] * (1 - MASK_ALPHA) + color * MASK_ALPHA).astype(np.uint8)


def draw_overlays(
    image: np.ndarray,
    features: Features | None,
    toggles: OverlayToggles,
    masks: dict[str, np.ndarray] | None = None,
    sigma_app_px: float = 15.0,
    sigma_close_px: float = 100.0,
) -> np.ndarray:
    """A copy of ``image`` (H, W, 3) uint8 RGB with the chosen layers drawn on it."""
    img = np.ascontiguousarray(image, dtype=np.uint8).copy()
    if toggles.masks and masks:
        draw_masks(img, masks)
    if features is None:
        return img
    f = features
    th = max(1, img.shape[0] // 400)
    if toggles.lines:
        if f.needle_line is not None:
            _line(img, f.needle_line, C_NEEDLE, th)
        if f.needle_shadow_line is not None:
            _line(img, f.needle_shadow_line, C_SHADOW, th)
    if toggles.light_target and _finite(f.light_tip_px) and _finite(f.target_px):
        cv2.line(img, _pt(f.light_tip_px), _pt(f.target_px), C_LIGHT, th, cv2.LINE_AA)
        cv2.circle(img, _pt(f.light_tip_px), 4 * th, C_LIGHT, -1, cv2.LINE_AA)
    if toggles.sigma and _finite(f.target_px):
        cv2.circle(img, _pt(f.target_px), int(sigma_app_px), C_TARGET, th, cv2.LINE_AA)
        cv2.circle(img, _pt(f.target_px), int(sigma_close_px), C_TARGET, 1, cv2.LINE_AA)
        if _finite(f.target_shadow_px):
            cv2.circle(img, _pt(f.target_shadow_px), int(sigma_app_px), C_SHADOW, th, cv2.LINE_AA)
    if toggles.tips:
        cv2.drawMarker(img, _pt(f.target_px), C_TARGET, cv2.MARKER_CROSS, 14 * th, th)
        if _finite(f.target_shadow_px):
            cv2.drawMarker(img, _pt(f.target_shadow_px), C_SHADOW, cv2.MARKER_TILTED_CROSS, 12 * th, th)
        if _finite(f.needle_tip_px):
            cv2.circle(img, _pt(f.needle_tip_px), 5 * th, C_NEEDLE, th, cv2.LINE_AA)
        if _finite(f.needle_shadow_tip_px):
            cv2.circle(img, _pt(f.needle_shadow_tip_px), 5 * th, C_SHADOW, th, cv2.LINE_AA)
    if toggles.p_esp:
        esp = expected_shadow_point_px(f)
        if _finite(esp) and np.all(np.abs(esp) < 1e6):  # p_esp of near-parallel lines runs off far
            cv2.drawMarker(img, _pt(esp), C_ESP, cv2.MARKER_DIAMOND, 14 * th, th)
    if toggles.trocar and _finite(f.needle_trocar_px) and np.all(np.abs(f.needle_trocar_px) < 1e6):
        cv2.drawMarker(img, _pt(f.needle_trocar_px), C_TROCAR, cv2.MARKER_SQUARE, 16 * th, th)
    return img


def draw_hud(img: np.ndarray, lines: list[str]) -> np.ndarray:
    """``img`` with text lines at its bottom left (notifications open at the top), white on a dark
    outline (readable on any fundus)."""
    out = np.ascontiguousarray(img).copy()
    scale = max(0.5, out.shape[0] / 1000.0)
    th = max(1, round(2 * scale))
    y = out.shape[0] - round((36 * (len(lines) - 1) + 20) * scale)
    for line in lines:
        org = (round(14 * scale), y)
        cv2.putText(out, line, org, cv2.FONT_HERSHEY_SIMPLEX, scale, (0, 0, 0), th + 3, cv2.LINE_AA)
        cv2.putText(out, line, org, cv2.FONT_HERSHEY_SIMPLEX, scale, (255, 255, 255), th, cv2.LINE_AA)
        y += round(36 * scale)
    return out


def gap_px(f: Features | None) -> float | None:
    """The needle tip to its shadow's tip in the image (px), when both are seen."""
    if f is None or not _finite(f.needle_tip_px) or not _finite(f.needle_shadow_tip_px):
        return None
    return float(np.hypot(*(np.asarray(f.needle_tip_px) - np.asarray(f.needle_shadow_tip_px))))
