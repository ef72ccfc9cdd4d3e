"""A frame seen before, byte for byte, is not segmented again.

A needle held in a limit cycle (the paper's stuck cases) shows the same two or three frames over
and over; its segmentation is a pure function of the image, so the last few are kept and reused.
Only an identical image hits: nothing perceived changes, the closed loop just runs faster.
"""

from __future__ import annotations

import hashlib
from collections import OrderedDict
from collections.abc import Mapping
from dataclasses import replace

import numpy as np

from app.perception.segmentation import Focus, Segmentation, Segmenter

DEFAULT_SIZE = 4  # frames kept: a limit cycle of the step tuning runs through two
FINGERPRINT_STEP = 16  # px between the pixels a frame is looked up by


def fingerprint(image: np.ndarray) -> bytes:
    """A digest of the image's shape, type and every 16th pixel each way (~0.03 ms for a 1024-px
    frame, where all its bytes take ~3.4 ms): it finds the kept frame, a full comparison confirms it."""
    h = hashlib.blake2b(digest_size=16)
    h.update(repr((image.shape, image.dtype.str)).encode())
    h.update(np.ascontiguousarray(image[::FINGERPRINT_STEP, ::FINGERPRINT_STEP]).data)
    return h.digest()


def copied(seg: Segmentation) -> Segmentation:
    """A copy whose masks the caller may change without changing the kept one."""
    return replace(seg, masks={c: m.copy() for c, m in seg.masks.items()}, confidence=dict(seg.confidence))


class MemoSegmenter:
    """``segmenter`` with its last ``size`` segmentations kept by image; ``reused``: whether the
    last call was answered from them. Not for the oracle segmenter, which reads ``truth``."""

    def __init__(self, segmenter: Segmenter, size: int = DEFAULT_SIZE) -> None:
        if segmenter.name == "oracle":
            raise ValueError("memo: the oracle segmenter reads the truth masks, not only the image")
        if size < 1:
            raise ValueError(f"memo: size must be at least 1 (got {size})")
        self.inner, self.size = segmenter, size
        self.name = segmenter.name
        self.gap_excess_px = segmenter.gap_excess_px
        self.uses_focus = bool(getattr(segmenter, "two_stage", False))  # only a two-stage YOLO reads it
        self._kept: OrderedDict[bytes, tuple[np.ndarray, Segmentation]] = OrderedDict()  # image, its segmentation
        self.reused = False

    def segment(self, image: np.ndarray, truth: Mapping[str, np.ndarray] | None = None,
                focus: Focus | None = None) -> Segmentation:
        # The focus picks the fine pass's crop: the same image under another focus is segmented anew.
        key = fingerprint(image) + (focus.key() if focus is not None and self.uses_focus else b"")
        kept = self._kept.get(key)
        self.reused = kept is not None and np.array_equal(kept[0], image)
        if self.reused:
            seg = kept[1]
        else:
            seg = self.inner.segment(image, truth, focus)
            self._kept[key] = (image.copy(), seg)
            if len(self._kept) > self.size:
                self._kept.popitem(last=False)
        self._kept.move_to_end(key)
        return copied(seg)
