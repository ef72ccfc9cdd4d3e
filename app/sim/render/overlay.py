"""A frame with its ground truth drawn over it: mask outlines and tints, key points and labels."""

from __future__ import annotations

import cv2
import numpy as np

from app.sim.render.renderer import MASK_CLASSES, MicroscopeFrame

MASK_RGB = {
    "needle": (60, 200, 255),
    "needle_shadow": (255, 60, 200),
    "light_probe": (255, 255, 90),
    "target": (90, 255, 90),
    "target_shadow": (40, 120, 255),
}


def overlay(frame: MicroscopeFrame, alpha: float = 0.35) -> np.ndarray:
    """``(H, W, 3)`` uint8 RGB: masks tinted and outlined, visible key points as labelled crosses."""
    img = frame.image.copy()
    for name in MASK_CLASSES:
        m = frame.masks[name]
        if not m.any():
            continue
        colour = np.array(MASK_RGB[name], np.float32)
        img[m] = ((1 - alpha) * img[m] + alpha * colour).astype(np.uint8)
        contours, _ = cv2.findContours(m.astype(np.uint8), cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
        cv2.drawContours(img, contours, -1, MASK_RGB[name], 1, cv2.LINE_AA)
    for kp in frame.keypoints.values():
        if not kp.visible or not np.all(np.isfinite(kp.px)):
            continue
        u, v = (int(round(c)) for c in kp.px)
        cv2.drawMarker(img, (u, v), (255, 255, 255), cv2.MARKER_CROSS, 14, 1, cv2.LINE_AA)
        cv2.putText(img, kp.name, (u + 8, v - 6), cv2.FONT_HERSHEY_SIMPLEX, 0.45, (255, 255, 255), 1, cv2.LINE_AA)
    y = 22
    for name in MASK_CLASSES:
        cv2.putText(img, name, (10, y), cv2.FONT_HERSHEY_SIMPLEX, 0.55, MASK_RGB[name], 1, cv2.LINE_AA)
        y += 22
    return img
