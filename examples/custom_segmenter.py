"""Plug a segmenter of your own into the closed loop: image → your masks → features → controller.

    python examples/custom_segmenter.py --seed 3 --max-steps 400
"""

from __future__ import annotations

import argparse

import numpy as np

from app import Perceiver, Session
from app.eval.episode import scenario_for
from app.perception.classical import ClassicalSegmenter
from app.perception.segmentation import Focus, Segmentation


class MySegmenter:
    """The interface (app.perception.segmentation.Segmenter): ``name``, ``gap_excess_px`` and
    ``segment(image, truth, focus)`` → a :class:`Segmentation` with a (H, W) bool mask each for
    "needle" and "needle_shadow". Here the classical thresholds stand in for your model."""

    name = "my-segmenter"

    def __init__(self) -> None:
        self.model = ClassicalSegmenter()
        # How much longer than the truth your masks may read the tip–shadow gap near the retina (px):
        # calibrate yours with `eyels feat-eval`; the retina guard takes it off the gap.
        self.gap_excess_px = self.model.gap_excess_px
        self.frames = 0

    def segment(self, image: np.ndarray, truth=None, focus: Focus | None = None) -> Segmentation:
        self.frames += 1
        return self.model.segment(image)  # your model here: it sees the image only


p = argparse.ArgumentParser()
p.add_argument("--seed", type=int, default=3)
p.add_argument("--max-steps", type=int, default=400)
p.add_argument("--controller", default="eyels+")
a = p.parse_args()

seg = MySegmenter()
s = Session(scenario_for(a.seed), a.controller, perception=Perceiver(segmenter=seg), max_steps=a.max_steps)
outcome = s.run()
tip, target = s.state.needle_tip_mm, s.state.target_mm
print(f"{a.controller} on {seg.name}: {outcome} ({s.reason}) after {len(s.history)} steps, "
      f"{seg.frames} frames segmented, tip {np.linalg.norm(tip - target):.3f} mm from the target")
