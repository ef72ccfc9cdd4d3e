"""Is the needle tip seen where it is? A tip that stops moving in the image while the needle is
inserted is not: something hides it, and the tip seen is where it went out of sight.

Traced on yolo seed 1241873584: the needle passed under a floating target, which hid its tip from
the microscope, while the target's shadow hid the tip's shadow. Both read ends stood still, 14 px
from the target and 17 px from its shadow, "almost there", and the needle was inserted 2.3 mm more
on that reading, to 0.011 mm above the retina. Insertion moves the tip in the image at a rate the
episode has already shown (px per mm), so a tip that moves far less than that has been lost.

Only a floating target is taken to hide the tip: it is the one object that can come between the
microscope and the tip, and that is where it was seen (limiting the check to it keeps every
episode with a retinal target as it was, so its effect was measured by rerunning the floating ones).
"""

from __future__ import annotations

from collections import deque

import numpy as np

from app.perception.features import Features
from app.sim.state import NeedleCommand

RATE_SAMPLES = 20  # the last pure insertions whose image motion gives the rate (px per mm)
MIN_SAMPLES = 3  # before that many, no rate: nothing is judged
MIN_EXPECTED_PX = 2.0  # insertions expected to move the tip less than this say nothing (noise)
STILL_SHARE = 0.3  # over the last insertions, less than this share of the expected motion: lost
HIDDEN_AFTER_MM = 0.4  # the insertion those last ones add up to
# Other commands moving the tip this much (at the rate), from where they took over, show it again.
# From there, not frame by frame: a guard retreat at 1/5 of the step moved the tip 3-5 px a frame,
# under the 10 px of one frame, so the hold never ended and the needle backed out of view (yolo
# seeds 708093468 and 613753789: 170 and 240 retreats, the tip 350 px back, reading it all along).
SEEN_MOVING_MM = 0.1


class TipMotion:
    """Follows the needle tip's image motion under pure insertions, frame by frame."""

    def __init__(self) -> None:
        self.reset()

    def reset(self) -> None:
        self.rates: deque[float] = deque(maxlen=RATE_SAMPLES)
        self.recent: deque[tuple[float, float]] = deque()  # (insertion mm, tip motion px), newest last
        self._tip: np.ndarray | None = None
        self._sent: NeedleCommand | None = None
        self._other_from: np.ndarray | None = None  # the tip where commands other than insertion took over

    def rate_px_per_mm(self) -> float | None:
        return float(np.median(self.rates)) if len(self.rates) >= MIN_SAMPLES else None

    def inserted_mm(self) -> float:
        return sum(dr for dr, _ in self.recent)

    def update(self, f: Features) -> None:
        """This frame's tip, against the tip before it and the command sent in between."""
        tip = None if f.needle_tip_px is None else np.asarray(f.needle_tip_px, float)
        cmd, last = self._sent, self._tip
        self._tip = tip
        if tip is None or last is None or cmd is None:
            return
        moved_px = float(np.hypot(*(tip - last)))
        rate = self.rate_px_per_mm()
        if cmd.dr_mm <= 0 or cmd.dh_deg or cmd.dv_deg:  # not a pure insertion: only a clear move counts
            if self._other_from is None:
                self._other_from = last
            if rate is not None and float(np.hypot(*(tip - self._other_from))) >= SEEN_MOVING_MM * rate:
                self.recent.clear()
            return
        self._other_from = None
        if rate is None or rate * cmd.dr_mm >= MIN_EXPECTED_PX:
            if rate is None or moved_px >= STILL_SHARE * rate * cmd.dr_mm:
                self.rates.append(moved_px / cmd.dr_mm)
            self.recent.append((cmd.dr_mm, moved_px))
            while len(self.recent) > 1 and self.inserted_mm() - self.recent[0][0] >= HIDDEN_AFTER_MM:
                self.recent.popleft()

    def sent(self, cmd: NeedleCommand) -> None:
        self._sent = cmd

    def hidden(self, f: Features) -> bool:
        """Over the last ``HIDDEN_AFTER_MM`` of insertion the tip moved less than ``STILL_SHARE`` of
        what that insertion moves it, at a floating target."""
        rate, inserted = self.rate_px_per_mm(), self.inserted_mm()
        if f.target_type != "floating" or rate is None or inserted < HIDDEN_AFTER_MM:
            return False
        return sum(px for _, px in self.recent) < STILL_SHARE * rate * inserted
