"""A floating target's shadow read as the needle's: the gap cannot close faster than insertion closes it.

Traced on yolo seed 1380032418: over 25 insertions of 0.167 mm the tip–shadow gap read within a
few px of the truth, closing 10 → 5 px an insertion. One insertion later it read 3 px (the truth
38): the target's shadow lay beside the needle shadow's end, their blurred edges met with no paler
neck for :mod:`app.perception.target_shadow` to split at, and YOLO's mask took both in, its end
near the needle tip. The safety rule retreated, the next frame read true again, and so on, until
the widened hand-off took such a frame 1.2 mm above the target (the same on 651105937).

So at a floating target a gap read more than :data:`COLLAPSE_PX` nearer than the last one believed,
less what the insertions since close at the rate this episode has shown, the needle tip read where
it was (:data:`TIP_STEADY_PX`), is not believed: for at most :data:`MAX_FRAMES` frames the shadow
tip is put on the light ray through the tip (where the tip's shadow lies) at the gap those
insertions leave, and the controller and the retina guard both go by it. The rate is the median of
the last insertions': the gap closes more slowly as the tip comes down (10 → 5 px an insertion
above), so the past rate closes the gap it predicts at least as fast as the needle does, and the
guard's floor comes no later. A reading back within
:data:`BACK_PX` of the prediction (or farther) is believed again. A retinal target is its own
shadow, on the retina: no shadow of its own can join the needle's, and nothing changes there.
"""

from __future__ import annotations

from collections import deque
from dataclasses import replace

import numpy as np

from app.control.base import Controller, Decision, Filter
from app.control.gap import read_gap
from app.perception.features import Features, Line2D
from app.sim.state import NeedleCommand

RATE_SAMPLES = 10  # the last pure insertions between two believed readings that give the rate
MIN_SAMPLES = 3  # before that many, no rate: every reading is believed
COLLAPSE_PX = 15.0  # nearer than predicted by more than this: not believed (σ_app; read noise ≤ ~10 px)
# While the gap is predicted, a reading within this of the prediction (or farther) is believed again.
# Tighter than the collapse: a joined mask's end stands still by the tip while the prediction closes
# in on it faster than the needle does (yolo seed 651105937: read 18 px, predicted 31, the truth 42).
BACK_PX = 5.0
MAX_FRAMES = 8  # frames in a row the gap is predicted before the reading is believed again
# Only with the needle tip read within this of the last frame's is a collapse the shadow's: one
# insertion moves it 3-4 px near the target. A tip read on the floating target itself jumps farther,
# and the gap with it (yolo seed 1190382222: 26 px under a 0.2° turn, the gap 148 → 117 px).
TIP_STEADY_PX = 10.0


def _pure_insertion_or_none(cmd: NeedleCommand) -> bool:
    """Whether a command moves the needle along its axis inward or not at all (the rate's samples)."""
    return cmd.dr_mm >= 0.0 and not (cmd.dh_deg or cmd.dv_deg)


class JoinedShadow(Filter):
    """Passes each frame on, with the shadow tip predicted where the gap read collapsed."""

    part = "joined_shadow"

    def __init__(self, inner: Controller) -> None:
        super().__init__(inner)
        self.reset()

    def reset(self) -> None:
        self.inner.reset()
        self._rates: deque[float] = deque(maxlen=RATE_SAMPLES)
        self._gap_px: float | None = None  # the last gap believed (read, or predicted)
        self._direction: np.ndarray | None = None  # the shadow line's direction when last read
        self._tip_px: np.ndarray | None = None  # the needle tip read in the last frame
        self._inserted_mm = 0.0  # insertion sent since the last frame
        self._pure = True  # ... and nothing but insertion
        self.predicted_frames = 0  # frames in a row with the gap predicted

    def rate_px_per_mm(self) -> float | None:
        return float(np.median(self._rates)) if len(self._rates) >= MIN_SAMPLES else None

    def notify_sent(self, cmd: NeedleCommand) -> None:
        """A command sent in place of this controller's (the watchdog's retreat) moved the needle too."""
        self._inserted_mm += max(cmd.dr_mm, 0.0)
        self._pure = self._pure and _pure_insertion_or_none(cmd)
        self.inner.notify_sent(cmd)

    def sent_instead(self, cmd: NeedleCommand) -> None:
        """The retina shield sent ``cmd`` in place of this frame's command."""
        self._inserted_mm, self._pure = max(cmd.dr_mm, 0.0), _pure_insertion_or_none(cmd)
        self.inner.sent_instead(cmd)

    def decide(self, f: Features) -> Decision:
        seen, note = self._judged(f, self._inserted_mm, self._pure)
        d = self.inner.decide(seen)
        self._inserted_mm, self._pure = max(d.command.dr_mm, 0.0), _pure_insertion_or_none(d.command)
        if note is None:
            return d
        text, numbers = note
        return replace(d, explanation=f"{text} {d.explanation}", numbers={**d.numbers, **numbers})

    def _judged(self, f: Features, inserted_mm: float, pure: bool) -> tuple[Features, tuple[str, dict] | None]:
        """The frame as the controller should see it, and why it was changed (None when it was not)."""
        reading = read_gap(f) if f.target_type == "floating" else None
        last_tip, self._tip_px = self._tip_px, None if f.needle_tip_px is None else np.asarray(f.needle_tip_px, float)
        if reading is None:  # no gap to judge: what comes next is judged afresh
            self._gap_px, self.predicted_frames = None, 0
            return f, None
        rate = self.rate_px_per_mm()
        steady = last_tip is not None and float(np.hypot(*(self._tip_px - last_tip))) <= TIP_STEADY_PX
        if self._gap_px is not None and self._direction is not None and rate is not None and steady:
            expected_px = self._gap_px - rate * inserted_mm
            tolerance_px = BACK_PX if self.predicted_frames else COLLAPSE_PX
            if reading.gap_px < expected_px - tolerance_px and self.predicted_frames < MAX_FRAMES:
                self.predicted_frames += 1
                self._gap_px = expected_px
                why = (f"The needle shadow's end read {reading.gap_px:.0f} px from the tip, {expected_px - reading.gap_px:.0f} "
                       f"px nearer than the {inserted_mm:.2f} mm inserted since can bring it ({rate:.0f} px/mm): "
                       "the floating target's shadow taken in with the needle's. Going by the gap those insertions "
                       f"leave, {expected_px:.0f} px (frame {self.predicted_frames} of at most {MAX_FRAMES}).")
                return self._at_gap(f, expected_px), (why, {"joined_read_gap_px": reading.gap_px,
                                                            "joined_expected_gap_px": expected_px})
        if self._gap_px is not None and self.predicted_frames == 0 and pure and inserted_mm > 0.0 and steady:
            self._rates.append((self._gap_px - reading.gap_px) / inserted_mm)
        self._gap_px, self.predicted_frames = reading.gap_px, 0
        self._direction = f.needle_shadow_line.direction if f.needle_shadow_line is not None else None
        return f, None

    def _at_gap(self, f: Features, gap_px: float) -> Features:
        """``f`` with the shadow tip on the light ray through the needle tip, ``gap_px`` beyond it."""
        tip = np.asarray(f.needle_tip_px, float)
        ray = tip - np.asarray(f.light_tip_px, float)
        length = float(np.hypot(*ray))
        # The light over the tip: the ray has no direction, the shadow's line when last read does.
        ahead = ray / length if length >= 1e-6 else self._direction
        shadow_tip = tip + max(gap_px, 0.0) * ahead
        return replace(f, needle_shadow_tip_px=shadow_tip, needle_shadow_line=Line2D(shadow_tip, self._direction),
                       needle_shadow_maybe_hidden=False)
