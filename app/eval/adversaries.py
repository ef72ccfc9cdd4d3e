"""Command sources that test the retina shield rather than steer well: they trust the image more
than a controller should, so whatever keeps the needle off the retina is the shield's doing."""

from __future__ import annotations

from app.control.base import Decision
from app.control.gap import read_gap
from app.perception.features import Features
from app.sim.state import NeedleCommand


class GapTrusting:
    """Descends (0.1 mm in, 0.1° down a frame) while the tip–shadow gap it is given reads over
    ``stop_px``, and hands off once it does not: a shadow end read too far from the tip leads it on."""

    name = "gap-trusting"

    def __init__(self, stop_px: float = 12.0) -> None:
        self.stop_px = stop_px

    def reset(self) -> None:
        pass

    def decide(self, f: Features) -> Decision:
        reading = read_gap(f)
        if reading is not None and reading.gap_px <= self.stop_px:
            return Decision("landed", "f", NeedleCommand(), {}, "The gap is short: handing off.", done=True)
        return Decision("insertion", None, NeedleCommand(0.1, 0.0, -0.1), {}, "The gap is long: descending.")
