"""A frame's image-only work, begun on a helper thread while the segmentation model runs.

The microscope window's rim (:func:`app.perception.window.window_hull`) and the image at work scale
with the light probe's glow (:class:`app.perception.past_probe.WorkImage`) need no masks. The
model's inference releases Python's lock, so on a machine with a core to spare they are found
beside it: ~5 ms a frame off the YOLO segmenter's ~30. Results are the same as found in line.
"""

from __future__ import annotations

from concurrent.futures import Future, ThreadPoolExecutor

import numpy as np

from app.perception.past_probe import DEFAULT_GLARE, WorkImage
from app.perception.window import window_hull


def _work_image(image: np.ndarray) -> WorkImage:
    work = WorkImage.of(image)
    work.glow(DEFAULT_GLARE)  # the probe cut asks for it on every frame with a needle
    return work


class FrameViews:
    """``image``'s window hull and work image, being found on ``helper`` (in line without one)."""

    def __init__(self, image: np.ndarray, helper: ThreadPoolExecutor | None = None) -> None:
        self._hull: Future | None = None if helper is None else helper.submit(window_hull, image)
        self._work: Future | None = None if helper is None else helper.submit(_work_image, image)
        self._image = image

    def hull(self) -> np.ndarray | None:
        """The window's rim, (K, 2) float px, or None where all is black."""
        return window_hull(self._image) if self._hull is None else self._hull.result()

    def work(self) -> WorkImage:
        return WorkImage.of(self._image) if self._work is None else self._work.result()


def helper_thread() -> ThreadPoolExecutor:
    """The one helper thread a segmenter gives its frames' views to."""
    return ThreadPoolExecutor(max_workers=1, thread_name_prefix="eyels-frame-views")
