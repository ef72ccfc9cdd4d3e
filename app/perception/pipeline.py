"""Perception from images: a microscope image and the operator's marks in, :class:`Features` out.

The trocar estimate lives here because it needs the history of needle lines; the controller
receives it inside :class:`Features` like any other image measurement. Nothing here renders or
reads the simulator: the session gives the camera's image (:mod:`app.eval.perceive`).
"""

from __future__ import annotations

from collections.abc import Iterable

import numpy as np

from app.perception.features import Features, Line2D
from app.perception.marks import Marks
from app.perception.segmentation import Segmenter
from app.perception.trocar import TrocarEstimator

# The image kind that segments with the frame's true masks (the ceiling of any segmentation model).
MASKS_KIND = "oracle-masks"
IMAGE_PERCEPTIONS = ("classical", "yolo", MASKS_KIND)


def with_trocar(trocar: TrocarEstimator, features: Features, line: Line2D | None) -> Features:
    """``features`` with the trocar estimate, after ``line`` (the frame's needle line) is added to it."""
    # A stub at the window's rim gives no line to locate the trocar by (Features.needle_entering):
    # its lines all cross by the stub itself, and the estimate would stay there.
    if line is not None and features.needle_line is not None and not features.needle_entering:
        trocar.add(line)
    return features.with_trocar(trocar.estimate_px)


class Perceiver:
    """Segments each image (``classical``, ``yolo``, ``oracle-masks``, or your own ``segmenter``:
    :class:`app.perception.segmentation.Segmenter`), turns the masks and the operator's marks into
    features and smooths them over frames. ``weights`` picks the YOLO model (default: the shipped
    one; without any, classical is used); ``off`` names corrective stages to leave out
    (:data:`app.perception.stages.STAGES`; default: those in $EYELS_PERCEPTION_OFF, else none)."""

    needs_image = True

    def __init__(self, kind: str = "classical", weights: str | None = None,
                 segmenter: Segmenter | None = None, off: Iterable[str] | str | None = None) -> None:
        if segmenter is None and kind not in IMAGE_PERCEPTIONS:
            raise ValueError(f"perception: unknown image kind {kind!r} (allowed: {', '.join(IMAGE_PERCEPTIONS)})")
        from app.perception.image_pipeline import ImagePerception

        self.kind = kind if segmenter is None else segmenter.name
        self.trocar = TrocarEstimator()
        self.image = ImagePerception(kind, weights, segmenter=segmenter, off=off)

    def reset(self) -> None:
        self.trocar.reset()
        self.image.reset()

    def perceive(self, image: np.ndarray, marks: Marks, masks: dict[str, np.ndarray] | None = None) -> Features:
        """``image``: (H, W, 3) uint8 RGB; ``masks``: the frame's true masks, for ``oracle-masks``."""
        f = self.image.perceive(image, marks, self.trocar.estimate_px, masks)
        return with_trocar(self.trocar, f, self.image.free_needle_line)
