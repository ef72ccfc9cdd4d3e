"""A needle only just inside the microscope's view is inserted until enough of it shows to steer by.

Traced on seed 5 (`eyels autorun --seed 5 --perception yolo`, the dashboard's `--seed 5`): the
needle starts with its tip 0.8 px inside the window's rim, a stub of shaft seen end-on, a half-disc
some 25 px across. The line fitted to it read 65-115° off the needle's (65° with the renderer's
own masks), the trocar estimated from such lines lay beside the tip, and horizontal alignment,
turning by that heading, took the tip out of view within 4 steps: perception lost, the needle
retracted, the approach over (with every image perception; the oracle, whose line is the true one,
lands). Insertion needs no heading: it moves the tip along the needle's own axis, away from the
trocar outside the window, so into the view. So while the needle reaches less than a shaft's width
inside the rim (:attr:`Features.needle_entering`), and until it has once reached farther in, the
needle is inserted by Δ_R instead of being steered, for at most :data:`MAX_ENTRY_MM`. It sits
inside the retina guard, which judges those insertions like any other. Perception does its part:
while no trocar estimate orients the needle, its end on the rim is its back (the stub's line had it
backwards, and the last frame's direction kept it so as the shaft came in), and a stub's lines are
not given to the trocar estimate (app.perception.pipeline).
"""

from __future__ import annotations

from app.control.base import Controller, Decision, Filter
from app.control.config import ControllerConfig
from app.perception.features import Features
from app.sim.state import NeedleCommand

# Insertion spent on bringing the needle into view before the controller steers regardless: a tip
# that comes no farther in by then does not head into the view (seed 5's tip: ~34 px per mm).
MAX_ENTRY_MM = 2.0


class RimEntry(Filter):
    """Inserts a needle that is only a stub at the window's rim; passes every other frame on."""

    part = "rim_entry"

    def __init__(self, inner: Controller, config: ControllerConfig | None = None) -> None:
        super().__init__(inner)
        self.config = config or ControllerConfig()
        self.reset()

    def reset(self) -> None:
        self.inner.reset()
        self.entered = False  # the needle has reached clear of the rim (or the entry's insertion is spent)
        self.inserted_mm = 0.0

    def decide(self, f: Features) -> Decision:
        if self.entered or f.needle_rim_depth_px is None:
            return self.inner.decide(f)
        if not f.needle_entering or self.inserted_mm >= MAX_ENTRY_MM:
            self.entered = True
            return self.inner.decide(f)
        step_mm = self.config.step_r_mm
        self.inserted_mm += step_mm
        why = (f"The needle reaches only {f.needle_rim_depth_px:.0f} px inside the view's rim: too little of the shaft "
               f"shows to tell its heading, so inserting {step_mm:.3f} mm along its own axis to bring it into view "
               f"({self.inserted_mm:.2f} of at most {MAX_ENTRY_MM:.1f} mm).")
        return Decision("shadow_enabling", None, NeedleCommand(dr_mm=step_mm),
                        {"rim_depth_px": f.needle_rim_depth_px, "entry_inserted_mm": self.inserted_mm}, why)
