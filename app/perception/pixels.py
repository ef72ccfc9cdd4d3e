"""Per-pixel channel reductions of RGB images, done channel-wise with OpenCV.

numpy's ``image.max(axis=2)`` over an interleaved uint8 image is ~5x slower than splitting the
channels and taking OpenCV's element-wise max (the same values, bit for bit); the segmenters do it
on most frames.
"""

from __future__ import annotations

import cv2
import numpy as np


def max_channel(image: np.ndarray) -> np.ndarray:
    """(H, W) max over the channels of an (H, W, 3) image; a 2-D image is returned as it is."""
    if image.ndim == 2:
        return image
    r, g, b = cv2.split(image)
    return cv2.max(cv2.max(r, g), b)


def min_max_channel(image: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """``(r, g, b, min, max)`` of an (H, W, 3) image, each (H, W)."""
    r, g, b = cv2.split(image)
    return r, g, b, cv2.min(cv2.min(r, g), b), cv2.max(cv2.max(r, g), b)
